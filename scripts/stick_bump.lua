-- The seed's Figure 4: a stick (two particles, one stick) falls onto a floor
-- with a bump, the ridge of shapes/meshes/floor_bump.obj (0.15 high at x = 0).
-- Collided as a whole capsule, not at its particles, it cannot pass through.
--   case = "quarter"  level, the ridge's top a quarter along from x1: the
--                     contact point p = 0.75·x1 + 0.25·x2 (Figure 4b)
--   case = "particle" tilted, x1 lands on the ridge's flank first: p = x1 (Figure 4a)
--   tether run scripts/stick_bump.lua --set case=particle
local collision = require "collision"

local case = tether.args.case or "quarter"
local ends = {
  quarter = { { -0.25, 0.5, 0 }, { 0.75, 0.5, 0 } },
  particle = { { -0.15, 0.4, 0 }, { -1.0, 0.8, 0 } },
}
assert(ends[case], "case must be \"quarter\" or \"particle\", not " .. tostring(case))

local w = tether.world { dt = 1 / 60, iterations = 8 }
collision.load_mesh(w, "shapes/meshes/floor_bump.obj")
local x1 = w:particle { pos = ends[case][1], mass = 1 }
local x2 = w:particle { pos = ends[case][2], mass = 1 }
w:stick(x1, x2)
collision.stick(w, x1, x2, { radius = tether.args.radius or 0.01 })
return w
