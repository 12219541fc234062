-- Functions present without a doc entry because their owners' doc modules
-- are not merged yet.  test_doc.lua accepts exactly these, and fails once
-- one is documented or gone: then delete it here.  This list must end
-- empty.
return {
  -- the engine's bindings (l_profile.c, l_creep.c, l_vehicle.c), merged
  -- without a doc module
  ["flange.profile.conical"] = true,
  ["flange.profile.poly"] = true,
  ["flange.profile.lua"] = true,
  ["Profile:g"] = true,
  ["Profile:slope"] = true,
  ["Profile:range"] = true,
  ["Profile:coeffs"] = true,
  ["flange.creep.linear"] = true,
  ["flange.creep.cooperrider"] = true,
  ["flange.creep.polach"] = true,
  ["flange.creep.lua"] = true,
  ["Creep:force"] = true,
  ["flange.wheelset"] = true,
  ["flange.truck"] = true,
  ["Wheelset:geometry"] = true,
  ["Wheelset:tracking_radius"] = true,
  ["Wheelset:channels"] = true,
  ["Wheelset:evaluate"] = true,
  ["Truck:channels"] = true,
  ["Truck:evaluate"] = true,
}
