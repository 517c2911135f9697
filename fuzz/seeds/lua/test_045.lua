return hop.terrain.flat(0.1):height(5)
