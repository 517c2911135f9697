local s = hop.slip{} s.step(hop.leg{}, {})
