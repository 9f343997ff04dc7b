-- Three plants of different heights (stems braced by the paper's support
-- sticks); the middle one starts with a sideways push at its tip and sways
-- back to upright.
--   tether run scripts/plant.lua --set push=3 --set iterations=4
local plant = require "plant"

local w = tether.world { iterations = tether.args.iterations or 8 }
local plants = {}
for k, height in ipairs { 0.6, 1.0, 1.4 } do
  plants[k] = plant.stem(w, { base = { (k - 2) * 0.8, 0, 0 }, height = height, leaves = k + 2 })
end
w:set_vel(plants[2].tip, tether.args.push or 2, 0, 0)
return w
