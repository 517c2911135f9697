-- Viability (issue 12): from which apex states can some sequence of angles of attack keep the
-- runner from falling, how many choices does each state leave, and how much ground-height
-- disturbance can it take?
--   (1) The plain SLIP of the viability literature (Heim and Sproewitz; vibly's SLIP demo):
--       m = 80 kg, k = 8200 N/m, l0 = 1 m, at the energy of an apex of 0.85 m at 5.5 m/s; states
--       s = m g y / E from 0.1 to 1 (180 values, 1 excluded), alpha from -10 to 70 deg from the
--       vertical (161 values). The time, the viable state-action pairs, the kernel's bounds in s.
--   (2) The Fig. 2 robot (5.4 kg, 4000 N/m, l0 = 0.30 m) at E = 35 J: SLIP against SLIPic with
--       the forward and the backward knee, the kernel of each and the states that stay viable
--       when the next stance is on ground raised or lowered by up to 2, 5 and 8 cm.
-- The default grids are small, for ctest; the study of the issue is
--   hoplab run scripts/viability.lua --out out/viability --set full=1
-- (scripts/reproduce runs that).
local full = (params.full or 0) ~= 0
local deg = hop.deg

local function count(list, value)
  local n = 0
  for _, v in ipairs(list) do if v == value then n = n + 1 end end
  return n
end

-- s = 0.1, 0.105, ..., 0.995: n values from a, b excluded.
local function half_open(a, b, n)
  return hop.range(a, b - (b - a) / n, n)
end

-- (1) The 80 kg SLIP --------------------------------------------------------------------------
local human = hop.slip{m = 80, k = 8200, l0 = 1, g = 9.81}
local E_human = 80 * 9.81 * 0.85 + 0.5 * 80 * 5.5 ^ 2
local n_s, n_alpha = full and 180 or 45, full and 161 or 41
local v = hop.viability{model = human, state = {s = half_open(0.1, 1, n_s)}, E = E_human,
                        action = {alpha = hop.range(deg(-10), deg(70), n_alpha)}}
v.pairs:csv("slip80_pairs.csv")
v.states:csv("slip80_states.csv")
hop.plot{trace = v.pairs, x = "s", y = "alpha", kind = "image", color = "s_next",
         group = "failure", label = v.failures, outline = "viable", out = "slip80_map.png",
         xlabel = "s = m g y / E (apex height as a share of the energy, dimensionless)",
         title = "SLIP 80 kg: state-action map (next s or failure), viable set outlined"}
hop.plot{trace = v.states, x = "s", y = {"measure", "weighted_measure"},
         xlabel = "s = m g y / E (dimensionless)",
         ylabel = "measure, weighted_measure (fractions, 0 to 1)",
         out = "slip80_measure.png", title = "SLIP 80 kg: measure of each state"}

assert(v.kernel_size > 0 and v.kernel_size < #v.states, "the kernel is a proper subset")
assert(v.viable_pairs == count(v.pairs:column("viable"), 1), "viable pairs = the viable column")
print(string.format("SLIP 80 kg, %d x %d grid: %.3f s, %d viable pairs, kernel %d of %d " ..
                    "states, s in [%.3f, %.3f], %d rounds", n_s, n_alpha, v.seconds,
                    v.viable_pairs, v.kernel_size, #v.states, v.kernel_lower, v.kernel_upper,
                    v.iterations))
-- The headline rows hold what the run computes (the time is on the line above), with the
-- residual column of the others, so docs/PAPER.md's table can equal a run's (scripts/reproduce).
print(string.format("headline: | Viability | SLIP 80 kg, %d x %d map: viable pairs, kernel in " ..
                    "s | - | %d, [%.3f, %.3f] | - |", n_s, n_alpha, v.viable_pairs,
                    v.kernel_lower, v.kernel_upper))

-- (2) The Fig. 2 robot at 35 J: SLIP, SLIPic forward, SLIPic backward --------------------------
-- Apex heights from l0 cos(60 deg) = 0.15 m, the lowest at which the leg can be placed at the
-- largest alpha, to the energy's reach (0.661 m), every 5 mm.
local E = 35
local heights = hop.range(0.15, 0.66, full and 103 or 18)
local alphas = hop.range(deg(-10), deg(60), full and 141 or 36)
local ranges = {0.02, 0.05, 0.08}
local disturbance = hop.range(-0.08, 0.08, 17)  -- every cm
local models = {
  {name = "SLIP", model = hop.slip{m = 5.4, k = 4000, l0 = 0.30}},
  {name = "SLIPic forward", model = hop.slipic{leg = hop.leg{knee = "forward"}}},
  {name = "SLIPic backward", model = hop.slipic{leg = hop.leg{knee = "backward"}}},
}

-- The robust entry of range r (the grid's |d| nearest r).
local function robust_at(result, r)
  for _, set in ipairs(result.robust) do
    if math.abs(set.range - r) < 1e-9 then return set end
  end
  error("no robust set for " .. r .. " m on this disturbance grid")
end

local rows = {}
print("\nFig. 2 robot at 35 J: " .. #heights .. " apex heights, " .. #alphas ..
      " alphas, ground offsets " .. #disturbance .. " in [-8, 8] cm")
print("| model | kernel (states) | kernel apex heights (m) | viable pairs | robust states " ..
      "+-2 / 5 / 8 cm | robust kernel +-2 / 5 / 8 cm |")
print("|---|---|---|---|---|---|")
for _, entry in ipairs(models) do
  local r = hop.viability{model = entry.model, state = {y = heights}, E = E,
                          action = {alpha = alphas}, terrain_disturbance = disturbance}
  local file = entry.name:lower():gsub(" ", "_")
  r.states:csv("robot_" .. file .. "_states.csv")
  r.pairs:csv("robot_" .. file .. "_pairs.csv")
  hop.plot{trace = r.pairs, x = "y", y = "alpha", kind = "image", color = "y_next",
           group = "failure", label = r.failures, outline = "viable",
           out = "robot_" .. file .. "_map.png",
           title = entry.name .. " at 35 J: state-action map, viable set outlined"}
  local states, kernels = {}, {}
  for i, range in ipairs(ranges) do
    local set = robust_at(r, range)
    assert(set.kernel <= set.states and set.states <= r.kernel_size, "robust sets are nested")
    states[i], kernels[i] = set.states, set.kernel
  end
  rows[#rows + 1] = {name = entry.name, result = r, states = states, kernels = kernels}
  print(string.format("| %s | %d of %d | %.3f - %.3f | %d | %d / %d / %d | %d / %d / %d |",
                      entry.name, r.kernel_size, #heights, r.kernel_lower, r.kernel_upper,
                      r.viable_pairs, states[1], states[2], states[3], kernels[1], kernels[2],
                      kernels[3]))
end

-- The robust margin of every state, side by side.
local series = {}
for i, row in ipairs(rows) do
  series[i] = {trace = row.result.states, x = "y", y = "robust_margin", kind = "linespoints",
               label = row.name}
end
hop.plot{series = series, out = "robot_robust_margin.png",
         title = "Fig. 2 robot at 35 J: ground offset each apex height tolerates at the next stance"}

local slip, forward, backward = rows[1], rows[2], rows[3]
print(string.format("headline: | Viability | robot at 35 J: kernel states SLIP / SLIPic fwd / " ..
                    "bwd | - | %d / %d / %d | - |", slip.result.kernel_size,
                    forward.result.kernel_size, backward.result.kernel_size))
for i, range in ipairs(ranges) do
  print(string.format("headline: | Viability | robot at 35 J: states robust to +-%d cm, SLIP / " ..
                      "SLIPic fwd / bwd | SLIPic much more robust | %d / %d / %d | - |",
                      math.floor(range * 100 + 0.5), slip.states[i], forward.states[i],
                      backward.states[i]))
end
