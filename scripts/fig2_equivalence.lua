-- Fig. 2: model equivalence (paper sec. III.A). The articulated leg simulated in ODE under the
-- SLIPic operational space controller against its SLIPic model, and plain SLIP at its own
-- periodic angle, from the apex 0.5 m at 2.5 m/s (k = 4000 N/m, l0 = 0.30 m). The leg is
-- hop.leg{preset = "paper"}, fitted to all of the paper's read-outs (scripts/fit_leg.lua).
-- Run: hoplab run scripts/fig2_equivalence.lua --out out/fig2_equivalence
local y0, vx0, hops = 0.5, 2.5, params.hops or 5
local leg = hop.leg{preset = "paper"}
local knee = leg:params().knee
local slipic = hop.slipic{leg = leg}
local slip = hop.slip{m = leg:params().total_mass}
local function periodic_alpha(model)
  local p = model:periodic_alpha{y = y0, vx = vx0}
  assert(p.ok, p.reason)
  return p.alpha
end
local alpha = periodic_alpha(slipic)
local alpha_slip = periodic_alpha(slip)

-- The largest distance between the leg's CoG and the SLIPic CoG of the same hop (cog_ref,
-- SLIPic restarted from each hop's apex), and the energy band of SLIPic's energy measured on
-- the leg (E_kin_cog + E_pot + E_spring).
local function compare(trace)
  local x, y = trace:column("cog_x"), trace:column("cog_y")
  local rx, ry = trace:column("cog_ref_x"), trace:column("cog_ref_y")
  local E = trace:column("E_total")
  local deviation, lo, hi = 0, math.huge, -math.huge
  for i = 1, #x do
    deviation = math.max(deviation, math.sqrt((x[i] - rx[i]) ^ 2 + (y[i] - ry[i]) ^ 2))
    lo, hi = math.min(lo, E[i]), math.max(hi, E[i])
  end
  return deviation, (hi - lo) / E[1]
end

print(string.format("Fig. 2: SLIPic alpha %.2f deg (paper 17.8), SLIP alpha %.2f deg (paper 24.3)",
                    hop.todeg(alpha), hop.todeg(alpha_slip)))
-- The touchdown's sticking impulse (eq. 5), measured with ample friction: where its ratio
-- |P_t| / P_n exceeds the ground's mu the real foot slides, which SLIPic does not model.
local mu = params.mu or 1
local sticking = hop.legsim{leg = leg, mu = 100}:run{y = y0, vx = vx0, alpha = alpha, steps = 1}
local ratio = sticking.hops[1].impact_friction_ratio
local stick_mu = math.max(mu, 1.2 * ratio)
local at_mu = hop.legsim{leg = leg, mu = mu}:run{y = y0, vx = vx0, alpha = alpha, steps = hops}
assert(at_mu.ok, at_mu.reason)
local deviation_at_mu = compare(at_mu.trace)
print(string.format("  the touchdown impulse's |P_t|/P_n is %.3f: at mu = %g the foot %s (%d of %d " ..
                    "touchdowns slide), CoG within %.3f mm of SLIPic; the equivalence below at mu = %.2f",
                    ratio, mu, ratio > mu and "slides" or "sticks",
                    (function() local n = 0 for _, h in ipairs(at_mu.hops) do
                       if h.sliding_impact then n = n + 1 end end return n end)(), hops,
                    1e3 * deviation_at_mu, stick_mu))
local deviations, legsim = {}, nil
for _, dt in ipairs{2e-4, 1e-4, 5e-5} do
  local run = hop.legsim{leg = leg, dt = dt, mu = stick_mu}:run{y = y0, vx = vx0, alpha = alpha,
                                                               steps = hops}
  assert(run.ok, run.reason)
  local deviation, band = compare(run.trace)
  deviations[#deviations + 1] = deviation
  print(string.format("  dt %.0e s: CoG within %.3f mm of SLIPic (each hop from its apex) over %d hops, energy band " ..
                      "%.3f %%, last apex %.4f m at %.4f m/s", dt, 1e3 * deviation, hops,
                      100 * band, run.hops[hops].y, run.hops[hops].vx))
  if dt == 1e-4 then
    legsim = run
    assert(deviation < 2e-3, "the leg left its SLIPic model by more than 2 mm")
    assert(band < 0.01, "the SLIPic energy of the leg moved by more than 1 %")
  end
end
local order = math.log(deviations[1] / deviations[3]) / math.log(4)
print(string.format("  deviation falls with dt at order %.2f (2e-4 -> 5e-5 s)", order))

local slipic_trace = slipic:trajectory{y = y0, vx = vx0, alpha = alpha, steps = hops}.trace
local slip_trace = slip:trajectory{y = y0, vx = vx0, alpha = alpha_slip, steps = hops}.trace
-- Without restarting SLIPic at each apex the two drift apart: this periodic orbit is unstable
-- (slope > 1), so each hop's small error grows in the next.
local function continuous_deviation(run, reference)
  local t, x, y = run.trace:column("t"), run.trace:column("cog_x"), run.trace:column("cog_y")
  local rt, rx, ry = reference:column("t"), reference:column("x"), reference:column("y")
  local worst, j = 0, 1
  for i = 1, #t do
    while j < #rt - 1 and rt[j + 1] < t[i] do j = j + 1 end
    local w = rt[j + 1] > rt[j] and (t[i] - rt[j]) / (rt[j + 1] - rt[j]) or 0
    local ex, ey = rx[j] + w * (rx[j + 1] - rx[j]) - x[i], ry[j] + w * (ry[j + 1] - ry[j]) - y[i]
    worst = math.max(worst, math.sqrt(ex * ex + ey * ey))
  end
  return worst
end
print(string.format("  one continuous SLIPic run against the whole leg run: %.1f mm apart after " ..
                    "%d hops (the orbit's slope is %.2f)", 1e3 * continuous_deviation(legsim,
                    slipic_trace), hops, slipic:periodic_alpha{y = y0, vx = vx0}.slope))
local td = legsim.hops[1].touchdown
print(string.format("  first touchdown at x = %.3f m (paper 0.53), next apex at x = %.3f m " ..
                    "(paper 1.22)", td.x, legsim.hops[1].x))
local function lowest(trace, column)
  local low = math.huge
  for _, v in ipairs(trace:column(column)) do low = math.min(low, v) end
  return low
end
local function headline(quantity, paper, measured, residual)
  print(string.format("headline: | Fig. 2 | %s | %s | %s | %s |", quantity, paper, measured,
                      residual or "-"))
end
local function residual(name, value) return string.format("%+.2f", hop.target_residual(name, value)) end
local slipic_hop = slipic:step{y = y0, vx = vx0, alpha = alpha}
local td_loss = leg:impact_loss{alpha = alpha, l = 0.30, vx = slipic_hop.touchdown.vx,
                                vy = slipic_hop.touchdown.vy}
local cog_min = lowest(slipic_trace, "y")
print(string.format("  SLIPic touchdown: vy %.3f -> %.3f m/s (paper -2.05 -> -1.9), impact loss " ..
                    "%.1f %% (paper 12 +- 4 %%), inner knee %.1f deg (paper about 120)",
                    slipic_hop.touchdown.vy, td_loss.vy, 100 * td_loss.fraction,
                    hop.todeg(leg:posture{alpha = alpha, l = 0.30}.inner_knee)))
local inner = leg:posture{alpha = alpha, l = 0.30}.inner_knee
headline("SLIP periodic alpha (deg)", "24.3", string.format("%.2f", hop.todeg(alpha_slip)))
headline("SLIPic periodic alpha, paper leg (" .. knee .. " knee) (deg)", "17.8",
         string.format("%.2f", hop.todeg(alpha)), residual("fig2_alpha", alpha))
headline("stance rest length l0+, SLIPic / ODE leg (m)", "0.336",
         string.format("%.4f / %.4f", slipic_hop.l0_stance, legsim.hops[1].l0_stance),
         residual("fig2_l0_plus", slipic_hop.l0_stance))
headline("CoG minimum SLIPic / SLIP (m)", "0.24 / 0.19",
         string.format("%.3f / %.3f", cog_min, lowest(slip_trace, "y")),
         residual("fig2_cog_min", cog_min))
headline("vy across the impact, SLIPic (m/s)", "-2.05 -> -1.9",
         string.format("%.2f -> %.2f", slipic_hop.touchdown.vy, td_loss.vy),
         residual("fig2_vy_before", slipic_hop.touchdown.vy) .. " / " ..
             residual("fig2_vy_after", td_loss.vy))
headline("impact loss at the Fig. 2 touchdown (% of the CoG's kinetic energy)", "12 +- 4",
         string.format("%.1f", 100 * td_loss.fraction), residual("touchdown_loss", td_loss.fraction))
headline("inner knee angle at the Fig. 2 touchdown (deg)", "about 120",
         string.format("%.1f", hop.todeg(inner)), residual("touchdown_inner_knee", inner))
headline(string.format("leg CoG from SLIPic, each hop from its apex, dt 1e-4, mu %.2f (mm)", stick_mu),
         "same path (< 2 mm)", string.format("%.2f", 1e3 * deviations[2]))
headline(string.format("touchdown impulse abs(P_t)/P_n; CoG from SLIPic at mu = %g (mm)", mu), "-",
         string.format("%.3f; %.2f", ratio, 1e3 * deviation_at_mu))
legsim.trace:csv("fig2_legsim.csv")
slipic_trace:csv("fig2_slipic.csv")
slip_trace:csv("fig2_slip.csv")
hop.plot{out = "fig2_cog.png", title = "Fig. 2: CoG of the articulated leg, SLIPic and SLIP",
         xlabel = "x (m)", ylabel = "y (m)",
         series = {  -- SLIPic lies on the ODE leg: drawn over it, dashed, so both show
           {trace = legsim.trace, x = "cog_x", y = "cog_y", label = "articulated leg (ODE)",
            line_color = "red"},
           {trace = slip_trace, x = "x", y = "y", label = "SLIP", line_color = "green"},
           {trace = slipic_trace, x = "x", y = "y", label = "SLIPic (dashed)", dash = "dashed",
            line_color = "blue"},
         }}
hop.animate{run = legsim, out = "run.html",
            title = "Fig. 2: the articulated leg in ODE under the SLIPic controller (ghost: SLIPic)"}
