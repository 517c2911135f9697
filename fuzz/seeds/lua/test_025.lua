hop.leg{thigh = {mass = -1}}
