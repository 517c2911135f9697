local r = hop.range(0, 1, 5) return #r .. ' ' .. r[2] .. ' ' .. r[5]
