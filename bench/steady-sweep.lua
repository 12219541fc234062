-- Benchmark: a 1000-radius steady sweep of a flanged flexible truck
-- (20000 ft down to 300 ft, continuation from each neighbour).
--   ./flange bench/steady-sweep.lua
-- Prints the wall time; the target is under 0.5 s.
local U = flange.units
-- a flanged tread: conicity 1/20 near the centre, slope rising as u^7
local p = flange.profile.poly{ 0, 0.05, 0.01, 0.02, 0, 0, 0, 0, 2 }
local ws = flange.wheelset{ r = 15, l = 30, W = 20000, profile = p,
  creep = flange.creep.cooperrider{ f = 1e6, mu = 0.3 } }
local truck = flange.truck{ wheelset = ws, a = 50, kL = 2e5, kR = 5e7 }

local radii = {}
for k = 0, 999 do radii[#radii + 1] = 20000 * U.ft * (300 / 20000) ^ (k / 999) end

local best = math.huge
for _ = 1, 5 do
  local t0 = os.clock()
  local res = flange.sweep(truck, { radius = radii })
  best = math.min(best, os.clock() - t0)
  assert(#res == #radii)
end
print(string.format("steady sweep, flanged truck, 1000 radii: %.3f s (best of 5)", best))
