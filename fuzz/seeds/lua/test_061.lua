return math.abs(hop.todeg(hop.deg(17.8)) - 17.8) < 1e-12
