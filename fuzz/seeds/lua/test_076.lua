local s = hop.slip{}
    local spec = {alpha_min = hop.deg(22), alpha_max = hop.deg(28), n_alpha = 3, k_min = 3000,
                  k_max = 5000, n_k = 3, E = 35, y_min = 0.26, y_max = 0.64, n = 60}
    spec.workers = 1
    local one = s:stability_map(spec)
    spec.workers = 2
    local two = s:stability_map(spec)
    local same = #one == #two and #one >= 9
    for _, name in ipairs(one:columns()) do
      local a, b = one:column(name), two:column(name)
      for i = 1, #a do same = same and (a[i] == b[i] or (a[i] ~= a[i] and b[i] ~= b[i])) end
    end
    -- every fixed point maps onto itself with its own cell's alpha and k
    local ok = true
    for i = 1, #one do
      local r = one:row(i)
      if r.y == r.y then
        local y = s:apex_map(r.y, {alpha = r.alpha, k = r.k, E = r.E})
        ok = ok and math.abs(y - r.y) < 1e-8
      end
    end
    return same and ok
