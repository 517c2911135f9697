hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = 0.3, dE = -100}
