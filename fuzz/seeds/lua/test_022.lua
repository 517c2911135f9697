local leg = hop.leg{}
    local p = leg:posture{alpha = hop.deg(17.8), l = 0.3, x = 1, y = 0.5}
    local q = p.q
    local foot_x = q[1] + 0.2 * math.sin(q[3]) + 0.2 * math.sin(q[3] + q[4])
    local foot_y = q[2] - 0.2 * math.cos(q[3]) - 0.2 * math.cos(q[3] + q[4])
    local cog = leg:cog(q)
    local dx, dy = foot_x - cog.x, foot_y - cog.y
    return math.abs(cog.x - 1) < 1e-12 and math.abs(cog.y - 0.5) < 1e-12 and
           math.abs(math.sqrt(dx * dx + dy * dy) - 0.3) < 1e-12 and
           math.abs(math.atan(dx, -dy) - hop.deg(17.8)) < 1e-12 and
           math.abs(p.inner_knee - (math.pi - math.abs(q[4]))) < 1e-15
