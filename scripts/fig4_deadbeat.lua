-- Fig. 4: dead-beat hopping on uneven ground with angle-of-attack control (paper sec. III.C).
-- SLIPic over the Fig. 4 terrain from the apex 0.5 m at 2.5 m/s, the apex held at 0.5 m, and
-- an energy step at the fourth stance (about 43.5 J -> 55 J in the paper). Writes the per-hop
-- apex table and the energy-split trace, and checks the paper's claims.
-- Run: hoplab run scripts/fig4_deadbeat.lua --out out/fig4_deadbeat
local y0, vx0, dE = 0.5, 2.5, params.dE or 11.5
local hops = params.hops or 7
local terrain = hop.terrain.steps{
  {x = 0, h = 0}, {x = 1.25, h = -0.08}, {x = 2.65, h = 0.08}, {x = 3.65, h = 0.02},
  {x = 4.85, h = 0.05}, {x = 6.35, h = -0.08}}
local commands = {{hop = 1, y = y0, vx = vx0}, {hop = 4, dE = dE}}

-- The 11.5 J step needs a stance rest length l0+ of about 0.385 m, beyond the reach of the
-- default leg's 0.2 m segments (0.356 m); this leg has 0.25 m segments and the same masses.
local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
local model = hop.slipic{leg = leg}
local m, g = 5.4, 9.81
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

-- The articulated leg in ODE, planned hop by hop with SLIPic (the paper's scheme).
local sim = hop.legsim{leg = leg, terrain = terrain}
local run = sim:run{y = y0, vx = vx0, steps = hops, planner = hop.deadbeat{model = model},
                    commands = commands}
assert(run.ok, run.reason)
local leg_apexes = hop.trace{columns = {"hop", "alpha", "dE", "x", "y", "vx", "foot_x",
                                        "foot_y", "dl", "loss", "l0_stance"}}
local leg_height, leg_speed = 0, 0
print("Fig. 4 (articulated leg in ODE, planned with SLIPic):")
for i, h in ipairs(run.hops) do
  leg_apexes:push{hop = i, alpha = h.alpha, dE = h.dE, x = h.x, y = h.y, vx = h.vx,
                  foot_x = h.touchdown.foot_x, foot_y = h.touchdown.foot_y, dl = h.dl,
                  loss = h.loss, l0_stance = h.l0_stance}
  leg_height = math.max(leg_height, math.abs(h.y - y0))
  if i >= 4 then leg_speed = math.max(leg_speed, math.abs(h.vx - vx_after) / vx_after) end
  print(string.format("  hop %d: stance at x = %.2f m, alpha %5.2f deg -> apex %.4f m at %.4f m/s",
                      i, h.touchdown.foot_x, hop.todeg(h.alpha), h.y, h.vx))
end
print(string.format("  worst apex height error %.2f mm (claim: < 5 mm); worst speed error after " ..
                    "the step %.2f %% (claim: < 1 %%)", 1e3 * leg_height, 100 * leg_speed))
leg_apexes:csv("fig4_legsim_apex.csv")
run.trace:csv("fig4_legsim_trace.csv")
assert(leg_height < 5e-3, "the articulated leg's apex left 0.5 m by more than 5 mm")
assert(leg_speed < 0.01, "the articulated leg's apex speed after the energy step is off")

local function headline(quantity, paper, measured)
  print(string.format("headline: | Fig. 4 | %s | %s | %s |", quantity, paper, measured))
end
headline("apex height held, SLIPic / ODE leg (m)", "0.5",
         string.format("0.5 +- %.0e / 0.5 +- %.4f", worst_height, leg_height))
headline("energy before -> after the 4th stance (J)", "43.5 -> 55",
         string.format("%.1f -> %.1f", E0, E0 + dE))
headline("apex speed after the energy step (m/s)", "3.27",
         string.format("%.3f / %.3f (SLIPic / ODE)", result.hops[hops].vx, run.hops[hops].vx))

local profile = terrain:profile{x_min = 0, x_max = 9}
hop.plot{out = "fig4_energy.png", trace = trace, x = "t",
         y = {"E_kin", "E_pot", "E_spring", "E_total"},
         title = "Fig. 4a: energy of SLIPic over the uneven ground", ylabel = "energy (J)"}
hop.plot{out = "fig4_path.png", title = "Fig. 4c: CoG over the Fig. 4 terrain",
         xlabel = "x (m)", ylabel = "y (m)",
         series = {
           {trace = trace, x = "x", y = "y", label = "SLIPic"},
           {trace = run.trace, x = "cog_x", y = "cog_y", label = "articulated leg (ODE)"},
           {trace = profile, x = "x", y = "h", label = "terrain"},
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
