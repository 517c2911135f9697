hop.leg{}:osc_torque{q = {0, 0, 0.5, -1}, qd = {0, 0, 0, 0}}
