-- A 1 m pendulum released at 90°. Its exact period is 2.36784 s; the classic
-- projection loses energy (the swing shrinks, the period shortens), the
-- start-of-step (SHAKE) projection keeps it.
--   tether run scripts/pendulum.lua --set shake=true --steps 600
local w = tether.world { dt = tether.args.dt or 1 / 60, iterations = 1 }
local pivot = w:particle { pos = { 0, 0, 0 }, mass = 0 }
local bob = w:particle { pos = { 1, 0, 0 }, mass = 1 }
w:stick(pivot, bob, { shake = tether.args.shake == true })
return w
