-- study-radius.lua: steady curving of a flexible truck on S1002 wheels
-- against curve radius, the kind of study the README starts with.
--
--   flange examples/study-radius.lua            (radii 3000 1500 1000 700 ft)
--   flange examples/study-radius.lua 2000 800   (radii in feet)
--
-- For each radius it prints the leading axle's steady displacement, its
-- angle of attack, the outer wheel's L/V and the largest adhesion use, or
-- why there is no steady state; then the tightest curve the truck takes
-- without a wheel sliding.  Units: inch, lbf, radian.
local ft = flange.units.ft
local radii = {}
for i = 1, #arg do
  radii[i] = tonumber(arg[i]) or error("study-radius: radius " .. i .. " must be a number of feet, got " .. arg[i], 0)
end
if #radii == 0 then radii = { 3000, 1500, 1000, 700 } end

local wheel = flange.profile.load(flange.data("s1002-wheel-mbench-v3.prw"),
                                  { scale = flange.units.mm, flip = true })
local ws = flange.wheelset{
  r = 18, l = 29.5, W = 16500, profile = wheel,
  delta0 = flange.profile.neutral(wheel, { clearance = 0.3 }),
  creep = flange.creep.cooperrider{ f = 1.5e6, mu = 0.3 },
}
local truck = flange.truck{ wheelset = ws, a = 35, kL = 2e4, kR = 5e7 }

print("  R (ft)   y1 (in)  psi1 (rad)  L/V outer  adhesion")
for _, R in ipairs(radii) do
  local s, why = flange.steady(truck, { radius = R * ft })
  if s then
    print(("%8.0f  %8.4f  %10.5f  %9.3f  %8.3f%s"):format(R, s.y1, s.psi1, s.LV11,
      math.max(s.adh11, s.adh12, s.adh21, s.adh22), s.saturated and "  (a wheel slides)" or ""))
  else
    print(("%8.0f  no steady state: %s"):format(R, why))
  end
end

local Rlim, why = flange.limit_radius(truck)
if Rlim then
  print(("tightest curve without sliding: %.0f ft"):format(Rlim / ft))
else
  print("no limiting radius found: " .. why)
end
