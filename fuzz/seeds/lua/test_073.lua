local m, g, l0, k = 5.4, 9.81, 0.3, 4000
    local s = hop.slip{m = m, k = k, l0 = l0, g = g}
    local alpha, y, vx = hop.deg(24.3), 0.5, 2.5
    local r = s:step{y = y, vx = vx, alpha = alpha}
    -- free fall from the apex to y_td = l0 cos(alpha): t = sqrt(2 (y - y_td) / g)
    local t_fall = math.sqrt(2 * (y - l0 * math.cos(alpha)) / g)
    local td = r.touchdown
    local E0 = m * g * y + 0.5 * m * vx * vx
    local E1 = m * g * r.y + 0.5 * m * r.vx * r.vx
    return r.ok and math.abs(td.t - t_fall) < 1e-12 and math.abs(td.x - vx * t_fall) < 1e-12
       and math.abs(td.vy + g * t_fall) < 1e-12 and math.abs(td.foot_x - td.x - l0 * math.sin(alpha)) < 1e-12
       and math.abs(td.foot_y) < 1e-12 and math.abs(E1 - E0) / E0 < 1e-9
       and r.stance_time > 0 and r.l0_stance == l0 and r.dl == 0
