hop.slip{}:stability_map{alpha_min = 0.3, alpha_max = 0.4, k_min = 1, k_max = 2, E = 35, y_min = 0.3, y_max = 0.5, workers = 0}
