hop.legsim{dt = 0.05}
