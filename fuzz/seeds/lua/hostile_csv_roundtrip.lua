local names = {"x", "h", "a,b", 'say "hi"', "two\nlines", "caf\xe9", "`touch pwn`"}
local data = {}
for _, n in ipairs(names) do data[n] = {0, 1, 2} end
data.h = {0, 0.1, 0}
local tr = hop.trace{columns = names, data = data}
local path = tr:csv("round.csv")
local t = hop.terrain.from_csv(path)
print(t:height(0.5), t:profile{x_min = -1, x_max = 3})
print(pcall(tr.csv, tr, "../escape.csv"), pcall(tr.csv, tr, "/tmp/abs.csv"))
