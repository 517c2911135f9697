local r = hop.slip{}:step{y = 0.5, vx = 0.3, alpha = 0.6} return tostring(r.ok) .. ' ' .. r.failure
