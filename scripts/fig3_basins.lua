-- Fig. 3 of Hutter et al. (IROS 2010): basins of attraction of the apex return map, SLIPic (the
-- articulated leg with impact compensation) against SLIP. The leg is hop.leg{preset = "paper"},
-- the one leg fitted to all of the paper's read-outs (scripts/fit_leg.lua).
--   (a) E = 35 J, k = 1000 .. 8000 N/m: SLIPic, forward knee, alpha = 9, 11, 13, 15 deg, against
--       SLIP at alpha = 19, 21, 23, 25 deg.
--   (b) backward knee, k = 4000 N/m, E = 25, 35, 50 J, alpha = 0 .. 35 deg (SLIP alongside).
--   (c) the largest stable apex speed against the energy level, as the paper draws it, over
--       alpha = -30 .. 35 deg, wide enough that every maximum lies inside it; and the apex speed
--       of the stable fixed points of (b) against alpha.
-- Run: hoplab run scripts/fig3_basins.lua --out out/fig3_basins
-- Grid sizes (params.n_k, params.n_alpha, params.n_y) set the run time; the defaults take a few
-- seconds on two cores.
local n_k = params.n_k or 71          -- (a): k every 100 N/m
local n_alpha = params.n_alpha or 71  -- (b): alpha every 0.5 deg
local n_y = params.n_y or 200         -- apex heights scanned per cell

local deg = hop.deg
local leg = hop.leg{preset = "paper"}
local slipic = hop.slipic{leg = leg}  -- the sweeps' knee= sets the knee of each panel
local m = slipic:params().m
local slip = hop.slip{m = m, k = 4000, l0 = 0.30}

local function degrees(list)
  local out = {}
  for i, a in ipairs(list) do out[i] = deg(a) end
  return out
end

-- Rows of a sweep trace as records.
local function rows(trace)
  local names, columns, out = trace:columns(), {}, {}
  for _, name in ipairs(names) do columns[name] = trace:column(name) end
  for i = 1, #trace do
    local row = {}
    for _, name in ipairs(names) do row[name] = columns[name][i] end
    out[i] = row
  end
  return out
end

local function stable_rows(trace)
  local out = {}
  for _, r in ipairs(rows(trace)) do
    if r.stable == 1 then out[#out + 1] = r end
  end
  return out
end

-- Over the stable rows matching `keep`: cells with a stable fixed point, the largest basin, the
-- mean basin, the lowest and highest apex speed.
local function summary(trace, keep)
  local s = {cells = 0, largest = 0, sum = 0, v_min = math.huge, v_max = -math.huge}
  local seen = {}
  for _, r in ipairs(stable_rows(trace)) do
    if not keep or keep(r) then
      local cell = table.concat({r.alpha, r.k, r.E}, ":")
      if not seen[cell] then
        seen[cell] = true
        s.cells = s.cells + 1
      end
      if r.basin_measure > s.largest then s.largest, s.at = r.basin_measure, r end
      s.sum = s.sum + r.basin_measure
      s.v_min = math.min(s.v_min, r.vx)
      s.v_max = math.max(s.v_max, r.vx)
    end
  end
  s.mean = s.cells > 0 and s.sum / s.cells or 0
  return s
end

local start = os.clock()
local wall = os.time()

-- (a) E = 35 J over k ------------------------------------------------------------------------
local E_a = 35
local k_a = hop.range(1000, 8000, n_k)
local y_a = hop.range(0.25, 0.65, n_y)
local a_slipic = hop.sweep{model = slipic, knee = {"forward"}, alpha = degrees{9, 11, 13, 15},
                           k = k_a, E = E_a, y = y_a}
local a_slip = hop.sweep{model = slip, alpha = degrees{19, 21, 23, 25}, k = k_a, E = E_a, y = y_a}
a_slipic:csv("fig3a_slipic_forward.csv")
a_slip:csv("fig3a_slip.csv")

local function basin_plot(trace, x, out, title, xrange, yrange, group, label, key)
  hop.plot{
    series = {
      {trace = trace, x = x, y = {"basin_lower", "basin_upper"}, kind = "band", group = group,
       where = "stable", label = "basin"},  -- shaded in the colour of its fixed-point line
      {trace = trace, x = x, y = "y", kind = "linespoints", group = group, where = "stable",
       label = label},
    },
    out = out, title = title .. "\nlines: stable fixed points, shaded: their basins of attraction",
    xrange = xrange, yrange = yrange, ylabel = "apex height y (m)", key = key,
  }
end
basin_plot(a_slipic, "k", "fig3a_slipic_forward.png",
           "Fig. 3a: SLIPic, forward knee, E = 35 J", {1000, 8000}, {0.25, 0.65}, "alpha",
           "SLIPic fwd")
basin_plot(a_slip, "k", "fig3a_slip.png", "Fig. 3a: SLIP, E = 35 J", {1000, 8000}, {0.25, 0.65},
           "alpha", "SLIP")

-- (b) k = 4000 N/m over alpha and E -----------------------------------------------------------
local E_b = {25, 35, 50}
local alpha_b = hop.range(0, deg(35), n_alpha)
local y_b = hop.range(0.2, 1.0, n_y)
local b_slipic = hop.sweep{model = slipic, knee = {"backward"}, alpha = alpha_b, k = 4000,
                           E = E_b, y = y_b}
local b_slip = hop.sweep{model = slip, alpha = alpha_b, k = 4000, E = E_b, y = y_b}
b_slipic:csv("fig3b_slipic_backward.csv")
b_slip:csv("fig3b_slip.csv")
basin_plot(b_slipic, "alpha", "fig3b_slipic_backward.png",
           "Fig. 3b: SLIPic, backward knee, k = 4000 N/m", {0, 35}, {0.2, 1.0}, "E",
           "SLIPic bwd")
basin_plot(b_slip, "alpha", "fig3b_slip.png", "Fig. 3b: SLIP, k = 4000 N/m", {0, 35}, {0.2, 1.0},
           "E", "SLIP")

-- (c) the largest stable apex speed against the energy level ---------------------------------
-- Over alpha = -30 .. 35 deg, refined around the best scan value; hop.largest_stable_speed
-- flags a maximum at an end of the range. At the paper's three energies the scan is the leg
-- fit's read-out (33 alphas); the curve over E scans every degree, so that narrow stable windows
-- (SLIP's) are not missed.
local alpha_c = {deg(-30), deg(35)}
local E_c = hop.range(20, 60, 9)
local function largest(model, energies, n)
  return hop.largest_stable_speed{model = model, E = energies, alpha_min = alpha_c[1],
                                  alpha_max = alpha_c[2], n_alpha = n,
                                  y = hop.range(0.2, 1.0, 100)}
end
local c_models = {
  {name = "SLIPic bwd", model = hop.slipic{leg = hop.leg{preset = "paper", knee = "backward"}}},
  {name = "SLIPic fwd", model = hop.slipic{leg = hop.leg{preset = "paper", knee = "forward"}}},
  {name = "SLIP", model = slip},
}
local c_series = {}
for _, c in ipairs(c_models) do
  c.curve = largest(c.model, E_c, 66)
  c.curve:csv("fig3c_" .. c.name:lower():gsub(" ", "_") .. ".csv")
  c.paper_levels = largest(c.model, E_b, 33)
  for i, edge in ipairs(c.curve:column("at_edge")) do
    assert(edge == 0, string.format("%s: the largest stable speed at %g J lies at an end of " ..
                                    "alpha -30..35 deg", c.name, E_c[i]))
  end
  c_series[#c_series + 1] = {trace = c.curve, x = "E", y = "vx", kind = "linespoints",
                             label = c.name}
end
local paper_points = hop.trace{columns = {"E", "vx"}, data = {E = E_b, vx = {1.8, 2.62, 3.52}}}
c_series[#c_series + 1] = {trace = paper_points, x = "E", y = "vx", kind = "points",
                           label = "paper (read off Fig. 3c)"}
hop.plot{series = c_series, out = "fig3c_apex_speed.png",
         title = "Fig. 3c: largest stable apex speed, k = 4000 N/m, alpha -30..35 deg\n" ..
                 "(no point: no stable fixed point at that energy)",
         xlabel = "energy level E (J)", ylabel = "largest stable apex speed vx (m/s)",
         key = "bottom right"}
hop.plot{
  series = {
    {trace = b_slipic, x = "alpha", y = "vx", kind = "linespoints", group = "E",
     where = "stable", label = "SLIPic bwd"},
    {trace = b_slip, x = "alpha", y = "vx", kind = "points", group = "E", where = "stable",
     label = "SLIP"},
  },
  out = "fig3c_speed_alpha.png",
  title = "Fig. 3b/c: apex speed of the stable fixed points of (b), k = 4000 N/m",
  xrange = {0, 35}, yrange = {1.4, 4.0}, ylabel = "apex speed vx (m/s)", key = "bottom right",
}

-- The paper's claims as measured numbers ------------------------------------------------------
local cells_a = #k_a * 4
local sa_ic, sa_slip = summary(a_slipic), summary(a_slip)
print("Fig. 3 (grids: (a) 4 alpha x " .. n_k .. " k per model, (b) " .. n_alpha ..
      " alpha x 3 E per model, " .. n_y .. " apex heights per cell)")
print("(a) E = 35 J, k = 1000..8000 N/m: basin = total range of apex heights that return")
local function report_a(name, s)
  print(string.format(
    "  %-22s stable in %3d of %d cells; largest basin %.3f m (alpha %.0f deg, k %.0f N/m);" ..
    " mean %.3f m; lowest stable speed %.2f m/s", name, s.cells, cells_a, s.largest,
    s.at and hop.todeg(s.at.alpha) or 0 / 0, s.at and s.at.k or 0 / 0, s.mean, s.v_min))
end
report_a("SLIPic forward knee", sa_ic)
report_a("SLIP", sa_slip)
print("(b) k = 4000 N/m, alpha = 0..35 deg")
for _, E in ipairs(E_b) do
  local at_E = function(r) return r.E == E end
  local ic, sl = summary(b_slipic, at_E), summary(b_slip, at_E)
  local function speeds(s)
    if s.cells == 0 then return "no stable fixed point" end
    return string.format("stable %.2f..%.2f m/s in %2d cells, largest basin %.3f m", s.v_min,
                         s.v_max, s.cells, s.largest)
  end
  print(string.format("  E = %2d J  SLIPic backward: %s", E, speeds(ic)))
  print(string.format("            SLIP:            %s", speeds(sl)))
end
print("(c) largest stable apex speed over alpha = -30..35 deg (paper: 1.8 / 2.62 / 3.52 m/s)")
local paper_speed = {[25] = 1.8, [35] = 2.62, [50] = 3.52}
for _, c in ipairs(c_models) do
  local vx, alpha = c.paper_levels:column("vx"), c.paper_levels:column("alpha")
  local lo, hi = c.paper_levels:column("alpha_lowest"), c.paper_levels:column("alpha_highest")
  for i, E in ipairs(E_b) do
    if vx[i] ~= vx[i] then
      print(string.format("  %-10s E = %2d J: no stable fixed point at any alpha in -30..35 deg",
                          c.name, E))
    else
      print(string.format("  %-10s E = %2d J: %.3f m/s at alpha %.2f deg, inside the range " ..
                          "(coarse scan stable from %.1f to %.1f deg; paper %.2f)", c.name, E,
                          vx[i], hop.todeg(alpha[i]), hop.todeg(lo[i]), hop.todeg(hi[i]),
                          paper_speed[E]))
    end
  end
end
local function headline(quantity, paper, measured, residual)
  print(string.format("headline: | Fig. 3 | %s | %s | %s | %s |", quantity, paper, measured,
                      residual or "-"))
end
headline("largest basin at E = 35 J, SLIPic fwd / SLIP (m)", "SLIPic much larger",
         string.format("%.3f / %.3f", sa_ic.largest, sa_slip.largest))
headline("cells with a stable fixed point, SLIPic fwd / SLIP", "SLIPic many more",
         string.format("%d / %d of %d", sa_ic.cells, sa_slip.cells, cells_a))
headline("lowest stable apex speed at 35 J, SLIPic fwd / SLIP (m/s)", "SLIPic lower",
         string.format("%.2f / %.2f", sa_ic.v_min, sa_slip.v_min))
local bwd = c_models[1].paper_levels
local speeds, alphas, residuals = {}, {}, {}
for i, E in ipairs(E_b) do
  local vx = bwd:column("vx")[i]
  speeds[i] = string.format("%.2f", vx)
  alphas[i] = string.format("%.1f", hop.todeg(bwd:column("alpha")[i]))
  residuals[i] = string.format("%+.2f", hop.target_residual("fig3c_speed_" .. E, vx))
end
headline("largest stable apex speed at 25 / 35 / 50 J, SLIPic bwd, alpha -30..35 deg, " ..
         "maximum interior (m/s)", "1.8 / 2.62 / 3.52",
         table.concat(speeds, " / ") .. " at alpha " .. table.concat(alphas, " / ") .. " deg",
         table.concat(residuals, " / "))
local slip_speeds = {}
for i, vx in ipairs(c_models[3].paper_levels:column("vx")) do
  slip_speeds[i] = vx ~= vx and "none" or string.format("%.2f", vx)
end
headline("largest stable apex speed at 25 / 35 / 50 J, SLIP (m/s)",
         "low energy: stable only with the leg",
         table.concat(slip_speeds, " / ") .. " (none: no stable fixed point)")
print(string.format("fig3_basins: %.1f s CPU, %d s wall", os.clock() - start, os.time() - wall))
