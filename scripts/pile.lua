-- A pile of bodies on the terrain: cubes embedded in tetra-bodies (and every
-- fourth a bare tetra-body) dropped in a loose column over the basin of
-- shapes/meshes/terrain.obj (8192 triangles), colliding with the hills and
-- with each other until they settle.
--   count = 50          bodies
--   floor = "terrain"   or "flat": the same square as a 100-triangle floor
--                       (shapes/meshes/floor_100.obj), to time the pile on a small world
--   size = 0.3          the tetrahedra's edge, m
--   tether run scripts/pile.lua --set count=50 --steps 600 --json
local body = require "body"
local collision = require "collision"

local count = tether.args.count or 50
local size = tether.args.size or 0.3
local meshes = { terrain = "shapes/meshes/terrain.obj", flat = "shapes/meshes/floor_100.obj" }
local floor = meshes[tether.args.floor or "terrain"]
assert(floor, "floor must be \"terrain\" or \"flat\"")

local w = tether.world { dt = 1 / 60, iterations = 8 }
collision.load_mesh(w, floor)

-- A 4 × 4 grid of columns, 0.45 apart, layers 0.45 apart from 0.8 up; each
-- body turned by its own angle so the pile does not stack in lockstep.
local spacing = 0.45
for k = 0, count - 1 do
  local i, j, layer = k % 4, (k // 4) % 4, k // 16
  local center = { (i - 1.5) * spacing, 0.8 + layer * spacing, (j - 1.5) * spacing }
  local turn = 37 * k
  local points = {}
  local s = size / math.sqrt(8)
  for n, r in ipairs { { s, s, s }, { s, -s, -s }, { -s, s, -s }, { -s, -s, s } } do
    local c, sn = math.cos(math.rad(turn)), math.sin(math.rad(turn))
    points[n] = { center[1] + c * r[1] + sn * r[3], center[2] + r[2], center[3] - sn * r[1] + c * r[3] }
  end
  local b = body.tetra(w, { points = points, mass = 1, iterations = 8 })
  if k % 4 == 3 then collision.tetra(w, b) else collision.cube(w, b, { axis = { 0, 1, 0 }, angle = turn }) end
end
return w
