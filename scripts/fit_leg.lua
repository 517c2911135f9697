-- One leg for the whole paper: the leg's masses, CoM positions, inertias and segment lengths
-- (total mass 5.4 kg) fitted to all of the paper's read-outs at once with hop.fit_leg (NLopt's
-- bounded derivative-free least squares). hop.leg{preset = "paper"} holds the result.
--
-- By default (and in scripts/reproduce) this evaluates the paper preset: the table of targets,
-- the preset's values and residuals, written to fit_leg.csv. The full fit takes minutes:
--   hoplab run scripts/fit_leg.lua --out out/fit_leg --set fit=1
--   options: --set start=fig2 (the start leg's preset), --set knee=backward (the knee of Fig. 2,
--   4 and 5; Fig. 3c always uses the backward knee), --set evaluations=1500
local fit = params.fit == 1
local knee = params.knee or "backward"
local start = hop.leg{preset = params.start or (fit and "fig2" or "paper"), knee = knee}

local f = hop.fit_leg{start = start, knee = knee, out = "fit_leg.csv",
                      max_evaluations = fit and (params.evaluations or 1500) or 1}
if fit then
  local p = f.leg:params()
  local function segment(s)
    return string.format("{%.4g, %.4g, %.4g, %.4g}", s.mass, s.length, s.com, s.inertia)
  end
  print(string.format("preset (src/leg/presets.cpp): body_mass = %.4g; thigh = %s; shank = %s; " ..
                      "knee = %s", p.body_mass, segment(p.thigh), segment(p.shank), p.knee))
else
  print("(the paper preset's read-outs: the fit's start and result are the preset itself)")
end

local met = 0
for _, row in ipairs(f.rows) do met = met + (row.met and 1 or 0) end
print(string.format("headline: | all | targets the %s leg meets within their tolerance | all | " ..
                    "%d of %d | cost %.1f |", fit and "fitted" or "paper", met, #f.rows, f.cost))
