-- Fig. 5: knee torque against knee deflection of the simulated leg (paper sec. IV).
-- (a) linear SLIPic at three energy levels: virtually no hysteresis, so a spring could do it;
-- (b) the kinematically rectified law (eq. 13-14, a torsion spring in the knee) at 25, 30 and
-- 40 J, each at three apex speeds: nearly linear, and depending on the energy level alone.
-- Run: hoplab run scripts/fig5_knee_torque.lua --out out/fig5_knee_torque
local m, g = 5.4, 9.81
local function apex_speed(E, y) return math.sqrt(2 * (E - m * g * y) / m) end

-- One hop from the apex; the stance of hop 1 as knee torque against deflection.
local function stance(sim, E, y, alpha)
  local run = sim:run{y = y, vx = apex_speed(E, y), alpha = alpha, steps = 1}
  assert(run.ok, run.reason)
  local curve = hop.knee_torque{trace = run.trace, hop = 1}
  local tau, phi = run.trace:column("tau_knee"), run.trace:column("knee_deflection")
  local phase = run.trace:column("phase")
  local tau_max, phi_lo, phi_hi = 0, math.huge, -math.huge
  for i = 1, #tau do
    if phase[i] == 1 then
      tau_max = math.max(tau_max, math.abs(tau[i]))
      phi_lo, phi_hi = math.min(phi_lo, phi[i]), math.max(phi_hi, phi[i])
    end
  end
  return run.trace, curve, tau_max, phi_lo, phi_hi
end

print("Fig. 5a: linear SLIPic (paper: up to about 72 N m over -0.6 .. 0.45 rad, no hysteresis)")
local linear = hop.legsim{trace_dt = 0}
local series = {}
local worst_hysteresis, peak_torque = 0, 0
for _, level in ipairs{{E = 50, alpha = 10, y = 0.7}, {E = 35, alpha = 8, y = 0.5},
                       {E = 25, alpha = 5, y = 0.4}} do
  local trace, curve, tau_max, lo, hi = stance(linear, level.E, level.y, hop.deg(level.alpha))
  print(string.format("  E = %2d J (alpha %2d deg, apex %.1f m): |tau| up to %5.1f N m over " ..
                      "%+.2f .. %+.2f rad; hysteresis %.2f %% of %.2f J stored (claim < 5 %%)",
                      level.E, level.alpha, level.y, tau_max, lo, hi, 100 * curve.hysteresis,
                      curve.stored_work))
  assert(curve.hysteresis < 0.05, "knee torque-deflection hysteresis above 5 %")
  worst_hysteresis = math.max(worst_hysteresis, curve.hysteresis)
  peak_torque = math.max(peak_torque, tau_max)
  trace:csv(string.format("fig5a_E%d.csv", level.E))
  series[#series + 1] = {trace = trace, x = "knee_deflection", y = "tau_knee",
                         where = "phase", label = string.format("E = %d J", level.E)}
end
hop.plot{out = "fig5a_knee_torque.png", series = series, degrees = false,
         title = "Fig. 5a: knee torque against deflection, linear SLIPic",
         xlabel = "knee deflection (rad)", ylabel = "knee torque (N m)"}

print("Fig. 5b: rectified spring (paper: nearly linear, about 45 N m/rad, energy level alone)")
local rectified = hop.legsim{spring = "rectified", trace_dt = 0}
series = {}
local stiffness_low, stiffness_high = math.huge, 0
for _, E in ipairs{25, 30, 40} do
  local y_nominal, alpha = 0.45, hop.deg(8)
  local v0 = apex_speed(E, y_nominal)
  local fits = {}
  for _, dv in ipairs{-0.3, 0, 0.3} do
    local vx = v0 + dv
    local y = (E - 0.5 * m * vx * vx) / (m * g)  -- same energy, another apex speed
    local trace, curve = stance(rectified, E, y, alpha)
    fits[#fits + 1] = string.format("vx %.2f: %.1f N m/rad (R^2 %.4f)", vx, curve.stiffness,
                                    curve.r_squared)
    assert(curve.r_squared > 0.95, "rectified knee torque is not nearly linear")
    stiffness_low = math.min(stiffness_low, math.abs(curve.stiffness))
    stiffness_high = math.max(stiffness_high, math.abs(curve.stiffness))
    if dv == 0 then
      trace:csv(string.format("fig5b_E%d.csv", E))
      series[#series + 1] = {trace = trace, x = "knee_deflection", y = "tau_knee",
                             where = "phase", label = string.format("E = %d J", E)}
    end
  end
  print(string.format("  E = %d J: %s", E, table.concat(fits, ", ")))
end
hop.plot{out = "fig5b_knee_torque_rectified.png", series = series, degrees = false,
         title = "Fig. 5b: knee torque against deflection, rectified spring",
         xlabel = "knee deflection (rad)", ylabel = "knee torque (N m)"}

local function headline(quantity, paper, measured)
  print(string.format("headline: | Fig. 5 | %s | %s | %s |", quantity, paper, measured))
end
headline("knee torque hysteresis, linear SLIPic", "virtually none",
         string.format("<= %.1f %% of the stored work", 100 * worst_hysteresis))
headline("peak knee torque at 50 J (N m)", "about 72", string.format("%.0f", peak_torque))
headline("rectified knee stiffness (N m/rad)", "about 45",
         string.format("%.1f .. %.1f", stiffness_low, stiffness_high))
