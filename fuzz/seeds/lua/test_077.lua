local s = hop.slip{}
    local a = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = function(x) return 0.05 end}
    local b = s:step{y = 0.5, vx = 2.5, alpha = 0.4, terrain = 0.05}
    return math.abs(a.touchdown.y - b.touchdown.y) < 1e-12 and math.abs(a.y - b.y) < 1e-9
