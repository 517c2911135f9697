hop.leg{}:cog({1, 2, 3})
