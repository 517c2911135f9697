local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = 0.3, terrain = -1000} return tostring(r.ok) .. ' ' .. r.failure
