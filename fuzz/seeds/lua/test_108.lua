hop.sweep{model = hop.slipic{}, alpha = 0.2, E = 35, knee = {'sideways'}}
