local r = hop.slip{}:step{y = 0.2, vx = 2.5, alpha = 0.5} return tostring(r.ok) .. ' ' .. r.failure
