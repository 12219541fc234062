-- Help entries for measured profiles, fits, reference positions, Kalker's
-- creep coefficients and the shipped data files.
return {
  { kind = "topic", name = "measured", summary = "measured wheel profiles, fits and reference points",
    text = [=[Real wheels enter the model as tables of measured points. flange.profile.table makes a profile from two arrays; flange.profile.load reads the points from a file (CSV or white-space columns, or a SIMPACK .prw wheel file). Between the points the profile is a Steffen spline: a piecewise cubic whose slope is continuous and which never overshoots the data, so a steep flange does not make the tread ripple. A table profile ends at its first and last points: a contact beyond them is an error saying that the contact ran off the profile.

flange.profile.fit turns any profile into a least-squares polynomial over a chosen range, as the report fitted a polynomial to the AAR narrow-flange wheel. flange.profile.neutral chooses the neutral point delta0 of a wheelset from a flange clearance, which is how the report's neutral points A to D are set.

The project ships the S1002 wheel (EN 13715) as a SIMPACK file and as a table evaluated from the standard's formulas, and the UIC60 rail; flange.data finds them. Their lateral coordinate S grows away from the flange, so load them with flip = true to make u grow toward the flange, and with scale = flange.units.mm to work in inches.]=] },

  { name = "flange.profile.table", topic = "measured",
    usage = "flange.profile.table{u = {...}, g = {...}}",
    summary = "a profile interpolated through measured points",
    text = [=[Makes a table profile through the points (u[i], g[i]): u the lateral position on the tread, growing toward the flange, and g the rise of the rolling radius, in the same length unit. Between the points the profile is a Steffen spline (continuous slope, no overshoot); outside [u[1], u[n]] evaluating it is an off-profile error.

u must run strictly one way: increasing, or decreasing (the points are then reversed). At least 3 points are needed. A repeated u, a u that turns back, a missing or non-finite value, or arrays of different lengths are errors that name the point.

Example:
  local p = flange.profile.table{u = {-1, 0, 1, 1.5, 2}, g = {-0.05, 0, 0.05, 0.2, 0.8}}
  print(p:g(0.5), p:slope(0.5))]=] },

  { name = "flange.profile.load", topic = "measured",
    usage = "flange.profile.load(path [, {scale =, flip =, columns =, from =, to =, format =}])",
    summary = "a table profile read from a CSV, column or SIMPACK .prw file",
    text = [=[Reads profile points from the file at path and returns a table profile (see flange.profile.table).

Column files: comma-, semicolon- or white-space-separated numbers; '#' and '!' start comments; the first line may be a header of column names. columns = {u, g} chooses the columns by number or by header name (default {1, 2}). Empty fields are allowed in columns that are not used.

SIMPACK profile files (.prw wheel, .prr rail; recognised by their point.begin line, or forced by format = "simpack"): the points between point.begin and point.end are read, and the settings of the spline block are applied in SIMPACK's order: shift.y and shift.z, then the bounds (bound.y.min/max, bound.z.min/max, when min < max), then mirror.y and mirror.z, then inversion (which only reverses the order). A non-zero rotate is refused. Comments start with '!'.

Options, applied in this order: scale (default 1) multiplies both coordinates, e.g. flange.units.mm turns millimetres into inches; flip = true (default false) changes the sign of u; from and to (in the final units) keep only the points with from <= u <= to, e.g. to cut off the back of a flange where the profile folds over. format is "auto" (default), "columns" or "simpack".

The S1002 files follow the standard's convention: S is measured from the nominal rolling circle and is negative toward the flange (for the .prw file, after its mirror.y flag), and F is the radius rise. flip = true gives u = -S, growing toward the flange as the model wants. The .prw file and the analytic CSV agree to 2e-6 mm.

Errors: the file cannot be opened, a syntax error (with its line number), a missing column, fewer than 3 points in range, u not monotone.

Example:
  local mm = flange.units.mm
  local s1002 = flange.profile.load(flange.data("s1002-wheel-mbench-v3.prw"),
                                    {scale = mm, flip = true, to = 69 * mm})
  print(s1002:range())]=] },

  { name = "flange.profile.fit", topic = "measured",
    usage = "flange.profile.fit(profile, degree [, {from =, to =, n =}])",
    summary = "least-squares polynomial of a profile; returns poly, maxres, rms, at",
    text = [=[Fits a polynomial of the given degree (an integer from 0 to 40) to the profile over [from, to] (default: the profile's range, which must then be finite) by least squares, and returns four values: the polynomial profile, the largest absolute residual, the root-mean-square residual, and the u where the largest residual occurs.

The data are the table's own points in [from, to] for a table profile, or n equally spaced samples (default 401) for any other profile or when n is given. The solve is done in Chebyshev polynomials of x = (u - u0)/h, with u0 the middle and h the half-width of [from, to], which keeps high degrees well conditioned; the result is the polynomial in x (p:coeffs() gives its coefficients). The polynomial's range is [from, to]: evaluating it outside is an off-profile error, as a fit says nothing there.

A degree that the data cannot support (degree + 1 or more points are needed in [from, to]), a negative or non-integer degree, and a range outside the profile are errors.

Example:
  local mm = flange.units.mm
  local s = flange.profile.load(flange.data("s1002-wheel-analytic.csv"), {scale = mm, flip = true})
  -- flange root and flank, u from -35 to 38 mm: about 1.5e-3 mm (6e-5 in) at degree 24
  local poly, maxres, rms = flange.profile.fit(s, 24, {from = -35 * mm, to = 38 * mm})
  print(string.format("largest residual %.2g in, rms %.2g in", maxres, rms))]=] },

  { name = "flange.profile.neutral", topic = "measured",
    usage = "flange.profile.neutral(profile, {clearance = [, slope = 1, from =, to =]})",
    summary = "neutral point delta0 that gives flange contact at y = clearance",
    text = [=[Returns delta0 and uf: uf is the flange point, the first u at or after from (default: the start of the profile) where the slope g'(u) reaches slope (default 1, a 45 degree contact angle: the contact has left the tread and climbs the flange root); delta0 = uf - clearance. A wheelset with this neutral point (flange.wheelset{delta0 = ...}) runs with its wheel 1 contact at the flange point when displaced by y = clearance, so the flange is reached at the given clearance. This sets the report's neutral points A to D by clearance rather than by their place on the profile.

A knife-edge rail lets the contact point move across the wheel by as much as the wheelset moves; a real rail head moves it faster, so the distance from the nominal rolling circle to the flange overstates the clearance (the report's point A). Choosing delta0 by clearance corrects for that.

The search scans [from, to] (default: the profile's range) in small steps and refines the crossing by bisection. Errors: the slope never reaches the threshold (no flange in the range), or delta0 would lie off the profile.

Example:
  local mm = flange.units.mm
  local s = flange.profile.load(flange.data("s1002-wheel-mbench-v3.prw"), {scale = mm, flip = true})
  local delta0, uf = flange.profile.neutral(s, {clearance = 0.3})
  -- uf is 35.4 mm (1.394 in), on the flange root arc; delta0 = 1.094 in]=] },

  { name = "flange.kalker", topic = "contact",
    usage = "flange.kalker{N =, r =, r_rail = [, r_profile =], E = | G = [, nu = 0.3]}",
    summary = "Hertz contact ellipse and Kalker's creep coefficients f11, f22, f23",
    text = [=[Computes the creep coefficients of one wheel on its rail from contact mechanics, for use as a creep law's fx (longitudinal) and fy (lateral) coefficients.

Fields: N the normal force (> 0); r the wheel's rolling radius; r_rail the transverse radius of the rail head (> 0); r_profile the transverse radius of the wheel profile at the contact, positive when the tread is convex, negative when concave (as at a flange root), absent or math.huge for a straight, conical tread; E Young's modulus or G the shear modulus (give one; G = E/(2(1 + nu))); nu Poisson's ratio, from 0 to 0.5 (default 0.3). Both bodies are of the same material. Any consistent units: with lbf and inches, E is in psi (steel: 30e6).

The contact ellipse follows Hertz: the relative curvatures are A = 1/(2r) in the rolling direction and B = (1/r_profile + 1/r_rail)/2 across; the ratio of the semi-axes solves (B/A or A/B) = ((1/k^2) E(e) - K(e))/(K(e) - E(e)), k = minor/major, e = sqrt(1 - k^2), with the complete elliptic integrals K and E; then major = m c, minor = n c with c = (3 N (1 - nu^2)/(2 E (A + B)))^(1/3), m = (2E(e)/(pi k^2))^(1/3), n = (2E(e) k/pi)^(1/3). The long axis lies along the direction of the smaller curvature. a is the semi-axis along the rail, b across.

Kalker's coefficients C11, C22, C23 come from his table (Kalker 1990, table E.3; data/kalker-coefficients.csv) for a/b from 0.1 to 10 and nu = 0, 0.25, 0.5: between the tabulated ratios a Steffen spline of ln C in ln(a/b), between the three nu a quadratic in 1/C. Beyond the table Kalker's asymptotic forms are used, scaled to meet the table at its end: for a/b -> 0, C11 = pi^2/(4(1 - nu)), C22 = pi^2/4, C23 = pi sqrt(g)/(3(1 - nu)) (1 + nu(ln(16/g) - 5)) with g = a/b; for b/a -> 0, with g = b/a and L = ln(16/g^2), C11 = 2pi/(g(L - 2nu)) (1 + (3 - ln 4)/(L - 2nu)), C22 = 2pi/(g D) (1 + (1 - nu)(3 - ln 4)/D) with D = (1 - nu)L + 2nu, C23 = 2pi/(3 g^1.5 ((1 - nu)L - 2 + 4nu)).

Returns a table: a, b (semi-axes), A, B (curvatures), m, n, e, p0 (peak pressure 3N/(2 pi a b)), E, G, nu, C11, C22, C23, f11 = G a b C11, f22 = G a b C22, f23 = G (a b)^1.5 C23, and fx = f11, fy = f22.

Errors: a missing or non-positive field, both or neither of E and G, nu outside [0, 0.5], a conformal contact (1/r_profile + 1/r_rail <= 0), or curvatures so unequal (ratio above 1e7) that the contact is a line.

Example:
  local k = flange.kalker{N = 20000, r = 18, r_rail = 10, E = 30e6, nu = 0.3}
  print(k.a, k.b, k.fx, k.fy)   -- about 0.279 in, 0.189 in, 2.9e6 lbf, 2.6e6 lbf]=] },

  { kind = "topic", name = "contact", summary = "creep coefficients from contact mechanics",
    text = [=[flange.kalker computes a wheel's Hertz contact ellipse from the curvatures of wheel and rail and the normal load, then Kalker's linear creep coefficients f11 (longitudinal), f22 (lateral) and f23 (lateral force from spin). Pass fx and fy to a creep law to use separate longitudinal and lateral coefficients.]=] },

  { name = "flange.data", topic = "measured",
    usage = "flange.data([name])",
    summary = "full path of a data file shipped with flange",
    text = [=[Returns the full path of the data file name (for example "s1002-wheel-mbench-v3.prw"), looking in this order: the directories listed in the environment variable FLANGE_DATA (separated by ':'), the directories data, ../data and ../share/flange/data next to the flange executable (which finds the source tree's data/ when run from a build, and a moved installation), and the installed data directory. Without a name, returns the first of these directories that exists. An error lists the places searched.

Files shipped: s1002-wheel-mbench-v3.prw (S1002 wheel, SIMPACK, mm), s1002-wheel-analytic.csv (S1002 from the standard's formulas every 0.1 mm: S_mm, F_mm, dFdS), uic60-rail-mbench-v3.prr (UIC60 rail head, canted 1:40, z downward), kalker-coefficients.csv, with README.md (provenance) and LICENSE-Apache-2.0.md.]=] },

  { name = "Profile:points", class = "flange.Profile", topic = "measured",
    usage = "p:points()",
    summary = "the u and g arrays of a table profile",
    text = [=[Returns two arrays, u and g, with the points of a table profile in increasing u (after any scaling, flipping and trimming done when it was loaded). Useful to plot the data against a fit. An error for profiles that are not tables.

Example:
  local u, g = s1002:points()
  flange.plot{{x = u, y = g, title = "S1002"}}]=] },
}
