-- Rough ground: does dead-beat planning on SLIPic carry over to the articulated leg on terrain it
-- has not seen (issue 10)? The fig2 leg's masses on 0.25 m segments (the leg Fig. 4 used before
-- the paper preset; on the paper leg one ODE step of a 2 m/s hop needs a friction coefficient of
-- 1.18, so every run counts as slipping) runs 8 hops at 2.0 m/s from a 0.5 m apex over
-- hop.terrain.random_steps (width 0.6 m), planned hop by hop with SLIPic:
-- - plain: today's planner on SLIPic whose point foot stands on any foothold (edges allowed);
-- - aware: footholds 3 cm from every step edge, trading up to 3 mm of apex height or 0.2 m/s of
--   apex speed, looking two hops ahead.
-- A run succeeds when the ODE leg completes every hop with every apex within 5 mm of 0.5 m, and
-- no hop touches down at a step edge or slides (the simulated foot slides as friction allows; a
-- looser count, without that condition, is printed too).
-- Then the difficulty curve: the success rate against max_height, for SLIPic alone (its own
-- plans, edges allowed) and for the ODE leg with either planner.
-- The default is small, for ctest; the study of the issue is
--   hoplab run scripts/rough_terrain.lua --out out/rough_terrain --set seeds=100 \
--     --set curve_seeds=20 --set curve_step=0.02
-- (scripts/reproduce runs that, with mu = 1 and mu = 0.6). Other seeds: --set first_seed=1001;
-- the ground's friction coefficient: --set mu=0.6 (default 1).
local seeds = params.seeds or 4
local first_seed = params.first_seed or 1
local curve_seeds = params.curve_seeds or 2
local curve_step = params.curve_step or 0.08 -- max_height from 0.02 to 0.10 in these steps
local y0, vx0, hops, tolerance = 0.5, 2.0, 8, 5e-3
local mu = params.mu or 1

local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
local aware_options = {foothold_margin = 0.03, y_tolerance = 0.003, vx_tolerance = 0.2,
                       lookahead = 2}

local function terrain(seed, max_height)
  return hop.terrain.random_steps{seed = seed, length = 10, width = 0.6, max_height = max_height}
end

local function planner(aware)
  if not aware then return hop.deadbeat{model = hop.slipic{leg = leg, edge_contact = "allow"}} end
  local options = {model = hop.slipic{leg = leg}}
  for key, value in pairs(aware_options) do options[key] = value end
  return hop.deadbeat(options)
end

-- {held = every apex within tolerance, clean = held and no edge contact or slipping, ...}
local function judge(ok, result_hops)
  local held = ok and #result_hops == hops
  local clean, adjusted = held, 0
  for _, h in ipairs(result_hops) do
    if not h.ok or math.abs(h.y - y0) > tolerance then held, clean = false, false end
    if h.edge_contact or (h.slipping_steps or 0) > 0 then clean = false end
    if h.adjusted then adjusted = adjusted + 1 end
  end
  return {held = held, clean = clean, adjusted = adjusted, hops = #result_hops}
end

local function run_leg(seed, max_height, aware)
  local sim = hop.legsim{leg = leg, terrain = terrain(seed, max_height), mu = mu}
  local run = sim:run{y = y0, vx = vx0, steps = hops, planner = planner(aware)}
  local verdict = judge(run.ok, run.hops)
  verdict.reason = run.reason
  return verdict
end

local function run_model(seed, max_height)
  local model = hop.slipic{leg = leg, edge_contact = "allow"}
  local result = model:trajectory{y = y0, vx = vx0, steps = hops, dt = 1e-2,
                                 terrain = terrain(seed, max_height), planner = planner(false)}
  return judge(result.ok, result.hops)
end

-- The study at max_height 0.05 m.
local runs = hop.trace{columns = {"seed", "plain", "plain_held", "plain_hops", "aware",
                                  "aware_held", "aware_hops", "aware_adjusted"}}
local count = {plain = 0, plain_held = 0, aware = 0, aware_held = 0, adjusted = 0}
for seed = first_seed, first_seed + seeds - 1 do
  local plain, aware = run_leg(seed, 0.05, false), run_leg(seed, 0.05, true)
  local function bit(b) return b and 1 or 0 end
  runs:push{seed = seed, plain = bit(plain.clean), plain_held = bit(plain.held),
            plain_hops = plain.hops, aware = bit(aware.clean), aware_held = bit(aware.held),
            aware_hops = aware.hops, aware_adjusted = aware.adjusted}
  count.plain = count.plain + bit(plain.clean)
  count.plain_held = count.plain_held + bit(plain.held)
  count.aware = count.aware + bit(aware.clean)
  count.aware_held = count.aware_held + bit(aware.held)
  count.adjusted = count.adjusted + aware.adjusted
  if not aware.clean then
    print(string.format("  seed %d, foothold-aware: %s", seed, aware.reason or "an edge or a slip"))
  end
end
runs:csv("rough_terrain_runs.csv")
print(string.format("Rough ground (max_height 0.05 m, seeds %d..%d, mu %g): the ODE leg completes " ..
                    "%d hops with every apex within 5 mm and no edge contact or slide", first_seed,
                    first_seed + seeds - 1, mu, hops))
print(string.format("  foothold-aware planner: %d of %d (%d of its %d hops adjusted)", count.aware,
                    seeds, count.adjusted, seeds * hops))
print(string.format("  plain planner:          %d of %d", count.plain, seeds))
print(string.format("  without the edge/slip condition: %d (aware) and %d (plain) of %d",
                    count.aware_held, count.plain_held, seeds))

-- The difficulty curve.
local curve = hop.trace{columns = {"max_height", "seeds", "slipic", "ode_plain", "ode_aware"},
                        units = {max_height = "m"}}
print("Difficulty curve (success rate; SLIPic alone: its own plans, apex within 5 mm):")
for i = 0, math.floor((0.10 - 0.02) / curve_step + 1e-9) do
  local max_height = math.floor((0.02 + i * curve_step) * 1e4 + 0.5) / 1e4
  local slipic, plain, aware = 0, 0, 0
  for seed = first_seed, first_seed + curve_seeds - 1 do
    if run_model(seed, max_height).held then slipic = slipic + 1 end
    if run_leg(seed, max_height, false).clean then plain = plain + 1 end
    if run_leg(seed, max_height, true).clean then aware = aware + 1 end
  end
  curve:push{max_height = max_height, seeds = curve_seeds, slipic = slipic / curve_seeds,
             ode_plain = plain / curve_seeds, ode_aware = aware / curve_seeds}
  print(string.format("  max_height %.2f m: SLIPic %.2f, ODE leg plain %.2f, foothold-aware %.2f",
                      max_height, slipic / curve_seeds, plain / curve_seeds, aware / curve_seeds))
end
curve:csv("rough_terrain_curve.csv")
hop.plot{out = "rough_terrain_curve.png", xlabel = "max_height (m)", ylabel = "success rate",
         title = string.format("8 hops at 2 m/s over random steps (%d seeds a point)", curve_seeds),
         yrange = {0, 1.05}, key = "bottom left",
         series = {  -- where the rates coincide, SLIPic alone (drawn last, dashed) stays visible
           {trace = curve, x = "max_height", y = "ode_plain", kind = "linespoints",
            label = "ODE leg, plain planner", line_color = "red"},
           {trace = curve, x = "max_height", y = "ode_aware", kind = "linespoints",
            label = "ODE leg, foothold-aware planner", line_color = "green"},
           {trace = curve, x = "max_height", y = "slipic", kind = "linespoints",
            label = "SLIPic alone (edges allowed; dashed)", dash = "dashed", line_color = "blue"},
         }}

print(string.format("headline: | Rough ground | ODE leg over %d random step terrains, mu %g, 8 " ..
                    "hops within 5 mm, no edge or slide: foothold-aware / plain planner | >= 99 " ..
                    "of 100 (target) | %d / %d of %d | - |", seeds, mu, count.aware,
                    count.plain, seeds))
-- Issue 10's target was at least 99 % of the runs with the foothold-aware planner, met by a
-- leg whose stance foot was pinned; on the physical leg (contact and friction in every phase,
-- issue 22) it is printed, and what is checked is that planning for footholds helps.
print(string.format("  the target, >= 99 %% foothold-aware: %s", count.aware >=
                    math.ceil(0.99 * seeds) and "met" or "NOT MET on the physical leg"))
assert(count.aware >= count.plain, "the foothold-aware planner did worse than the plain one")
