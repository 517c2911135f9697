local p = hop.deadbeat{model = hop.slip{}, on_infeasible = 'closest'}:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.15}} return tostring(p.feasible) .. ' ' .. tostring(p.miss > 0)
