-- Two cubes embedded in tetra-bodies meet in zero gravity, off-centre, so
-- they spin away: body–body contacts push both, weighted by their masses,
-- with friction, and total momentum is kept.
--   speed = 2      the first cube's speed toward the second, m/s
--   tether run scripts/body_collision.lua --steps 120 --json
local body = require "body"
local collision = require "collision"

local speed = tether.args.speed or 2
local w = tether.world { gravity = { 0, 0, 0 }, dt = 1 / 60, iterations = 8 }
local a = body.tetra(w, { center = { -0.4, 0.05, 0 }, size = 0.3, mass = 1 })
local b = body.tetra(w, { center = { 0.2, -0.05, 0.03 }, size = 0.3, mass = 2 })
collision.cube(w, a)
collision.cube(w, b)
for _, p in ipairs(a.particles) do w:set_vel(p, speed, 0, 0) end
return w
