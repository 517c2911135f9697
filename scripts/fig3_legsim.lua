-- Fig. 3a on the real leg (issue 11): does the articulated leg in ODE have the basins of
-- attraction that SLIPic predicts? The same cells for both models, forward knee, E = 35 J:
-- alpha = 9, 11, 13, 15 deg and k = 1000 .. 8000 N/m in Fig. 3a, apex heights 0.25 .. 0.65 m.
-- Each cell gives its fixed points with slope and stability, and the basin of each stable one
-- (the interval of apex heights whose iterates return to it).
--
-- An ODE step costs about 20 ms against microseconds for SLIPic, and a basin takes hundreds of
-- steps, so the grid is a parameter. The default is one cell (alpha 15 deg, k 4000 N/m, 8
-- heights) for ctest; scripts/reproduce runs a reduced grid; Fig. 3a's own cells are
--   mpirun -n N hoplab run scripts/fig3_legsim.lua --out out/fig3_legsim \
--     --set alphas=9,11,13,15 --set n_k=71 --set n_y=40 --set checkpoint=fig3_legsim.ckpt
-- (resumable: a rerun with the same checkpoint computes only the cells not yet in it).
-- Parameters: alphas (deg, comma-separated), k (one stiffness, N/m) or n_k (k = 1000 .. 8000),
-- n_y (heights), basin_tolerance (m, the precision of basin edges), max_iterations,
-- checkpoint (a journal under --out for the ODE sweep), map ("continuous", the leg that runs,
-- the default; "reset", the paper's idealisation: every hop from the touchdown posture at rest).
local function degrees(values)  -- --set alphas=15 is a number, alphas=13,15 a list
  local out = {}
  for i, value in ipairs(type(values) == "table" and values or {values}) do out[i] = hop.deg(value) end
  return out
end
local alpha = degrees(params.alphas or 15)
local k = params.n_k and hop.range(1000, 8000, params.n_k) or {params.k or 4000}
local y = hop.range(0.25, 0.65, params.n_y or 8)
local E = 35
local options = {alpha = alpha, k = k, E = E, y = y,
                 basin_tolerance = params.basin_tolerance or 1e-3,
                 max_iterations = params.max_iterations or 60}
local say = hop.mpi.rank == 0 and print or function() end  -- one report for the job

local function sweep(model, checkpoint)
  local o = {model = model, checkpoint = checkpoint}
  for key, value in pairs(options) do o[key] = value end
  return hop.sweep(o)
end

local start, wall = os.clock(), os.time()
local slipic = sweep(hop.slipic{})  -- forward knee: the default leg
local map = params.map or "continuous"
local ode = sweep(hop.legsim{}:model{map = map}, params.checkpoint)
slipic:csv("fig3_legsim_slipic.csv")
ode:csv("fig3_legsim_ode.csv")

local function key(a, kk) return string.format("%.17g:%.17g", a, kk) end

-- The stable fixed point of each (alpha, k) cell, with its basin, per model.
local function stable_cells(trace)
  local cells, columns = {}, {}
  for _, name in ipairs{"alpha", "k", "y", "stable", "basin_lower", "basin_upper"} do
    columns[name] = trace:column(name)
  end
  for i = 1, #trace do
    if columns.stable[i] == 1 then
      cells[key(columns.alpha[i], columns.k[i])] =
          {y = columns.y[i], lower = columns.basin_lower[i], upper = columns.basin_upper[i]}
    end
  end
  return cells
end
local predicted, measured = stable_cells(slipic), stable_cells(ode)

-- Cells where both models agree on stability; for those stable in both, how far the fixed
-- points and basin edges lie apart.
local cells, agree, both, worst_y, worst_edge = 0, 0, 0, 0, 0
for _, a in ipairs(alpha) do
  for _, kk in ipairs(k) do
    cells = cells + 1
    local p, m = predicted[key(a, kk)], measured[key(a, kk)]
    if (p ~= nil) == (m ~= nil) then agree = agree + 1 end
    if p and m then
      both = both + 1
      worst_y = math.max(worst_y, math.abs(p.y - m.y))
      worst_edge = math.max(worst_edge, math.abs(p.lower - m.lower), math.abs(p.upper - m.upper))
    end
  end
end

-- Where the models disagree, what each found: the fixed points with their slopes.
local function fixed_points(trace, a, kk)
  local text, columns = {}, {}
  for _, name in ipairs{"alpha", "k", "y", "slope", "stable"} do columns[name] = trace:column(name) end
  for i = 1, #trace do
    if columns.alpha[i] == a and columns.k[i] == kk and columns.y[i] == columns.y[i] then
      text[#text + 1] = string.format("%.4f m (slope %+.2f%s)", columns.y[i], columns.slope[i],
                                      columns.stable[i] == 1 and ", stable" or "")
    end
  end
  return #text > 0 and table.concat(text, ", ") or "none"
end
local disagreements = {}
for _, a in ipairs(alpha) do
  for _, kk in ipairs(k) do
    if (predicted[key(a, kk)] ~= nil) ~= (measured[key(a, kk)] ~= nil) then
      disagreements[#disagreements + 1] = string.format(
          "  alpha %g deg, k %g N/m: SLIPic %s; ODE leg %s", hop.todeg(a), kk,
          fixed_points(slipic, a, kk), fixed_points(ode, a, kk))
    end
  end
end

local x = #k > 1 and "k" or "alpha"

-- Whether `cells` (stable_cells of a model) has a stable cell, at alpha `a` if given.
local function has_stable(cells, a)
  for _, kk in ipairs(k) do
    for _, aa in ipairs(a and {a} or alpha) do
      if cells[key(aa, kk)] then return true end
    end
  end
  return false
end

-- The stable fixed points and basins against x of each model that has some (where `stable` is
-- 1 and, for one panel of a k sweep, alpha is `a`), one curve per alpha otherwise. Nothing is
-- drawn (and false returned) when neither model has a stable cell there.
local function plot_models(out, a, title)
  local where = a and {stable = 1, alpha = a} or "stable"
  local group = (#k > 1 and not a) and "alpha" or nil
  local series = {}
  for _, model in ipairs{{slipic, predicted, "SLIPic", "linespoints"},
                         {ode, measured, "ODE leg", "points"}} do
    if has_stable(model[2], a) then
      series[#series + 1] = {trace = model[1], x = x, y = {"basin_lower", "basin_upper"},
                             kind = "band", where = where, group = group,
                             label = model[3] .. " basin"}  -- in its fixed points' colour
      series[#series + 1] = {trace = model[1], x = x, y = "y", kind = model[4], where = where,
                             group = group, label = model[3]}
    end
  end
  if #series == 0 then return false end
  hop.plot{series = series, out = out, title = title,
           yrange = {0.25, 0.65}, ylabel = "apex height y (m)"}
  return true
end

local title = "Fig. 3a on the ODE leg: forward knee, E = 35 J"
local legend = "SLIPic prediction (lines) against the simulated leg (points); shaded: basins"
if not plot_models("fig3_legsim.png", nil, title .. "\n" .. legend) then
  say("fig3_legsim.png not drawn: no cell has a stable fixed point in either model")
end
-- A k sweep over several alphas also gets one panel per alpha, where the bands do not overlap.
if #k > 1 and #alpha > 1 then
  for _, a in ipairs(alpha) do
    local degrees = hop.todeg(a)
    plot_models(string.format("fig3_legsim_alpha%g.png", degrees), a,
                string.format("%s, alpha = %g deg\n%s", title, degrees, legend))
  end
end

say(string.format("Fig. 3a on the ODE leg (%s return map): %d alpha x %d k cells, %d apex " ..
                  "heights, E = %d J", map, #alpha, #k, #y, E))
say(string.format("  stable in both: %d; stability agrees in %d of %d cells", both, agree, cells))
say(string.format("  stable fixed points %.4f m apart at most, basin edges %.4f m", worst_y,
                  worst_edge))
if #disagreements > 0 then say("  where they disagree (fixed points found):") end
for _, line in ipairs(disagreements) do say(line) end
local alpha_text = {}
for i, a in ipairs(alpha) do alpha_text[i] = string.format("%g", hop.todeg(a)) end
local grid = string.format("alpha %s deg, k %s N/m, %d heights", table.concat(alpha_text, ", "),
                           #k > 1 and string.format("%g-%g", k[1], k[#k]) or
                           string.format("%g", k[1]), #y)
say(string.format("headline: | Fig. 3a, ODE leg (%s map) | cells where SLIPic predicts the " ..
                  "leg's stability (%s) | SLIPic predicts the leg | %d of %d | - |", map, grid,
                  agree, cells))
say(string.format("headline: | Fig. 3a, ODE leg (%s map) | stable fixed point, SLIPic - ODE " ..
                  "leg (m) | close | %.4f at most (basin edges %.4f) | - |", map, worst_y,
                  worst_edge))
say(string.format("fig3_legsim: %.1f s CPU on rank 0, %d s wall", os.clock() - start,
                  os.time() - wall))
-- The claim: SLIPic predicts where the leg is stable (at least 3 cells in 4) and, where both
-- are, its fixed point within 1 cm.
if agree < 0.75 * cells or worst_y > 0.01 then
  error(string.format("SLIPic does not predict the ODE leg: stability agrees in %d of %d " ..
                      "cells, fixed points up to %.4f m apart", agree, cells, worst_y))
end
