-- Functions present without a doc entry because their owners' doc modules
-- are not merged yet.  test_doc.lua accepts exactly these, and fails once
-- one is documented or gone: then delete it here.  This list must end
-- empty.
return {
}
