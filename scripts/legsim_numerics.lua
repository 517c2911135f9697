-- The ODE leg's numerics (issue 22): how the default time step dt = 1e-4 s does against dt -> 0.
-- For each gait, 10 hops at dt = 2e-4, 1e-4, 5e-5 and 2.5e-5 s; the last apex extrapolated to
-- dt -> 0 from the two finest (Richardson, first order: y0 = 2 y(dt/2) - y(dt)); each dt's error
-- against it, the observed order, and the largest energy residual per hop (change of mechanical
-- energy less the actuators' and the ground's work) against the actuator work of that hop.
-- Gaits: the paper leg at Fig. 2 (apex 0.5 m, 2.5 m/s, SLIPic's periodic alpha; an unstable
-- orbit, slope 1.4, which amplifies every error) on ground that holds its touchdown (mu 1.5)
-- and on mu = 1 (its touchdowns slide); the paper leg at its stable Fig. 3 gait (E = 35 J,
-- alpha 12 deg, apex 0.3072 m).
-- Run: hoplab run scripts/legsim_numerics.lua --out out/legsim_numerics
local leg = hop.leg{preset = "paper"}
local hops = params.hops or 10
local steps = {2e-4, 1e-4, 5e-5, 2.5e-5}
local fig2_alpha = hop.slipic{leg = leg}:periodic_alpha{y = 0.5, vx = 2.5}.alpha
local gaits = {
  {name = "Fig. 2, mu 1.5", mu = 1.5, y = 0.5, vx = 2.5, alpha = fig2_alpha},
  {name = "Fig. 2, mu 1", mu = 1, y = 0.5, vx = 2.5, alpha = fig2_alpha},
  {name = "Fig. 3 stable, mu 1", mu = 1, y = 0.3072, vx = 2.633, alpha = hop.deg(12)},
}
local table_rows = hop.trace{columns = {"gait", "dt", "apex", "error", "residual_fraction"},
                             units = {dt = "s", apex = "m", error = "m"}}

-- The last apex of the run and the largest |residual| / actuator work over its hops.
local function run(gait, dt)
  local r = hop.legsim{leg = leg, dt = dt, mu = gait.mu}:run{y = gait.y, vx = gait.vx,
                                                              alpha = gait.alpha, steps = hops}
  assert(r.ok, r.reason)
  local worst = 0
  for _, h in ipairs(r.hops) do
    worst = math.max(worst, math.abs(h.energy_residual) / math.max(math.abs(h.actuator_work), 1e-9))
  end
  return r.hops[hops].y, worst
end

local default_error, default_residual = 0, 0
for g, gait in ipairs(gaits) do
  local apex, residual = {}, {}
  for i, dt in ipairs(steps) do apex[i], residual[i] = run(gait, dt) end
  local limit = 2 * apex[4] - apex[3]
  local function err(i) return math.abs(apex[i] - limit) end
  local order = math.log(err(1) / err(2)) / math.log(2)
  print(string.format("%s: apex after %d hops %.5f m at dt -> 0 (extrapolated)", gait.name, hops,
                      limit))
  for i, dt in ipairs(steps) do
    print(string.format("  dt %.1e s: apex %.5f m, error %.2f mm, energy residual up to %.2f %% " ..
                        "of a hop's actuator work", dt, apex[i], 1e3 * err(i), 100 * residual[i]))
    table_rows:push{gait = g, dt = dt, apex = apex[i], error = err(i),
                    residual_fraction = residual[i]}
  end
  -- First order: the error halves with dt, so 1 mm takes dt = 1e-4 * err(1e-4) / 1 mm.
  local for_1mm = 1e-4 * math.min(1, 1e-3 / math.max(err(2), 1e-12))
  print(string.format("  observed order %.2f (2e-4 -> 1e-4 s); a 1 mm apex error after %d hops " ..
                      "takes dt <= %.1e s", order, hops, for_1mm))
  default_error = math.max(default_error, err(2))
  default_residual = math.max(default_residual, residual[2])
end
table_rows:csv("legsim_numerics.csv")
print(string.format("headline: | ODE leg numerics | %d-hop apex error at the default dt 1e-4 s " ..
                    "against dt -> 0, worst gait (mm) / energy residual (%% of a hop's actuator " ..
                    "work) | <= 1 / <= 1 (target) | %.2f / %.2f | - |", hops, 1e3 * default_error,
                    100 * default_residual))
