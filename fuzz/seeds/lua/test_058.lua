hop.terrain.random_steps{seed = -1, length = 1, width = 0.1, max_height = 0.1}
