-- flange.mkman: the manual page flange-lua(7), made from the same doc
-- modules as help(), so that the two cannot drift.  `make man` runs
--   flange -e 'require("flange.mkman").write("man/flange-lua.7")'
-- and tests/sh/test_man.sh checks that the committed page is up to date.
local help = require "flange.help"
local M = {}

local function text_line(s)
  s = s:gsub("\\", "\\e")
  if s:match("^[.']") then s = "\\&" .. s end
  return s
end

local function quoted(s)
  return '"' .. s:gsub("\\", "\\e"):gsub('"', "\\(dq") .. '"'
end

local function sentence(s)
  s = s:gsub("^%l", string.upper)
  if not s:match("[.!?]$") then s = s .. "." end
  return s
end

-- An entry's text as mdoc: .Pp between paragraphs, one sentence a line,
-- examples as literal displays.
local function body(out, text)
  for i, p in ipairs(help.paragraphs(text)) do
    if p.kind == "example" then
      out[#out + 1] = ".Bd -literal -offset indent"
      for _, l in ipairs(p) do out[#out + 1] = text_line(l) end
      out[#out + 1] = ".Ed"
    else
      local prev = i > 1 and out[#out] or nil
      if i > 1 and prev ~= ".Ed" then out[#out + 1] = ".Pp" end
      local words = table.concat(p, " ")
      -- a sentence ends at ". " before a capital letter
      words = words:gsub("([.?!]) +(%u)", "%1\n%2")
      for l in (words .. "\n"):gmatch("(.-)\n") do out[#out + 1] = text_line(l) end
    end
  end
end

local function entries(out, list)
  if #list == 0 then return end
  out[#out + 1] = ".Bl -tag -width Ds"
  for _, e in ipairs(list) do
    out[#out + 1] = ".It Li " .. quoted(e.usage or e.name)
    out[#out + 1] = text_line(sentence(e.summary))
    out[#out + 1] = ".Pp"
    body(out, e.text)
  end
  out[#out + 1] = ".El"
end

-- The page as a string; date as in .Dd ("December 13, 2025").
function M.page(date)
  local d = help.docs()
  local out = {
    '.\\" Generated from lua/flange/doc/*.lua by lua/flange/mkman.lua (make man):',
    '.\\" edit the doc modules, not this file.',
    ".Dd " .. date,
    ".Dt FLANGE-LUA 7",
    ".Os",
    ".Sh NAME",
    ".Nm flange-lua",
    ".Nd the Lua API of flange, the curving program",
    ".Sh DESCRIPTION",
  }
  local placed = {}
  for _, t in ipairs(d.topics) do
    if t.name ~= "overview" then out[#out + 1] = ".Sh " .. t.name:upper() end
    out[#out + 1] = text_line(sentence(t.summary))
    out[#out + 1] = ".Pp"
    body(out, t.text)
    local list = help.in_topic(t.name)
    for _, e in ipairs(list) do placed[e] = true end
    entries(out, list)
  end
  local rest = {}
  for _, e in ipairs(d.entries) do
    if not placed[e] then rest[#rest + 1] = e end
  end
  if #rest > 0 then
    out[#out + 1] = ".Sh OTHER ENTRIES"
    entries(out, rest)
  end
  out[#out + 1] = ".Sh SEE ALSO"
  out[#out + 1] = ".Xr flange 1 ,"
  out[#out + 1] = ".Xr gnuplot 1"
  return table.concat(out, "\n") .. "\n"
end

local function read(path)
  local f = io.open(path, "rb")
  if not f then return nil end
  local s = f:read("a")
  f:close()
  return s
end

-- The .Dd date of an existing page, or nil.
function M.date_of(path)
  local s = read(path)
  return s and s:match("\n%.Dd ([^\n]+)")
end

-- Write the page to path (through a temporary file).  The date changes
-- only when the content does.
function M.write(path)
  local old = M.date_of(path)
  local page = old and M.page(old)
  if page and page == read(path) then return false end
  local now = os.date("*t")
  local months = { "January", "February", "March", "April", "May", "June", "July",
                   "August", "September", "October", "November", "December" }
  page = M.page(string.format("%s %d, %d", months[now.month], now.day, now.year))
  local tmp = path .. ".tmp"
  local f = assert(io.open(tmp, "wb"))
  local ok, err = f:write(page)
  ok = ok and f:close()
  if not ok then os.remove(tmp); error("mkman: cannot write " .. tmp .. ": " .. tostring(err)) end
  assert(os.rename(tmp, path))
  return true
end

return M
