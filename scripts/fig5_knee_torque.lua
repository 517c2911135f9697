-- Fig. 5: knee torque against knee deflection of the simulated leg (paper sec. IV), drawn as the
-- paper draws it: stance rows only, the loading branch (touchdown to the largest flexion) solid
-- and the unloading branch dashed, one colour per energy level. The leg is
-- hop.leg{preset = "paper"}, fitted to all of the paper's read-outs (scripts/fit_leg.lua).
-- (a) linear SLIPic at 50, 35 and 25 J: virtually no hysteresis, so a spring could do it;
-- (b) the kinematically rectified law (eq. 13-14, a torsion spring in the knee, s_seg the mean
--     segment length) at 25, 30 and 40 J: the hop from the apex 0.45 m at alpha 8 deg, and as a
--     shaded band the hops from that apex that change the apex speed by -1, 0, +1 m/s at the
--     same energy (dead-beat planned with SLIPic; a change the energy or one hop cannot make is
--     replaced by the closest the planner finds, and printed). Nearly linear, and depending on
--     the energy level alone.
-- Stiffness is hop.knee_torque's: -d tau / d deflection, positive when the knee resists its
-- deflection (the sign of the leg fit's target).
-- Run: hoplab run scripts/fig5_knee_torque.lua --out out/fig5_knee_torque
local leg = hop.leg{preset = "paper"}
local p = leg:params()
local m, g = p.total_mass, 9.81
local s_seg = 0.5 * (p.thigh.length + p.shank.length)
local bend = p.knee == "forward" and -1 or 1  -- the sign of a flexing deflection
local colours = {"blue", "red", "green"}
local function apex_speed(E, y) return math.sqrt(2 * (E - m * g * y) / m) end
local function apex_height(E, vx) return (E - 0.5 * m * vx * vx) / (m * g) end

-- The stance rows of hop 1 as {t, knee_deflection, tau_knee, loading}: loading = 1 from the
-- touchdown to the largest flexion, 0 after it.
local function stance_of(trace)
  local t, phase = trace:column("t"), trace:column("phase")
  local phi, tau = trace:column("knee_deflection"), trace:column("tau_knee")
  local peak, flexion = nil, -math.huge
  for i = 1, #t do
    if phase[i] == 1 and bend * phi[i] > flexion then peak, flexion = i, bend * phi[i] end
  end
  local out = hop.trace{columns = {"t", "knee_deflection", "tau_knee", "loading"}}
  for i = 1, #t do
    if phase[i] == 1 then
      out:push{t = t[i], knee_deflection = phi[i], tau_knee = tau[i],
               loading = i <= peak and 1 or 0}
    end
  end
  return out
end

-- One hop of `sim` from the apex (y, vx), at alpha or planned; its stance and torque curve, or
-- nil and the reason when the hop fails.
local function hop_from(sim, y, vx, how)
  local run = sim:run{y = y, vx = vx, steps = 1, alpha = how.alpha, planner = how.planner,
                      commands = how.commands}
  if not run.ok then return nil, run.reason end
  local stance = stance_of(run.trace)
  local curve = hop.knee_torque{trace = run.trace, hop = 1}
  local tau_max, flexion, extension = 0, -math.huge, -math.huge
  for i, phi in ipairs(stance:column("knee_deflection")) do
    tau_max = math.max(tau_max, math.abs(stance:column("tau_knee")[i]))
    flexion, extension = math.max(flexion, bend * phi), math.max(extension, -bend * phi)
  end
  return {run = run, stance = stance, curve = curve, tau_max = tau_max, flexion = flexion,
          extension = extension, stiffness = curve.stiffness}
end

-- The loading branch solid, the unloading branch dashed, in one colour.
local function branches(stance, colour, label)
  return {trace = stance, x = "knee_deflection", y = "tau_knee", where = {loading = 1},
          line_color = colour, label = label .. ", loading"},
         {trace = stance, x = "knee_deflection", y = "tau_knee", where = {loading = 0},
          line_color = colour, dash = "dashed", label = label .. ", unloading"}
end

-- The envelope of stance curves: at 80 deflections across them, the lowest and highest torque
-- of every curve segment that spans the deflection.
local function envelope(stances)
  local lo, hi = math.huge, -math.huge
  for _, s in ipairs(stances) do
    for _, phi in ipairs(s:column("knee_deflection")) do
      lo, hi = math.min(lo, phi), math.max(hi, phi)
    end
  end
  local band = hop.trace{columns = {"knee_deflection", "tau_low", "tau_high"},
                         units = {tau_low = "N m", tau_high = "N m"}}
  for _, x in ipairs(hop.range(lo, hi, 80)) do
    local low, high = math.huge, -math.huge
    for _, s in ipairs(stances) do
      local phi, tau = s:column("knee_deflection"), s:column("tau_knee")
      for i = 1, #phi - 1 do
        local a, b = phi[i], phi[i + 1]
        if (a - x) * (b - x) <= 0 and a ~= b then
          local v = tau[i] + (tau[i + 1] - tau[i]) * (x - a) / (b - a)
          low, high = math.min(low, v), math.max(high, v)
        end
      end
    end
    if low <= high then band:push{knee_deflection = x, tau_low = low, tau_high = high} end
  end
  return band
end

print(string.format("leg: hop.leg{preset = \"paper\"}, %s knee, %.3f / %.3f m segments", p.knee,
                    p.thigh.length, p.shank.length))
print("Fig. 5a: linear SLIPic (paper: up to about 72 N m over -0.6 .. 0.45 rad, no hysteresis)")
local linear = hop.legsim{leg = leg, trace_dt = 0}
local series, at50 = {}, nil
local worst_hysteresis = 0
for n, level in ipairs{{E = 50, alpha = 10, y = 0.7}, {E = 35, alpha = 8, y = 0.5},
                       {E = 25, alpha = 5, y = 0.4}} do
  local h = assert(hop_from(linear, level.y, apex_speed(level.E, level.y),
                            {alpha = hop.deg(level.alpha)}))
  print(string.format("  E = %2d J (alpha %2d deg, apex %.1f m): |tau| up to %5.1f N m; flexion " ..
                      "%.2f rad, extension %.2f rad from touchdown; hysteresis %.2f %% of %.2f J " ..
                      "stored (claim < 5 %%)", level.E, level.alpha, level.y, h.tau_max, h.flexion,
                      h.extension, 100 * h.curve.hysteresis, h.curve.stored_work))
  assert(h.curve.hysteresis < 0.05, "knee torque-deflection hysteresis above 5 %")
  worst_hysteresis = math.max(worst_hysteresis, h.curve.hysteresis)
  if level.E == 50 then at50 = h end
  h.run.trace:csv(string.format("fig5a_E%d.csv", level.E))
  h.stance:csv(string.format("fig5a_E%d_stance.csv", level.E))
  local solid, dashed = branches(h.stance, colours[n], string.format("E = %d J", level.E))
  series[#series + 1], series[#series + 2] = solid, dashed
end
hop.plot{out = "fig5a_knee_torque.png", series = series, degrees = false,
         title = "Fig. 5a: knee torque against deflection in stance, linear SLIPic\n" ..
                 "solid: loading (touchdown to the largest flexion), dashed: unloading",
         xlabel = "knee deflection from touchdown (rad)", ylabel = "knee torque (N m)"}

print("Fig. 5b: rectified spring (paper: nearly linear, about 45 N m/rad, energy level alone)")
local rectified = hop.legsim{leg = leg, spring = "rectified", s_seg = s_seg, trace_dt = 0}
local planner = hop.deadbeat{model = hop.slipic{leg = leg, spring = "rectified", s_seg = s_seg},
                             on_infeasible = "closest"}
series = {}
local stiffness_sum, band_low, band_high = 0, math.huge, -math.huge
for n, E in ipairs{25, 30, 40} do
  local y0 = 0.45
  local v0 = apex_speed(E, y0)
  local nominal = assert(hop_from(rectified, y0, v0, {alpha = hop.deg(8)}))
  assert(nominal.curve.r_squared > 0.95, "rectified knee torque is not nearly linear")
  stiffness_sum = stiffness_sum + nominal.stiffness
  nominal.stance:csv(string.format("fig5b_E%d_stance.csv", E))
  local changes, stances = {}, {}
  for _, dv in ipairs{-1, 0, 1} do
    local wanted = math.max(0.1, v0 + dv)  -- a speed the energy allows
    local h, failure = hop_from(rectified, y0, v0, {planner = planner,
                                                    commands = {{hop = 1, y = apex_height(E, wanted)}}})
    if h then
      stances[#stances + 1] = h.stance
      band_low, band_high = math.min(band_low, h.stiffness), math.max(band_high, h.stiffness)
      changes[#changes + 1] = string.format("%+.0f m/s: reached %+.2f, %.1f N m/rad", dv,
                                            h.run.hops[1].vx - v0, h.stiffness)
    else  -- the closest plan the SLIPic model finds can still fail on the ODE leg
      changes[#changes + 1] = string.format("%+.0f m/s: the ODE leg failed (%s), not in the band",
                                            dv, failure)
    end
  end
  print(string.format("  E = %d J, apex 0.45 m at %.2f m/s, alpha 8 deg: %.1f N m/rad (R^2 %.4f); " ..
                      "speed changed by %s", E, v0, nominal.stiffness, nominal.curve.r_squared,
                      table.concat(changes, "; ")))
  local band = envelope(stances)
  band:csv(string.format("fig5b_E%d_band.csv", E))
  series[#series + 1] = {trace = band, x = "knee_deflection", y = {"tau_low", "tau_high"},
                         kind = "band", line_color = colours[n], legend = false}
  local solid, dashed = branches(nominal.stance, colours[n], string.format("E = %d J", E))
  series[#series + 1], series[#series + 2] = solid, dashed
end
hop.plot{out = "fig5b_knee_torque_rectified.png", series = series, degrees = false,
         title = "Fig. 5b: knee torque against deflection in stance, rectified spring\n" ..
                 "shaded: hops that change the apex speed by -1, 0, +1 m/s",
         xlabel = "knee deflection from touchdown (rad)", ylabel = "knee torque (N m)"}

local function headline(quantity, paper, measured, residual)
  print(string.format("headline: | Fig. 5 | %s | %s | %s | %s |", quantity, paper, measured,
                      residual or "-"))
end
local function residual(name, value) return string.format("%+.2f", hop.target_residual(name, value)) end
headline("knee torque hysteresis at 50 J / worst of 25, 35, 50 J, linear SLIPic",
         "virtually none", string.format("%.2f %% / %.2f %% of the stored work",
                                         100 * at50.curve.hysteresis, 100 * worst_hysteresis),
         residual("fig5_hysteresis", at50.curve.hysteresis))
headline("peak knee torque at 50 J (N m)", "about 72", string.format("%.1f", at50.tau_max),
         residual("fig5_peak_torque", at50.tau_max))
headline("knee flexion / extension from touchdown at 50 J (rad)", "0.6 / 0.45",
         string.format("%.2f / %.2f", at50.flexion, at50.extension),
         residual("fig5_flexion", at50.flexion) .. " / " .. residual("fig5_extension", at50.extension))
headline("rectified knee stiffness, mean of 25 / 30 / 40 J (N m/rad)", "about 45",
         string.format("%.1f", stiffness_sum / 3), residual("fig5b_stiffness", stiffness_sum / 3))
headline("rectified knee stiffness over the speed changes (N m/rad)", "energy level alone",
         string.format("%.1f .. %.1f", band_low, band_high))
