hop.sweep{model = hop.slipic{}, alpha = hop.range(0.05, 0.3, 400), k = hop.range(2000, 8000, 10), E = 35, workers = 2}
