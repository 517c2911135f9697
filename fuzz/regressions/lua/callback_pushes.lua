-- Issue 27: callbacks that pushed to a trace C++ was reading, or dropped it (each was a crash).
local tr = hop.trace{columns = {"t", "y", "vx"}, data = {t = {0, 1, 2}, y = {1, 2, 1}, vx = {0, 1, 0}}}
print(pcall(hop.plot, {trace = tr, y = "y", out = "a.svg", where = function(r) tr:push{1, 1, 1} return true end}))
print(pcall(hop.plot, {trace = tr, x = "t", y = "y", kind = "image", color = "vx", out = "i.svg",
                       where = function(r) tr:push{1, 1, 1} return true end}))
local sw = hop.trace{columns = {"alpha", "k", "y"}, data = {alpha = {0.3, 0.4}, k = {1, 1}, y = {1, 1}}}
print(pcall(hop.view, {trace = sw, x = "alpha", y = "k", color = "y", out = "m.html",
                       run = function(row) sw:push{1, 1, 1} return nil end}))
local run
run = hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.42, steps = 1, terrain = function(x)
  if run then run.trace:push(run.trace:row(1)) run.trace = nil collectgarbage() end
  return 0
end}
print(pcall(hop.animate, {run = run, out = "r.svg"}))
print(pcall(hop.animate, {run = {trace = tr, hops = setmetatable({}, {__len = function() return 2^40 end})},
                          out = "h.svg"}))
