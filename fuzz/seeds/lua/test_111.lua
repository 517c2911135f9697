hop.sweep{model = hop.slip{}, alpha = 0.3, E = 35}
