local m = hop.slipic{}
    local y = hop.range(0.25, 0.6, 71)
    local tr = hop.sweep{model = m, knee = {"forward", "backward"}, alpha = hop.deg(11),
                         k = {4000, 6000}, E = 35, y = y, workers = 2}
    local knee, k, stable, lower = tr:column("knee"), tr:column("k"), tr:column("stable"),
                                   tr:column("basin_lower")
    local checked = 0
    for _, name in ipairs{"forward", "backward"} do
      local single = hop.slipic{leg = hop.leg{knee = name}}
      for _, kk in ipairs{4000, 6000} do
        local basins = single:basin{alpha = hop.deg(11), k = kk, E = 35, y_min = 0.25,
                                    y_max = 0.6, n = 71}
        local rows = {}
        for r = 1, #tr do
          if knee[r] == (name == "forward" and 0 or 1) and k[r] == kk and stable[r] == 1 then
            rows[#rows + 1] = lower[r]
          end
        end
        assert(#rows == #basins, name .. " " .. kk .. ": " .. #rows .. " vs " .. #basins)
        for i, b in ipairs(basins) do
          assert(rows[i] == b.lower, name .. " " .. kk)
          checked = checked + 1
        end
      end
    end
    return checked > 0
