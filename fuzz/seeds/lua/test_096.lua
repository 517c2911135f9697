local s = hop.slipic{}
    local m = s:params().leg.body_mass + s:params().leg.thigh.mass + s:params().leg.shank.mass
    local r = s:step{y = 0.5, vx = 2.5, alpha = hop.deg(18), dE = 2}
    local E0 = m * 9.81 * 0.5 + 0.5 * m * 2.5^2
    local E1 = m * 9.81 * r.y + 0.5 * m * r.vx^2
    return math.abs(E1 - E0 - 2) < 1e-8
