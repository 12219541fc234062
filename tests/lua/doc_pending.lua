-- Functions present without a doc entry because their owners' doc modules
-- are not merged yet (placeholders of the skeleton).  test_doc.lua accepts
-- exactly these, and fails once one is documented or gone: then delete it
-- here.  This list must end empty.
return {
  ["flange.track"] = true,      -- the track module (placeholder)
  ["Track:cant"] = true,
  ["Track:curvature"] = true,
  ["Track:heading"] = true,
  ["Track:length"] = true,
}
