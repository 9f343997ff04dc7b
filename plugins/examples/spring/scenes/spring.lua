-- A chain of `links` springs hanging from a fixed point, each of stiffness
-- k and rest length length/links, with a mass at every joint. Released
-- unstretched it bounces and, with damping, settles where each spring
-- carries the weight below it: spring i from the top stretches by
-- (links − i + 1)·m·g/k.
--   TETHER_PLUGIN_PATH=build/lib/tether/plugins tether run scenes/spring.lua --set k=100 --set links=3
-- `drop` starts the bottom mass that far lower (the others stay put).
local a = tether.args
local links, length, k = a.links or 1, a.length or 1, a.k or 100

local w = tether.world { dt = a.dt or 1 / 60, iterations = a.iterations or 8, damping = a.damping or 0 }
local previous = w:particle { pos = { 0, 0, 0 }, mass = 0 }
for i = 1, links do
  local y = -length * i / links - (i == links and (a.drop or 0) or 0)
  local bob = w:particle { pos = { 0, y, 0 }, mass = a.mass or 1 }
  w:add("spring", { a = previous, b = bob, rest = length / links, compliance = 1 / k })
  previous = bob
end
return w
