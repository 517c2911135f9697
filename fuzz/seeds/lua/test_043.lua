-- 0.25 m segments reach far enough to store the 11.5 J step.
    local model = hop.slipic{leg = hop.leg{thigh = {length = 0.25}, shank = {length = 0.25}}}
    local planner = hop.deadbeat{model = model}
    local tr, res = model:trajectory{y = 0.5, vx = 2.5, steps = 6, terrain = fig4,
      planner = planner, commands = {{hop = 1, y = 0.5, vx = 2.5}, {hop = 4, dE = 11.5}}}
    local m, g = 5.4, 9.81
    local E = m * g * 0.5 + 0.5 * m * 2.5^2 + 11.5
    local vx_after = math.sqrt(2 * (E - m * g * 0.5) / m)
    local ok = res.ok and #res.hops == 6
    for i, h in ipairs(res.hops) do
      ok = ok and math.abs(h.y - 0.5) < 1e-6 and h.plan.feasible
      if i >= 4 then ok = ok and math.abs(h.vx - vx_after) < 1e-6 end
      ok = ok and (i == 4) == (h.dE == 11.5)
    end
    return ok
