-- A cube embedded in a tetra-body resting on a slope (a static box turned
-- about z): Coulomb friction decides whether it stays. With tan 20° = 0.36,
-- a coefficient of 0.5 holds it and 0.1 lets it slide.
--   angle = 20          the slope, degrees
--   friction = 0.5      static and kinetic coefficient, of the slope and the cube alike
--   shape = "cube"      or "tetra": the tetra-body on one face
--   tether run scripts/slope.lua --set friction=0.1
local collision = require "collision"
local body = require "body"

local angle = tether.args.angle or 20
local friction = tether.args.friction or 0.5
local shape = tether.args.shape or "cube"
local size = 0.3                      -- the tetrahedron's edge
local edge = size / math.sqrt(2)      -- the cube's, whose alternate corners are the tetrahedron's

-- Points given in the slope's frame (x along it, y out of it, its surface
-- through the origin) turned by `angle` about z.
local a = math.rad(angle)
local function turned(p) return { p[1] * math.cos(a) - p[2] * math.sin(a), p[1] * math.sin(a) + p[2] * math.cos(a), p[3] } end

local w = tether.world { dt = 1 / 60, iterations = 8 }
collision.box(w, { size = { 6, 0.2, 2 }, center = turned { 0, -0.1, 0 }, axis = { 0, 0, 1 }, angle = angle, friction = friction })
local points
if shape == "cube" then
  -- Alternate corners of a cube resting on the slope, centred edge/2 above it.
  local h = edge / 2
  points = {}
  for k, c in ipairs { { h, h, h }, { h, -h, -h }, { -h, h, -h }, { -h, -h, h } } do points[k] = turned { c[1], c[2] + h, c[3] } end
else
  -- A regular tetrahedron standing on one face.
  local r, top = size / math.sqrt(3), size * math.sqrt(2 / 3)
  points = { turned { r, 0, 0 }, turned { -r / 2, 0, r * math.sqrt(3) / 2 }, turned { -r / 2, 0, -r * math.sqrt(3) / 2 }, turned { 0, top, 0 } }
end
local b = body.tetra(w, { points = points, mass = 1 })
if shape == "cube" then
  collision.cube(w, b, { size = edge, axis = { 0, 0, 1 }, angle = angle, friction = friction })
else
  collision.tetra(w, b, { friction = friction })
end
return w
