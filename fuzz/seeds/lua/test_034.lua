local leg = hop.legsim{}:model()
    local slipic = hop.slipic{}
    local E = 5.4 * 9.81 * 0.5 + 0.5 * 5.4 * 2.5^2
    local a = leg:apex_map(0.5, {alpha = hop.deg(18.5), E = E})
    local b = slipic:apex_map(0.5, {alpha = hop.deg(18.5), E = E})
    local p = leg:periodic_alpha{y = 0.5, vx = 2.5, alpha_min = hop.deg(16),
                                 alpha_max = hop.deg(21), n = 6}
    return math.abs(a - b) < 2e-3 and math.abs(hop.todeg(p.alpha) - 18.52) < 0.3
       and tostring(leg):find("hop.legsim") ~= nil
