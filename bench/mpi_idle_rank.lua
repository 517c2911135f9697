-- CPU use of an MPI rank that waits for work (issue 26): a study of 2 cells, one a 4 s busy loop
-- that one rank computes while the other has nothing to do. Each rank prints the CPU time its
-- process used (utime + stime from /proc/self/stat) over the study's wall time:
--   mpirun -n 2 build/src/cli/hoplab bench/mpi_idle_rank.lua
local function cpu()
  local f = io.open("/proc/self/stat"); local s = f:read("a"); f:close()
  local fields = {}
  for x in s:gsub("^.*%) ", ""):gmatch("%S+") do fields[#fields + 1] = x end
  return (tonumber(fields[12]) + tonumber(fields[13])) / 100  -- clock ticks (USER_HZ = 100)
end
local function wall()
  local f = io.open("/proc/uptime"); local t = f:read("n"); f:close(); return t
end
local c0, w0 = cpu(), wall()
hop.map{n = 2, fn = function(i)
  if i == 1 then local t = os.clock(); while os.clock() - t < 4 do end end
  return {v = i}
end}
local c1, w1 = cpu(), wall()
io.stderr:write(string.format("rank %d: %.2f s CPU over %.2f s wall (%.1f %%)\n", hop.mpi.rank,
                              c1 - c0, w1 - w0, 100 * (c1 - c0) / (w1 - w0)))
