local r = hop.range(3, 1, 3) return r[2]
