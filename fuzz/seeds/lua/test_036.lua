hop.legsim{dt = 0}
