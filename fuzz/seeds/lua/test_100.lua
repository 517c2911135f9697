hop.slipic{l0 = 0.5}
