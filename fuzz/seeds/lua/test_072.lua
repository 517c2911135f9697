return select('#', pcall(hop.deg))
