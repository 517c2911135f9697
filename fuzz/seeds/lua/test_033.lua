local alpha = hop.slipic{}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
    local r = hop.legsim{}:run{y = 0.5, vx = 2.5, alpha = alpha, steps = 1}
    local slipic = hop.slipic{}:step{y = 0.5, vx = 2.5, alpha = alpha}
    local tr = r.trace
    local cx, cy = tr:column("cog_x"), tr:column("cog_y")
    local rx, ry = tr:column("cog_ref_x"), tr:column("cog_ref_y")
    local worst = 0
    for i = 1, #cx do worst = math.max(worst, math.sqrt((cx[i] - rx[i])^2 + (cy[i] - ry[i])^2)) end
    local h = r.hops[1]
    return r.ok and #r.hops == 1 and worst < 2e-3 and math.abs(h.y - slipic.y) < 2e-3
       and math.abs(h.loss - slipic.loss) / slipic.loss < 0.02 and h.alpha == alpha
       and math.abs(0.5 * 4000 * h.dl^2 - h.loss) < 1e-9
