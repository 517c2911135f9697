hop.range(0, 1, 2.5)
