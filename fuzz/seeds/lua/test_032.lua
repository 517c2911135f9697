local leg = hop.leg{} leg.cog(5, {0, 0, 0, 0})
