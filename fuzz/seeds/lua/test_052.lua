hop.deadbeat{model = hop.slipic{}}:plan{apex = {y = 0.5, vx = 2.5}, target = {y = 0.5}, terrain = hop.terrain.steps{{x = -1, h = 0}, {x = -0.5, h = 0.45}}}
