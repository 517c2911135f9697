hop.terrain.steps{{x = 0, h = 0}, {x = 1}}
