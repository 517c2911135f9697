hop.knee_torque{hop = 1}
