local s = hop.slip{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local points = s:fixed_points{alpha = hop.deg(26), E = E}
    local ok = #points > 0
    for _, p in ipairs(points) do
      local y = s:apex_map(p.y, {alpha = hop.deg(26), E = E})
      ok = ok and math.abs(y - p.y) < 1e-8 and p.stable == (math.abs(p.slope) < 1)
    end
    local pa = s:periodic_alpha{y = 0.5, vx = 2.5}
    local y_next = s:apex_map(0.5, {alpha = pa.alpha, E = E})
    return ok and math.abs(y_next - 0.5) < 1e-8 and #pa.solutions >= 1
