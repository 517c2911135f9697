-- quickstart: a point mass dropped from 0.5 m, written as a Trace with its energy split.
-- Run: hoplab examples/quickstart.lua     or, as CI does:
--      hoplab run examples/quickstart.lua --out out/quickstart --set m=5.4
local m = params.m or 5.4      -- kg
local g = 9.81                 -- m/s^2
local y0, vx = 0.5, 2.5        -- apex height (m) and forward speed (m/s)

local tr = hop.trace{columns = {"t", "x", "y", "vx", "vy", "E_kin", "E_pot", "E_total"}}
local t_ground = math.sqrt(2 * y0 / g)
local n = 50
for i = 0, n do
  local t = t_ground * i / n
  local y, vy = y0 - 0.5 * g * t * t, -g * t
  local E_kin = 0.5 * m * (vx * vx + vy * vy)
  local E_pot = m * g * y
  tr:push{t = t, x = vx * t, y = y, vx = vx, vy = vy, E_kin = E_kin, E_pot = E_pot,
          E_total = E_kin + E_pot}
end

local E = tr:column("E_total")
local drift = math.abs(E[#E] - E[1]) / E[1]
print(string.format("fell %.3f m in %.4f s over %.3f m; energy drift %.1e", y0, t_ground,
                    vx * t_ground, drift))
assert(drift < 1e-12, "free flight must conserve energy")
print("wrote " .. tr:csv("quickstart.csv"))
