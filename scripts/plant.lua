-- Three plants of different heights (stems braced by the paper's support
-- sticks); a gust gives the middle one a sideways velocity growing with
-- height (`push` m/s at the top), and it sways back to upright.
--   tether run scripts/plant.lua --set push=3 --set iterations=4
local plant = require "plant"

local w = tether.world { iterations = tether.args.iterations or 8 }
local plants = {}
local heights = { 0.6, 1.0, 1.4 }
for k, height in ipairs(heights) do
  plants[k] = plant.stem(w, { base = { (k - 2) * 0.8, 0, 0 }, height = height, leaves = k + 2 })
end
local push, gusted = tether.args.push or 2, plants[2]
for _, p in ipairs(gusted.particles) do
  local _, y = w:pos(p)
  w:set_vel(p, push * y / heights[2], 0, 0)
end
return w
