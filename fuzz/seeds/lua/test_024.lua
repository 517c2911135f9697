local p = hop.leg{body_mass = 4, thigh = {mass = 1}, knee = 'backward'}:params() return p.body_mass .. ' ' .. p.thigh.mass .. ' ' .. p.knee .. ' ' .. p.shank.length
