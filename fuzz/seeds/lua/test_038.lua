hop.legsim{l0 = 0.5}
