-- The seed's Figure 4 (scripts/stick_bump.lua): a stick falling onto a floor
-- with a ridge, collided as a whole capsule (radius 1 cm). In both cases its
-- core never comes nearer the surface than its radius, at 21 points along it,
-- in any step; and it comes to rest touching the world.
package.path = "tests/scenes/lib/?.lua;" .. package.path
local surface = require "surface"
local height = surface.of(tether.load_obj("shapes/meshes/floor_bump.obj"))

local function lowest_clearance(w, a, b)
  local ax, ay, az = w:pos(a)
  local bx, by, bz = w:pos(b)
  local worst = math.huge
  for k = 0, 20 do
    local t = k / 20
    local x, y, z = ax + t * (bx - ax), ay + t * (by - ay), az + t * (bz - az)
    worst = math.min(worst, y - height(x, z))
  end
  return worst
end

for _, case in ipairs { "quarter", "particle" } do
  test("stick falling onto the bump (" .. case .. "): never through it, then at rest", function()
    local w = tether.load("scripts/stick_bump.lua", { case = case })
    local a, b = w:particle_at(w:count() - 1), w:particle_at(w:count())
    local worst, touched = math.huge, false
    for _ = 1, 300 do
      w:step()
      worst = math.min(worst, lowest_clearance(w, a, b))
      touched = touched or w:stats().contacts > 0
    end
    expect(touched, "touched the world"):is_true()
    expect(worst, "core's lowest height above the surface, m"):ge(0.01 - 1e-6)
    local s = w:stats()
    expect(s.has_nan):is_false()
    expect(s.kinetic_energy, "kinetic energy after 5 s, J"):lt(1e-6)
    expect(s.max_penetration):lt(1e-6)
  end)
end

-- In the quarter case the stick first meets the ridge a quarter along, so it
-- tips toward x2's side: x2 ends on the floor, x1 above it, resting on the ridge.
test("quarter case: the stick tips over the ridge toward x2", function()
  local w = tether.load("scripts/stick_bump.lua", { case = "quarter" })
  w:step(300)
  local _, y1 = w:pos(w:particle_at(w:count() - 1))
  local _, y2 = w:pos(w:particle_at(w:count()))
  expect(y2, "x2 height"):near(0.01, 1e-4)
  expect(y1, "x1 height"):gt(0.1)
end)
