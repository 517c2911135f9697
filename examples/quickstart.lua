-- quickstart: the spring-mass model (SLIP) of the paper's robot (5.4 kg, 4000 N/m, 0.30 m leg)
-- runs from an apex 0.5 m high at 2.5 m/s, at the angle of attack that makes that apex repeat,
-- and writes every row (CoG, foot, leg force, energy split) as CSV and the CoG path as a plot.
-- Run: hoplab examples/quickstart.lua     or in batch mode, its files under out/quickstart:
--      hoplab run examples/quickstart.lua --out out/quickstart --set k=4500 --set steps=3
local slip = hop.slip{m = 5.4, k = params.k or 4000, l0 = 0.30}
local p = slip:periodic_alpha{y = 0.5, vx = 2.5}
assert(p.ok, p.reason)
print(string.format("periodic alpha %.2f deg, slope %.3f (%s)", hop.todeg(p.alpha), p.slope,
                    p.stable and "stable" or "unstable"))

local run = slip:trajectory{y = 0.5, vx = 2.5, alpha = p.alpha, steps = params.steps or 5}
assert(run.ok, run.reason)
local last = run.hops[#run.hops]
local E = run.trace:column("E_total")
local drift = math.abs(E[#E] - E[1]) / E[1]
assert(drift < 1e-9, "the SLIP conserves energy")
print(string.format("%d hops, last apex y = %.4f m, vx = %.4f m/s, %.3f m travelled; " ..
                    "energy drift below 1e-9", #run.hops, last.y, last.vx, last.x))
run.trace:csv("quickstart.csv")  -- and its sidecar quickstart.csv.json
hop.plot{trace = run.trace, x = "x", y = "y", out = "quickstart.png",
         title = "CoG of the SLIP over " .. #run.hops .. " hops"}
print(string.format("%d rows written (quickstart.csv), the CoG path plotted (quickstart.png)",
                    #run.trace))
