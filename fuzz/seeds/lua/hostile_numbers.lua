local s = hop.slip{}
print(pcall(s.periodic_k, s, {y = 0.5, vx = 2.5, alpha = hop.deg(24.3), k_min = 1e-300, k_max = 1e308}))
print(pcall(s.periodic_alpha, s, {y = 0.5, vx = 2.5, alpha_min = -1.5, alpha_max = 1.5}))
print(pcall(s.fixed_points, s, {alpha = 0.3, E = 35, n = 3}))
local leg = hop.leg{}
print(pcall(leg.impact_loss, leg, {alpha = 0.3, l = 0.3, vx = 1e308, vy = -1e308}))
print(pcall(leg.osc_torque, leg, {q = {0, 0.3, 0.5, -1}, qd = {0, 0, 1e308, 0}, F = {0, 1e308}, g = 1e308}))
print(pcall(leg.posture, leg, {alpha = 1e308, l = 0.3}))
print(pcall(hop.sweep, {model = s, alpha = hop.range(0.1, 0.3, 2000), k = hop.range(1e3, 5e3, 2000), E = 30}))
local knee = hop.trace{columns = {"hop", "phase", "knee_deflection", "tau_knee"},
                       data = {hop = {1, 1, 1, 1}, phase = {1, 1, 1, 1},
                               knee_deflection = {0.1, 0.1, 0.1, 0.1}, tau_knee = {0/0, 1, 2, 3}}}
print(pcall(hop.knee_torque, {trace = knee}))
