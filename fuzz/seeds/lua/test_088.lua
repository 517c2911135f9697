hop.slip{}:step{y = 1/0, vx = 2.5, alpha = 0.3}
