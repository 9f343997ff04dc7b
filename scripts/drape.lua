-- A cloth dropped over a sphere standing on a floor, or over the ridge of
-- shapes/meshes/floor_bump.obj: every stick of the cloth is a thin capsule,
-- so the world stops the cloth between its particles too.
--   over = "sphere"   a sphere of radius 0.4 on a floor
--   over = "bump"     the Figure-4 floor with its ridge
--   n = 24            particles along each side of the 1.2 m cloth
--   tether run scripts/drape.lua --set over=bump
local cloth = require "cloth"
local collision = require "collision"

local over = tether.args.over or "sphere"
local n = tether.args.n or 24
local w = tether.world { dt = 1 / 60, iterations = 8 }
if over == "sphere" then
  collision.box(w, { center = { 0, -0.1, 0 }, size = { 4, 0.2, 4 } })
  collision.sphere(w, { center = { 0, 0.4, 0 }, radius = 0.4 })
elseif over == "bump" then
  collision.load_mesh(w, "shapes/meshes/floor_bump.obj")
else
  error("over must be \"sphere\" or \"bump\", not " .. tostring(over))
end
local c = cloth.grid(w, { nx = n, width = 1.2, plane = "xz", origin = { -0.6, over == "sphere" and 1.0 or 0.4, -0.6 } })
collision.cloth(w, c, { radius = 0.01 })
return w
