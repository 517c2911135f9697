-- slip_basics: the SLIP model of the paper at robot scale (Fig. 2 apex: 0.5 m at 2.5 m/s).
-- A step, a trajectory written to CSV, the periodic angle of attack, and a fixed-point scan.
-- Run: hoplab examples/slip_basics.lua   or   hoplab run examples/slip_basics.lua --out out/slip
local slip = hop.slip{m = 5.4, k = params.k or 4000, l0 = 0.30}
local y, vx = 0.5, 2.5
local m, g = slip:params().m, slip:params().g
local E = m * g * y + 0.5 * m * vx * vx -- energy level (J)

-- One apex-to-apex step at the paper's SLIP angle of attack.
local r = slip:step{y = y, vx = vx, alpha = hop.deg(24.3)}
print(string.format("step at 24.3 deg: next apex y = %.4f m, vx = %.4f m/s, stance %.4f s, " ..
                    "touchdown at x = %.3f m", r.y, r.vx, r.stance_time, r.touchdown.x))

-- The angle of attack that makes this apex periodic (paper: 24.3 deg).
local periodic = slip:periodic_alpha{y = y, vx = vx}
assert(periodic.ok, periodic.reason)
print(string.format("periodic alpha %.3f deg, slope %.3f (%s)", hop.todeg(periodic.alpha),
                    periodic.slope, periodic.stable and "stable" or "unstable"))

-- Five hops at that angle, written with their energy split.
local result = slip:trajectory{y = y, vx = vx, alpha = periodic.alpha, steps = 5, dt = 1e-3}
assert(result.ok, result.reason)
local tr = result.trace
local E_total = tr:column("E_total")
local drift = 0
for i = 1, #E_total do drift = math.max(drift, math.abs(E_total[i] - E) / E) end
print(string.format("5 hops: %d samples, last apex %.6f m, energy drift %.1e", #tr,
                    result.hops[5].y, drift))
print("wrote " .. tr:csv("slip_trajectory.csv"))

-- Fixed points of the apex map at a steeper angle, where a stable one exists.
local alpha = hop.deg(26)
for _, p in ipairs(slip:fixed_points{alpha = alpha, E = E}) do
  print(string.format("fixed point at %.0f deg: y = %.4f m, vx = %.3f m/s, slope %+.3f %s",
                      hop.todeg(alpha), p.y, p.vx, p.slope, p.stable and "stable" or "unstable"))
end
for _, b in ipairs(slip:basin{alpha = alpha, E = E}) do
  print(string.format("  basin of y = %.4f: apex heights %.4f .. %.4f m", b.y, b.lower, b.upper))
end
