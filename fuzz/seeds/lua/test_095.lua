local leg, k, alpha = hop.leg{knee = "backward"}, 3500, hop.deg(15)
    local s = hop.slipic{leg = leg, k = k}
    local r = s:step{y = 0.5, vx = 2.5, alpha = alpha}
    local td = r.touchdown  -- the pre-impact CoG state
    local loss = leg:impact_loss{alpha = alpha, l = 0.3, vx = td.vx, vy = td.vy}
    local m = leg:params().total_mass
    local E0 = m * 9.81 * 0.5 + 0.5 * m * 2.5^2
    local E1 = m * 9.81 * r.y + 0.5 * m * r.vx^2
    return math.abs(r.loss - loss.dE) < 1e-12 and math.abs(0.5 * k * r.dl^2 - r.loss) < 1e-12
       and math.abs(r.l0_stance - 0.3 - r.dl) < 1e-15 and math.abs(E1 - E0) / E0 < 1e-9
