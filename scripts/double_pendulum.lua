-- Two 1 m links released horizontal: a chaotic motion whose energy the
-- classic projection drains (90% in 60 s at dt 1/240) and SHAKE keeps.
--   tether run scripts/double_pendulum.lua --set shake=true --steps 14400
local w = tether.world { dt = tether.args.dt or 1 / 240, iterations = tether.args.iterations or 16 }
local pivot = w:particle { pos = { 0, 0, 0 }, mass = 0 }
local a = w:particle { pos = { 1, 0, 0 }, mass = 1 }
local b = w:particle { pos = { 2, 0, 0 }, mass = 1 }
local shake = { shake = tether.args.shake == true }
w:stick(pivot, a, shake)
w:stick(a, b, shake)
return w
