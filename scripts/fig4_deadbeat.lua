-- Fig. 4: dead-beat hopping on uneven ground with angle-of-attack control (paper sec. III.C).
-- SLIPic over the Fig. 4 terrain from the apex 0.5 m at 2.5 m/s, the apex held at 0.5 m, and
-- an energy step at the fourth stance (about 43.5 J -> 55 J in the paper). Writes the per-hop
-- apex table and the energy-split trace, and checks the paper's claims. The leg is
-- hop.leg{preset = "paper"}, fitted to all of the paper's read-outs (scripts/fit_leg.lua). The
-- step is the paper's 11.5 J, or the largest the fourth stance can store with its rest length
-- a reach margin (5 mm) short of the stretched knee, where eq. 12's torques grow without bound.
-- Run: hoplab run scripts/fig4_deadbeat.lua --out out/fig4_deadbeat
local leg = hop.leg{preset = "paper"}
local step = hop.leg_readouts{leg = leg, targets = {"fig4_energy_step"}}.fig4_energy_step
local y0, vx0, dE = 0.5, 2.5, params.dE or math.min(11.5, step.value)
local hops = params.hops or 7
local terrain = hop.terrain.steps{
  {x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08}, {x = 3.65, h = 0.02},
  {x = 4.85, h = 0.05}, {x = 6.35, h = -0.08}}
local commands = {{hop = 1, y = y0, vx = vx0}, {hop = 4, dE = dE}}

local model = hop.slipic{leg = leg}
local m, g = leg:params().total_mass, 9.81
local E0 = m * g * y0 + 0.5 * m * vx0 ^ 2
local vx_after = math.sqrt(2 * (E0 + dE - m * g * y0) / m)  -- apex speed the new energy implies

local planner = hop.deadbeat{model = model}
local result = model:trajectory{y = y0, vx = vx0, steps = hops, dt = 1e-3,
                                       terrain = terrain, planner = planner, commands = commands}
assert(result.ok, result.reason)
local trace = result.trace

local apexes = hop.trace{columns = {"hop", "alpha", "dE", "x", "y", "vx", "foot_x", "foot_y",
                                    "dl", "loss", "l0_stance"}}
local worst_height, worst_speed = 0, 0
for i, h in ipairs(result.hops) do
  apexes:push{hop = i, alpha = h.alpha, dE = h.dE, x = h.x, y = h.y, vx = h.vx,
              foot_x = h.touchdown.foot_x, foot_y = h.touchdown.foot_y, dl = h.dl,
              loss = h.loss, l0_stance = h.l0_stance}
  worst_height = math.max(worst_height, math.abs(h.y - y0))
  if i >= 4 then worst_speed = math.max(worst_speed, math.abs(h.vx - vx_after) / vx_after) end
end
apexes:csv("fig4_slipic_apex.csv")
trace:csv("fig4_slipic_trace.csv")

print("Fig. 4 (SLIPic, dead-beat alpha):")
for i, h in ipairs(result.hops) do
  print(string.format("  hop %d: stance at x = %.2f m on h = %+.2f m, alpha %5.2f deg, dE %4.1f J" ..
                      " -> apex %.6f m at %.4f m/s", i, h.touchdown.foot_x, h.touchdown.foot_y,
                      hop.todeg(h.alpha), h.dE, h.y, h.vx))
end
print(string.format("  paper: stances near x = 0.6, 1.9, 3.15, 4.2, 5.6, 7.25 m; " ..
                    "43.5 J -> 55 J, 2.5 -> 3.27 m/s"))
print(string.format("  energy %.2f J -> %.2f J; apex speed after the step %.4f m/s " ..
                    "(the new energy implies %.4f)", E0, E0 + dE, result.hops[hops].vx, vx_after))
print(string.format("  worst apex height error %.2e m (claim: < 1e-6); worst speed error %.2e " ..
                    "(claim: < 1 %%)", worst_height, worst_speed))
assert(worst_height < 1e-6, "SLIPic apex height drifted")
assert(worst_speed < 0.01, "apex speed after the energy step is off")

-- The articulated leg in ODE, planned hop by hop with SLIPic (the paper's scheme), on ground of
-- friction mu: the paper leg's touchdown impulse leans |P_t|/P_n = 1.1 (eq. 5), so at mu = 1
-- its foot slides at every touchdown, which SLIPic does not model; with mu = 1.5 it sticks.
local function run_leg(mu)
  local sim = hop.legsim{leg = leg, terrain = terrain, mu = mu}
  local run = sim:run{y = y0, vx = vx0, steps = hops, planner = hop.deadbeat{model = model},
                      commands = commands}
  assert(run.ok, run.reason)
  local height, speed, slid = 0, 0, 0
  for i, h in ipairs(run.hops) do
    height = math.max(height, math.abs(h.y - y0))
    if i >= 4 then speed = math.max(speed, math.abs(h.vx - vx_after) / vx_after) end
    if h.sliding_impact then slid = slid + 1 end
  end
  return run, height, speed, slid
end
local mu = params.mu or 1
local run, leg_height, leg_speed, slid = run_leg(mu)
local _, stick_height, stick_speed = run_leg(1.5)
local leg_apexes = hop.trace{columns = {"hop", "alpha", "dE", "x", "y", "vx", "foot_x",
                                        "foot_y", "dl", "loss", "l0_stance"}}
print(string.format("Fig. 4 (articulated leg in ODE, planned with SLIPic, mu = %g):", mu))
for i, h in ipairs(run.hops) do
  leg_apexes:push{hop = i, alpha = h.alpha, dE = h.dE, x = h.x, y = h.y, vx = h.vx,
                  foot_x = h.touchdown.foot_x, foot_y = h.touchdown.foot_y, dl = h.dl,
                  loss = h.loss, l0_stance = h.l0_stance}
  print(string.format("  hop %d: stance at x = %.2f m, alpha %5.2f deg -> apex %.4f m at %.4f m/s%s",
                      i, h.touchdown.foot_x, hop.todeg(h.alpha), h.y, h.vx,
                      h.sliding_impact and " (touchdown slid)" or ""))
end
print(string.format("  worst apex height error %.2f mm, worst speed error after the step %.2f %% " ..
                    "(%d of %d touchdowns slid)", 1e3 * leg_height, 100 * leg_speed, slid, hops))
print(string.format("  with mu = 1.5 (the foot sticks): %.2f mm and %.2f %% (claims: < 5 mm, < 1 %%)",
                    1e3 * stick_height, 100 * stick_speed))
leg_apexes:csv("fig4_legsim_apex.csv")
run.trace:csv("fig4_legsim_trace.csv")
assert(stick_height < 5e-3, "the articulated leg's apex left 0.5 m by more than 5 mm")
assert(stick_speed < 0.01, "the articulated leg's apex speed after the energy step is off")

local fourth = run.hops[4]
print(string.format("  the ODE leg's 4th stance: l0+ %.4f m, peak torque demand %.1f N m, %d " ..
                    "saturated steps, early lift-off %s", fourth.l0_stance, fourth.peak_demand,
                    fourth.saturated_steps, tostring(fourth.early_liftoff)))
local function headline(quantity, paper, measured, residual)
  print(string.format("headline: | Fig. 4 | %s | %s | %s | %s |", quantity, paper, measured,
                      residual or "-"))
end
headline(string.format("apex height held, SLIPic / ODE leg at mu %g / at mu 1.5 (m)", mu), "0.5",
         string.format("0.5 +- %.0e / 0.5 +- %.4f / 0.5 +- %.4f", worst_height, leg_height,
                       stick_height))
headline("energy before -> after the 4th stance (J)", "43.5 -> 55",
         string.format("%.1f -> %.1f", E0, E0 + dE))
headline("largest energy step the 4th stance can store, 5 mm reach margin (J)", ">= 11.5",
         string.format("%.2f", step.value), string.format("%+.2f", step.residual))
headline("ODE leg's 4th stance: peak torque demand (N m), saturated steps", "-",
         string.format("%.1f, %d", fourth.peak_demand, fourth.saturated_steps))
headline("apex speed after the energy step (m/s)", "3.27",
         string.format("%.3f / %.3f (SLIPic / ODE)", result.hops[hops].vx, run.hops[hops].vx))

local profile = terrain:profile{x_min = 0, x_max = 9}
-- Fig. 4a: the energy split of SLIPic (solid) and of the ODE leg (dashed: E_kin_cog, the CoG's
-- kinetic energy, for E_kin), with the stance of the energy step shaded.
-- The 4th stance in the trace: the 4th run of phase = 1 rows.
local function stance_times(tr, n)
  local t, phase, count, from = tr:column("t"), tr:column("phase"), 0, nil
  for i = 1, #t do
    if phase[i] == 1 and (i == 1 or phase[i - 1] ~= 1) then
      count = count + 1
      if count == n then from = t[i] end
    end
    if from and phase[i] == 1 and (i == #t or phase[i + 1] ~= 1) then return from, t[i] end
  end
  error("the trace has fewer than " .. n .. " stances")
end
local td, lo = stance_times(trace, 4)
local E_top = E0 + dE + 5
local marker = hop.trace{columns = {"t", "low", "high"}, units = {low = "J", high = "J"},
                         data = {t = {td, lo}, low = {0, 0}, high = {E_top, E_top}}}
local energy_series = {
  {trace = marker, x = "t", y = {"low", "high"}, kind = "band", line_color = "grey",
   label = string.format("4th stance: +%.1f J pre-compression", dE)},
}
local parts = {{"E_kin", "E_kin_cog", "kinetic"}, {"E_pot", "E_pot", "potential"},
               {"E_spring", "E_spring", "virtual spring"}, {"E_total", "E_total", "total"}}
local part_colours = {"blue", "red", "green", "black"}
for i, part in ipairs(parts) do
  energy_series[#energy_series + 1] = {trace = trace, x = "t", y = part[1],
                                       line_color = part_colours[i],
                                       label = part[3] .. ", SLIPic"}
  energy_series[#energy_series + 1] = {trace = run.trace, x = "t", y = part[2],
                                       line_color = part_colours[i], dash = "dashed",
                                       label = part[3] .. ", ODE leg"}
end
hop.plot{out = "fig4_energy.png", series = energy_series, yrange = {0, E_top}, width = 1200,
         height = 650, title = "Fig. 4a: energy split over the uneven ground\n" ..
                               "SLIPic solid, the ODE leg dashed; shaded: the energy step",
         xlabel = "t (s)", ylabel = "energy (J)"}
hop.plot{out = "fig4_path.png", title = "Fig. 4c: CoG over the Fig. 4 terrain",
         xlabel = "x (m)", ylabel = "y (m)",
         series = {  -- SLIPic lies on the ODE leg: drawn over it, dashed, so both show
           {trace = run.trace, x = "cog_x", y = "cog_y", label = "articulated leg (ODE)",
            line_color = "red"},
           {trace = profile, x = "x", y = "h", label = "terrain", line_color = "black"},
           {trace = trace, x = "x", y = "y", label = "SLIPic (dashed)", dash = "dashed",
            line_color = "blue"},
         }}
hop.plot{out = "fig4_speed.png", title = "Fig. 4b: apex speed per hop", xlabel = "hop",
         ylabel = "apex speed (m/s)",
         series = {
           {trace = apexes, x = "hop", y = "vx", label = "SLIPic", kind = "linespoints"},
           {trace = leg_apexes, x = "hop", y = "vx", label = "articulated leg (ODE)",
            kind = "linespoints"},
         }}
hop.animate{run = run, terrain = terrain, out = "run.html",
            title = "Fig. 4: dead-beat hopping of the ODE leg, +11.5 J at the fourth stance"}
