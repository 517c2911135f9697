-- slipic_vs_slip: the Fig. 2 apex (0.5 m at 2.5 m/s; k = 4000 N/m, l0 = 0.30 m) as a fixed
-- point of SLIP and of SLIPic with either knee direction: the periodic angle of attack, the
-- stance rest length l0+ and the impact loss; both trajectories written to CSV.
-- Run: hoplab examples/slipic_vs_slip.lua   or   hoplab run examples/slipic_vs_slip.lua --out out/fig2
local y, vx, k, l0 = 0.5, 2.5, 4000, 0.30

local function report(name, model)
  local periodic = assert(model:periodic_alpha{y = y, vx = vx})
  local step = model:step{y = y, vx = vx, alpha = periodic.alpha}
  local td = step.touchdown
  local kinetic = 0.5 * model:params().m * (td.vx ^ 2 + td.vy ^ 2)
  print(string.format("%-16s alpha %6.2f deg  l0_stance %.4f m  loss %.3f J (%4.1f %%)  slope %.2f",
                      name, hop.todeg(periodic.alpha), step.l0_stance, step.loss,
                      100 * step.loss / kinetic, periodic.slope))
  local trace = model:trajectory{y = y, vx = vx, alpha = periodic.alpha, steps = 2, dt = 1e-3}
  print("  wrote " .. trace:csv(name .. ".csv"))
  return periodic.alpha
end

print("paper (Fig. 2): SLIP 24.3 deg at l0 = 0.30 m; SLIPic / articulated leg 17.8 deg, " ..
      "l_stance 0.336 m")
report("slip", hop.slip{k = k, l0 = l0})
for _, knee in ipairs{"forward", "backward"} do
  local leg = hop.leg{knee = knee}
  local posture = leg:posture{alpha = hop.deg(17.8), l = l0}
  print(string.format("%s knee: inner knee angle %.1f deg at touchdown (alpha 17.8 deg)", knee,
                      hop.todeg(posture.inner_knee)))
  report("slipic_" .. knee, hop.slipic{leg = leg, k = k, l0 = l0})
end
