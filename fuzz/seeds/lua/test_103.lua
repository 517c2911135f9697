local r = hop.range(0.1, 0.7, 7) return r[7] == 0.7 and r[1] == 0.1
