local leg = hop.leg{}
    local C = leg:impact_map{alpha = 0.3, l = 0.3}
    local loss = leg:impact_loss{alpha = 0.3, l = 0.3, vx = 2.5, vy = -2}
    local vx = C[1][1] * 2.5 + C[1][2] * -2
    local vy = C[2][1] * 2.5 + C[2][2] * -2
    local m = leg:params().total_mass
    local dE = 0.5 * m * (2.5^2 + 2^2 - vx^2 - vy^2)
    return math.abs(loss.vx - vx) < 1e-12 and math.abs(loss.vy - vy) < 1e-12 and
           math.abs(loss.dE - dE) < 1e-10 and loss.dE > 0
