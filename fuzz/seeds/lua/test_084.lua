hop.slip{l0 = 0/0}
