-- Installs the global help() (flange.help does the work).
return function(flange)
  _G.help = function(...) return require("flange.help").help(...) end
end
