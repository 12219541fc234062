-- The vehicle of the report's section 6, shared by the figure scripts
-- examples/fig06-*.lua ... fig14-*.lua, so that every figure uses the same
-- wheelset, profile, neutral points and truck.  A script loads it with
--
--   local report = dofile((arg and arg[0] or ""):match("^(.-)[^/]*$") .. "report.lua")
--
-- Units: inch, lbf, radian (flange.units converts).
--
-- From the report: r = 15 in, 2l = 60 in, conicity alpha = 0.05 (1/20),
-- R = 1 mile for the kinematic modes, the Cooperrider creep law, neutral
-- points A to D on a flanged wheel.
--
-- Our choices where the report gives no number (each script says which it
-- uses):
--   W = 16 500 lbf per wheel (a loaded freight car: 132 000 lbf on four
--     axles).
--   f, the creep coefficient, from Kalker's theory (flange.kalker) for that
--     load on a 15 in wheel and a rail head of 10 in crown radius, steel
--     (E = 30e6 psi, nu = 0.3): f11 = 2.32e6 lbf, f22 = 2.09e6 lbf.  The
--     report uses one coefficient for both directions; we take their mean,
--     f = 2.20e6 lbf.
--   mu = 0.3 unless a figure varies it.
--   The wheel: no public table of the AAR narrow-flange wheel exists, so we
--     use the S1002 wheel (EN 13715) from flange.data, in inches.  Its tread
--     is flatter near the nominal rolling circle (slope 0.034 there, against
--     the AAR wheel's 1/20) and steepens gradually toward the flange root;
--     the flank reaches 70 degrees (slope 2.75) 39 mm from the rolling
--     circle.  The scripts use the tabulated profile (a Steffen spline
--     through points every 0.1 mm); figure 7 shows the report's alternative,
--     a fitted polynomial, and why we do not use it further.
--   The neutral points: the report places A to D on the profile and says
--     only that A gives an unrealistically large flange clearance.  We set
--     them by clearance with flange.profile.neutral (the lateral
--     displacement at which the contact reaches a 45 degree slope on the
--     flange root): A at the nominal rolling circle (delta0 = 0, clearance
--     1.39 in), B 0.9 in, C 0.6 in, D 0.3 in.
--   The truck: half wheelbase a = 35 in (a 70 in freight-truck wheelbase),
--     kL = 1e4 lbf/in, and kR = 3.6e8 lbf in/rad chosen so that the linear
--     theory puts the leading axle at three times the free wheelset's
--     displacement on a constant curve, as the report says of its example
--     truck.  Then K1 = kR/(2 f a) = 2.3.
local u = flange.units
local M = {}

M.r, M.l, M.W, M.alpha = 15, 30, 16500, 0.05
M.mu = 0.3
M.a, M.kL, M.kR = 35, 1e4, 3.6e8

M.kalker = flange.kalker{ N = M.W, r = M.r, r_rail = 10, E = 30e6, nu = 0.3 }
M.f = (M.kalker.f11 + M.kalker.f22) / 2

M.s1002 = flange.profile.load(flange.data("s1002-wheel-analytic.csv"),
                              { scale = u.mm, flip = true })

-- The neutral points: name, clearance (in) and delta0 (in).
M.points = {}
do
  local _, uf = flange.profile.neutral(M.s1002, { clearance = 0 })
  M.points[1] = { name = "A", clearance = uf, delta0 = 0 }
  for _, p in ipairs{ { "B", 0.9 }, { "C", 0.6 }, { "D", 0.3 } } do
    M.points[#M.points + 1] = { name = p[1], clearance = p[2],
      delta0 = flange.profile.neutral(M.s1002, { clearance = p[2] }) }
  end
  for _, p in ipairs(M.points) do M.points[p.name] = p end
end

-- The report's creep law (Cooperrider) with our f.
function M.creep(mu)
  return flange.creep.cooperrider{ f = M.f, mu = mu or M.mu }
end

-- A wheelset of the report: opts.profile (default the cone alpha, or
-- opts.alpha), opts.point (a neutral point's name, which also selects the
-- S1002 profile), opts.creep (default M.creep()), opts.mu, opts.psi_max.
function M.wheelset(opts)
  opts = opts or {}
  local profile, delta0 = opts.profile, 0
  if opts.point then
    profile, delta0 = profile or M.s1002, M.points[opts.point].delta0
  end
  return flange.wheelset{
    r = M.r, l = M.l, W = M.W, delta0 = delta0, psi_max = opts.psi_max,
    profile = profile or flange.profile.conical(opts.alpha or M.alpha),
    creep = opts.creep or M.creep(opts.mu),
  }
end

-- The example truck with both axles on wheelset ws; kR may be replaced.
function M.truck(ws, kR)
  return flange.truck{ wheelset = ws, a = M.a, kL = M.kL, kR = kR or M.kR }
end

-- The linear theory's tracking position of a free conical wheelset.
function M.y0(R, alpha)
  return M.r * M.l / ((alpha or M.alpha) * R)
end

-- Where the array y crosses level going up, interpolated in s.
function M.up_crossings(s, y, level)
  local out = {}
  for i = 2, #y do
    local a, b = y[i - 1] - level, y[i] - level
    if a < 0 and b >= 0 then out[#out + 1] = s[i - 1] + (s[i] - s[i - 1]) * (-a) / (b - a) end
  end
  return out
end

-- The mean distance between successive up-crossings (a wavelength), or nil.
function M.wavelength(s, y, level)
  local c = M.up_crossings(s, y, level)
  if #c < 2 then return nil end
  return (c[#c] - c[1]) / (#c - 1)
end

-- Half the range of column col of res over the rows with s1 <= s <= s2.
function M.half_swing(res, col, s1, s2)
  local hi, lo, y = -math.huge, math.huge, res[col]
  for i, s in ipairs(res.s) do
    if s >= s1 and s <= s2 then hi, lo = math.max(hi, y[i]), math.min(lo, y[i]) end
  end
  return (hi - lo) / 2
end

-- The bisection root of fn(x) = 0 between lo and hi (a sign change).
function M.solve(fn, lo, hi)
  local flo = fn(lo)
  for _ = 1, 100 do
    local mid = (lo + hi) / 2
    local fm = fn(mid)
    if (fm < 0) == (flo < 0) then lo, flo = mid, fm else hi = mid end
    if hi - lo <= 1e-12 * math.max(1, math.abs(lo)) then break end
  end
  return (lo + hi) / 2
end

-- Draws a figure: to the terminal by default (a text plot), to name.png
-- (svg, pdf) when a file terminal is chosen with -t or FLANGE_TERMINAL,
-- under the -o directory; nothing with -t none.  Prints what was written.
-- spec is flange.plot's table; the named fields of opts, if given, are
-- added to it (so a list of series built in a loop takes its labels).
function M.plot(name, spec, opts)
  for k, v in pairs(opts or {}) do spec[k] = v end
  local term = spec.terminal or flange.config.terminal or os.getenv("FLANGE_TERMINAL")
  if term == "png" or term == "svg" or term == "pdf" then
    spec.output = spec.output or (name .. "." .. term)
    if term ~= "pdf" then spec.size = spec.size or { 900, 600 } end
  end
  local path = flange.plot(spec)
  if type(path) == "string" then print("wrote " .. path) end
  return path
end

-- One line of key numbers.
function M.say(fmt, ...)
  print(string.format(fmt, ...))
end

return M
