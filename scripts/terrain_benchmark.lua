-- Terrain benchmark with a feasibility oracle (issue 25): families of terrains over difficulty,
-- 8 hops at the commanded apex (0.5 m, vx of the instance) from x = 0, planned with SLIPic of the
-- 0.25 m-segment leg, foothold-aware (margin 0.03 m, y_tolerance 3 mm, vx_tolerance 0.2 m/s,
-- swing_clearance 1 cm, horizon 3), run by SLIPic alone and by the ODE leg (hop.legsim, mu = 1).
-- For every instance the oracle (deadbeat:crossing: every sequence of the planner's hop
-- candidates, depth-first with apex states deduplicated) says whether the model could cross it
-- at all; the planner's score is the fraction of model-feasible instances it crosses. An
-- instance the oracle calls infeasible is explained by the constraint the planner names for
-- the hop it cannot plan (reach, height, foothold; the run's hops[k].infeasible).
-- SLIPic crosses when every hop completes; the ODE leg when every hop completes with no edge
-- contact.
-- Writes terrain_benchmark_instances.csv (one row per instance), terrain_benchmark.csv (per
-- family and level) and terrain_benchmark.png.
-- The default is small, for ctest; the study is
--   hoplab run scripts/terrain_benchmark.lua --out out/terrain_benchmark --set full=1
-- (scripts/reproduce runs that). Other options: --set seeds=N, --set horizon=H, --set ode=0.
local full = (params.full or 0) ~= 0
local seeds = params.seeds or (full and 20 or nil)  -- nil: each family's reduced_seeds
local horizon = params.horizon or 3
local with_ode = (params.ode or 1) ~= 0
local hops, y0 = 8, 0.5

local leg = hop.leg{thigh = {length = 0.25, com = 0.075}, shank = {length = 0.25, com = 0.10}}
local planner_options = {foothold_margin = 0.03, y_tolerance = 0.003, vx_tolerance = 0.2,
                         swing_clearance = 0.01}

local function random_steps(seed, width, max_height)
  return hop.terrain.random_steps{seed = seed, length = 10, width = width, max_height = max_height}
end

-- The families: each makes an instance {terrain=, vx=, planner=(extra planner options)} for a
-- difficulty level and a seed; `levels` run with full=1, `reduced` in ctest with the seeds
-- `reduced_seeds` (default {1, 2}: ctest time); `noisy`: the
-- planner does not know the ground (SLIPic need not cross every feasible instance). A new
-- family is one more entry.
local families = {
  {name = "height", unit = "m", levels = {0.02, 0.04, 0.06, 0.08}, reduced = {0.06},
   instance = function(level, seed)
     return {terrain = random_steps(seed, 0.5, level), vx = 2.2}
   end},
  {name = "width", unit = "m", levels = {0.8, 0.6, 0.5, 0.4}, reduced = {0.4},
   reduced_seeds = {1},
   instance = function(level, seed)
     return {terrain = random_steps(seed, level, 0.05), vx = 2.2}
   end},
  {name = "speed", unit = "m/s", levels = {1.8, 2.2, 2.6}, reduced = {2.6},
   reduced_seeds = {1},
   instance = function(level, seed)
     return {terrain = random_steps(seed, 0.5, 0.05), vx = level}
   end},
  -- The planner's map off by `level` (standard deviation) per step; the oracle and the run on
  -- the true ground. Plain: the margin of the others; robust: noise_margin = 3 (a foothold clear
  -- of the touchdown's shift for a 3-sigma height error, else the plain plan).
  -- A ramp of `level` rad up 6 cm, 1 m level, and down again (odd seeds; even: down first),
  -- from a start that moves with the seed (the apex target is absolute: a long climb would be
  -- infeasible by height alone).
  {name = "slope", unit = "rad", levels = {0.05, 0.1, 0.2, 0.3}, reduced = {0.2},
   instance = function(level, seed)
     local rise, start = (seed % 2 == 1 and 1 or -1) * 0.06, 0.8 + 0.07 * seed
     local run = math.abs(rise) / math.tan(level)
     return {terrain = hop.terrain.polyline{points = {{start, 0}, {start + run, rise},
                                                      {start + run + 1, rise},
                                                      {start + 2 * run + 1, 0}}},
             vx = 2.2}
   end},
  -- Four gaps `level` wide in level ground, 1.3 m apart from one that moves with the seed.
  {name = "gap", unit = "m", levels = {0.1, 0.2, 0.3, 0.4}, reduced = {0.2},
   instance = function(level, seed)
     local gaps = {}
     for i = 0, 3 do
       local begin = 1.0 + 0.07 * seed + 1.3 * i
       gaps[#gaps + 1] = {begin, begin + level}
     end
     return {terrain = hop.terrain.gaps{gaps = gaps, terrain = 0}, vx = 2.2}
   end},
  -- Two stairs of `level` rise every 0.5 m, up, a 0.5 m landing and down (odd seeds), or down
  -- (even seeds).
  {name = "stairs", unit = "m", levels = {0.02, 0.04, 0.06, 0.08}, reduced = {0.06},
   instance = function(level, seed)
     return {terrain = hop.terrain.stairs{rise = level, run = 0.5, count = 2,
                                          start = 0.8 + 0.07 * seed, landing = 0.5,
                                          direction = seed % 2 == 1 and "up_down" or "down"},
             vx = 2.2}
   end},
  -- hop.terrain.mixed with every size scaled by `level`.
  {name = "mixed", unit = "scale", levels = {0.5, 1, 1.5}, reduced = {1},
   reduced_seeds = {1},
   instance = function(level, seed)
     return {terrain = hop.terrain.mixed{seed = seed, length = 10, max_height = 0.04 * level,
                                         max_slope = 0.1 * level, max_gap = 0.2 * level,
                                         stair_rise = 0.03 * level},
             vx = 2.2}
   end},
  {name = "noise", unit = "m", levels = {0.005, 0.01, 0.02, 0.03}, reduced = {0.02},
   reduced_seeds = {2}, noisy = true,
   instance = function(level, seed)
     return {terrain = random_steps(seed, 0.5, 0.05), vx = 2.2,
             planner = {terrain_noise = level, noise_seed = seed}}
   end},
  {name = "noise_robust", unit = "m", levels = {0.005, 0.01, 0.02, 0.03}, reduced = {0.02},
   reduced_seeds = {2}, noisy = true,
   instance = function(level, seed)
     return {terrain = random_steps(seed, 0.5, 0.05), vx = 2.2,
             planner = {terrain_noise = level, noise_seed = seed, noise_margin = 3}}
   end},
}

local function planner(extra, h)
  local options = {model = hop.slipic{leg = leg}, horizon = h}
  for key, value in pairs(planner_options) do options[key] = value end
  for key, value in pairs(extra or {}) do options[key] = value end
  return hop.deadbeat(options)
end

-- {crossed=, constraint=}: the constraint the planner names, or the run's failure.
local function verdict(run)
  local crossed = run.ok and #run.hops == hops
  for _, h in ipairs(run.hops) do
    if h.edge_contact then crossed = false end
  end
  local last = run.hops[#run.hops]
  local constraint = ""
  if not crossed then
    constraint = (last and last.infeasible and last.infeasible.constraint) or run.failure or
                 "edge_contact"
  end
  return {crossed = crossed, constraint = constraint, hops = #run.hops}
end

local function run_slipic(instance)
  local model = hop.slipic{leg = leg}
  return verdict(model:trajectory{y = y0, vx = instance.vx, steps = hops, dt = 1e-2,
                                  terrain = instance.terrain,
                                  planner = planner(instance.planner, horizon)})
end

local function run_ode(instance)
  local sim = hop.legsim{leg = leg, terrain = instance.terrain, mu = 1}
  return verdict(sim:run{y = y0, vx = instance.vx, steps = hops,
                         planner = planner(instance.planner, horizon)})
end

-- slipic_hops, ode_hops: the hops a run attempted (the failed one last).
local rows = hop.trace{columns = {"family", "level", "seed", "feasible", "decided", "oracle_hops",
                                  "slipic", "slipic_hops", "ode", "ode_hops", "explained"}}
local summary = hop.trace{columns = {"family", "level_index", "level", "instances", "feasible",
                                     "slipic_of_feasible", "ode_of_feasible",
                                     "infeasible_explained"}}
local constraint_names = {}
local totals = {}
for f, family in ipairs(families) do
  local total = {instances = 0, feasible = 0, slipic = 0, ode = 0, infeasible = 0, explained = 0,
                 oracle_missed = 0}
  for l, level in ipairs(full and family.levels or family.reduced) do
    local count = {instances = 0, feasible = 0, slipic = 0, ode = 0, infeasible = 0, explained = 0,
                   oracle_missed = 0}
    local seed_list = family.reduced_seeds or {1, 2}
    if seeds then
      seed_list = {}
      for seed = 1, seeds do seed_list[seed] = seed end
    end
    for _, seed in ipairs(seed_list) do
      local instance = family.instance(level, seed)
      -- The oracle plans on the true ground, with the planner's own rules.
      local oracle = planner(nil, 1):crossing{apex = {y = y0, vx = instance.vx}, hops = hops,
                                              terrain = instance.terrain}
      local slipic = run_slipic(instance)
      local ode = with_ode and run_ode(instance) or {crossed = false, constraint = "", hops = 0}
      local explained = ""
      count.instances = count.instances + 1
      -- A SLIPic run that crosses the true ground with the planner's rules is a witness the
      -- oracle's candidate grid can miss (its plans come from the horizon's finer search): the
      -- instance is model-feasible, and the miss is counted.
      local witnessed = not oracle.crossable and slipic.crossed and not family.noisy
      if witnessed then
        count.oracle_missed = count.oracle_missed + 1
        print(string.format("  %s %g seed %d: the oracle finds no crossing, SLIPic crosses",
                            family.name, level, seed))
      end
      if oracle.crossable or witnessed then
        count.feasible = count.feasible + 1
        if slipic.crossed then count.slipic = count.slipic + 1 end
        if ode.crossed then count.ode = count.ode + 1 end
        if not slipic.crossed then
          print(string.format("  %s %g seed %d: feasible, SLIPic does not cross (%s)",
                              family.name, level, seed, slipic.constraint))
        end
      else
        count.infeasible = count.infeasible + 1
        -- A planner whose hop has no plan names the constraint; a physical failure names itself.
        explained = slipic.constraint
        if explained ~= "" then count.explained = count.explained + 1 end
        constraint_names[explained] = (constraint_names[explained] or 0) + 1
      end
      if not oracle.decided then
        print(string.format("  %s %g seed %d: the oracle's budget ran out (undecided)",
                            family.name, level, seed))
      end
      rows:push{family = f, level = level, seed = seed,
                feasible = (oracle.crossable or witnessed) and 1 or 0,
                decided = oracle.decided and 1 or 0, oracle_hops = oracle.hops,
                slipic = slipic.crossed and 1 or 0, slipic_hops = slipic.hops,
                ode = ode.crossed and 1 or 0, ode_hops = ode.hops,
                explained = explained ~= "" and 1 or 0}
    end
    local function share(n, of) return of > 0 and n / of or 0 / 0 end
    summary:push{family = f, level_index = l, level = level, instances = count.instances,
                 feasible = share(count.feasible, count.instances),
                 slipic_of_feasible = share(count.slipic, count.feasible),
                 ode_of_feasible = share(count.ode, count.feasible),
                 infeasible_explained = share(count.explained, count.infeasible)}
    for key, n in pairs(count) do total[key] = total[key] + n end
  end
  totals[f] = total
end
rows:csv("terrain_benchmark_instances.csv")
summary:csv("terrain_benchmark.csv")

print(string.format("Terrain benchmark: 8 hops from x = 0, horizon %d, %s seeds a level%s",
                    horizon, seeds or "1 or 2", full and "" or " (reduced: ctest)"))
print("| family | instances | model-feasible | SLIPic crosses of feasible | ODE leg (mu 1) " ..
      "crosses of feasible | infeasible explained | oracle missed |")
for f, family in ipairs(families) do
  local t = totals[f]
  print(string.format("| %s | %d | %d | %d / %d | %s | %d / %d | %d |", family.name,
                      t.instances, t.feasible, t.slipic, t.feasible,
                      with_ode and string.format("%d / %d", t.ode, t.feasible) or "not run",
                      t.explained, t.infeasible, t.oracle_missed))
end
local names = {}
for name, n in pairs(constraint_names) do names[#names + 1] = string.format("%s %d", name, n) end
table.sort(names)
print("  the infeasible instances' constraints: " .. (#names > 0 and table.concat(names, ", ") or
                                                     "none"))

local series = {}
local colors = {"blue", "red", "green", "orange", "purple", "brown", "black", "cyan", "navy"}
for f, family in ipairs(families) do
  local part = hop.trace{columns = {"level_index", "feasible", "ode_of_feasible"}}
  for i = 1, #summary:column("family") do
    if summary:column("family")[i] == f then
      part:push{level_index = summary:column("level_index")[i],
                feasible = summary:column("feasible")[i],
                ode_of_feasible = summary:column("ode_of_feasible")[i]}
    end
  end
  series[#series + 1] = {trace = part, x = "level_index", y = "feasible", kind = "linespoints",
                         label = family.name .. ": model-feasible", line_color = colors[f]}
  if with_ode then
    series[#series + 1] = {trace = part, x = "level_index", y = "ode_of_feasible",
                           kind = "linespoints", dash = "dashed", line_color = colors[f],
                           label = family.name .. ": ODE leg crosses (of feasible)"}
  end
end
hop.plot{out = "terrain_benchmark.png", xlabel = "difficulty level (1 = easiest)",
         ylabel = "fraction", yrange = {0, 1.05}, key = "bottom left", series = series,
         title = string.format("8 hops, horizon %d, %s seeds a level", horizon,
                               seeds or "1 or 2")}

-- The targets: every feasible instance crossed by SLIPic (the planner's own model) where the
-- planner knows the ground; every infeasible one explained by a named constraint. The reduced
-- run (ctest) fails on a miss; the full study reports each miss and keeps its files.
local function target(met, message)
  if met then return end
  if not full then error(message, 0) end
  print("target missed: " .. message)
end
for f, family in ipairs(families) do
  local t = totals[f]
  target(family.noisy or t.slipic == t.feasible,
         string.format("%s: SLIPic crosses %d of %d model-feasible instances", family.name,
                       t.slipic, t.feasible))
  target(t.explained == t.infeasible,
         string.format("%s: %d of %d infeasible instances explained", family.name, t.explained,
                       t.infeasible))
end
