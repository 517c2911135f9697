return #hop.sweep{model = hop.slip{}, alpha = hop.range(0.3, 0.4, 40), E = 35, progress = true}
