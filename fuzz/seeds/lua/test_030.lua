hop.leg{}:posture{alpha = 0}
