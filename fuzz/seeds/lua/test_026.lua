hop.leg{thigh = 3}
