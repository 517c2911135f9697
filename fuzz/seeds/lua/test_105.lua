hop.range(0, 1, 1)
