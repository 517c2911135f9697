local s = hop.slip{}
    local a = s:step{y = 0.55, vx = 2.5, x = 1.0, alpha = 0.4, terrain = fig4}
    local b = s:step{y = 0.55, vx = 2.5, x = 1.0, alpha = 0.4,
                     terrain = function(x) return fig4:height(x) end}
    return a.ok and math.abs(a.y - b.y) < 1e-9 and math.abs(a.touchdown.foot_y + 0.08) < 1e-12
