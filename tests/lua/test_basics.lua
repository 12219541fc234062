-- The flange table is there and the constant-curve track is exact.
local T = require "testlib"

T.test("version", function()
  T.truthy(type(flange.version) == "string" and flange.version:match("^%d+%.%d+"), "version string")
  T.eq(require("flange"), flange, "require 'flange'")
end)

T.test("constant curve heading is s/R", function()
  local trk = flange.track{radius = 6000, length = 1000}
  T.near(trk:curvature(10), 1/6000, 1e-18, "curvature")
  T.near(trk:heading(300), 300/6000, 1e-15, "heading")
  T.near(trk:heading(-50), -50/6000, 1e-15, "heading before the start")
end)

T.test("bad radius names the field", function()
  T.raises(function() flange.track{radius = "x"} end, "flange.track", "radius")
  T.raises(function() flange.track{radius = 1, lenght = 2} end, "unknown field", "lenght")
end)

T.done()
