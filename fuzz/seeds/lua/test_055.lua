hop.slip{}:trajectory{y = 0.5, vx = 2.5, alpha = 0.4, planner = hop.deadbeat{model = hop.slip{}}}
