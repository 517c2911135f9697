-- slipic_vs_slip: the Fig. 2 apex (0.5 m at 2.5 m/s; k = 4000 N/m, l0 = 0.30 m) as a fixed
-- point of SLIP and of SLIPic with either knee direction: the Fig. 2 table (periodic angle of
-- attack, stance rest length l0+, impact loss, vertical speed before and after the impact, the
-- lowest CoG and the lowest forward speed of the hop); both trajectories written to CSV.
-- Run: hoplab examples/slipic_vs_slip.lua   or   hoplab run examples/slipic_vs_slip.lua --out out/fig2
local y, vx, k, l0 = 0.5, 2.5, 4000, 0.30

-- The smallest value of a trace column.
local function minimum(trace, column)
  local low = math.huge
  for _, value in ipairs(trace:column(column)) do low = math.min(low, value) end
  return low
end

local function report(name, model)
  local periodic = model:periodic_alpha{y = y, vx = vx}
  assert(periodic.ok, periodic.reason)
  local step = model:step{y = y, vx = vx, alpha = periodic.alpha}
  local td = step.touchdown
  local run = model:trajectory{y = y, vx = vx, alpha = periodic.alpha, steps = 1, dt = 1e-4}
  -- In SLIPic the impact changes the CoG velocity at touchdown (eq. 15): the trace's post-impact
  -- row has the same time as the pre-impact one; its vy is the velocity after the impact.
  local t, vy = run.trace:column("t"), run.trace:column("vy")
  local vy_after = td.vy
  for i = 2, #t do
    if t[i] == t[i - 1] then vy_after = vy[i] end
  end
  local kinetic = 0.5 * model:params().m * (td.vx ^ 2 + td.vy ^ 2)
  print(string.format("%-16s %7.2f deg  %.4f m  %5.2f J (%4.1f %%)  %5.2f -> %5.2f m/s  " ..
                      "%.3f m  %.2f m/s", name, hop.todeg(periodic.alpha), step.l0_stance,
                      step.loss, 100 * step.loss / kinetic, td.vy, vy_after,
                      minimum(run.trace, "y"), minimum(run.trace, "vx")))
  local trace = model:trajectory{y = y, vx = vx, alpha = periodic.alpha, steps = 2, dt = 1e-3}.trace
  print("  wrote " .. trace:csv(name .. ".csv"))
  return periodic.alpha
end

print("paper (Fig. 2): SLIP 24.3 deg, l0 0.30 m, CoG minimum 0.19 m, min speed 2.0 m/s;")
print("SLIPic / articulated leg 17.8 deg, l_stance 0.336 m, loss 12 +- 4 %, vy -2.05 -> -1.9 m/s,")
print("CoG minimum 0.24 m, min speed 2.09 m/s")
print(string.format("%-16s %11s  %8s  %16s  %18s  %7s  %8s", "model", "alpha", "l0+",
                    "impact loss", "vy before->after", "CoG min", "min vx"))
report("slip", hop.slip{k = k, l0 = l0})
for _, knee in ipairs{"forward", "backward"} do
  local leg = hop.leg{knee = knee}
  local posture = leg:posture{alpha = hop.deg(17.8), l = l0}
  print(string.format("%s knee: inner knee angle %.1f deg at touchdown (alpha 17.8 deg)", knee,
                      hop.todeg(posture.inner_knee)))
  report("slipic_" .. knee, hop.slipic{leg = leg, k = k, l0 = l0})
end
