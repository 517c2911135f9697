hop.slip{k = -5}
