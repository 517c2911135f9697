local s = hop.slip{}
    local calls, alpha = 0, s:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local tr, res = s:trajectory{y = 0.5, vx = 2.5, steps = 3, dt = 1e-3,
                                 alpha = function(i, apex) calls = calls + 1 return alpha end}
    local E = tr:column("E_total")
    local worst = 0
    for i = 1, #E do worst = math.max(worst, math.abs(E[i] - E[1]) / E[1]) end
    local phase = tr:column("phase")
    local stance = 0
    for i = 1, #phase do stance = stance + phase[i] end
    return res.ok and #res.hops == 3 and calls == 3 and worst < 1e-9 and stance > 0
