local m = hop.slip{} m:trajectory{y = 0.5, vx = 2.5, planner = hop.deadbeat{model = m}, commands = {{hop = 2, y = 0.5}}}
