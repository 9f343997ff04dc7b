-- A tetra-body and a cube embedded in a tetra-body (the seed's Figure 6)
-- dropped into a non-convex world: collided as whole shapes, they settle
-- where vertex-only collision would let their edges pass through the world.
--   into = "bowl"       shapes/meshes/bowl.obj: both fall in and come to rest at the bottom
--   into = "staircase"  shapes/meshes/staircase.obj: both are thrown off the top step and tumble down
--   size = 0.3          the tetrahedra's edge, m
--   tether run scripts/drop_bodies.lua --set into=staircase
local body = require "body"
local collision = require "collision"

local into = tether.args.into or "bowl"
local size = tether.args.size or 0.3
local start = {
  bowl = { tetra = { -0.25, 1.2, 0.1 }, cube = { 0.3, 1.5, -0.1 }, velocity = { 0, 0, 0 } },
  staircase = { tetra = { 0.15, 1.4, -0.4 }, cube = { 0.15, 1.4, 0.4 }, velocity = { 3.5, 0, 0 } },
}
assert(start[into], "into must be \"bowl\" or \"staircase\", not " .. tostring(into))
local s = start[into]

local w = tether.world { dt = 1 / 60, iterations = 8 }
collision.load_mesh(w, "shapes/meshes/" .. into .. ".obj")

local tetra = body.tetra(w, { center = s.tetra, size = size, mass = 1 })
collision.tetra(w, tetra)
local boxed = body.tetra(w, { center = s.cube, size = size, mass = 1 })
collision.cube(w, boxed)
for _, b in ipairs { tetra, boxed } do
  for _, p in ipairs(b.particles) do w:set_vel(p, s.velocity[1], s.velocity[2], s.velocity[3]) end
end
return w
