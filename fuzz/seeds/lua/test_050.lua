hop.deadbeat{model = hop.slipic{}}:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5, dE = 11.5}}
