local r = hop.slip{k = 50}:step{y = 0.5, vx = 1, alpha = 0.2} return tostring(r.ok) .. ' ' .. r.failure
