hop.sweep{alpha = 0.2, E = 35}
