return hop.deg(180) == math.pi
