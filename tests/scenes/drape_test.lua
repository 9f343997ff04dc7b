-- A cloth dropped over a sphere and over the Figure-4 ridge
-- (scripts/drape.lua): its sticks are 1 cm capsules, so no particle gets into
-- the world at any step, and once settled none is nearer than the 1 cm. (A
-- contact is a plane through where the step began; a corner whipping 8 cm
-- sideways round the sphere in one step may enter the skin by up to
-- d²/2R = 8 mm before the next step's contact holds it.)
package.path = "tests/scenes/lib/?.lua;" .. package.path
local surface = require "surface"
local radius = 0.01

local function movable(w)
  local list = {}
  for i = 1, w:count() do
    if w:mass(w:particle_at(i)) > 0 then list[#list + 1] = w:particle_at(i) end
  end
  return list
end

test("cloth over a sphere: no particle inside the sphere at any step", function()
  local w = tether.load("scripts/drape.lua", { over = "sphere", n = 20 })
  local nearest, touched = math.huge, false
  for _ = 1, 240 do
    w:step()
    touched = touched or w:stats().contacts > 0
    for _, p in ipairs(movable(w)) do
      local x, y, z = w:pos(p)
      nearest = math.min(nearest, math.sqrt(x * x + (y - 0.4) ^ 2 + z * z))
    end
  end
  expect(touched):is_true()
  expect(nearest, "nearest particle to the centre at any step, m"):gt(0.4)
  local settled = math.huge
  for _, p in ipairs(movable(w)) do
    local x, y, z = w:pos(p)
    settled = math.min(settled, math.sqrt(x * x + (y - 0.4) ^ 2 + z * z))
  end
  expect(settled, "nearest particle to the centre after 4 s, m"):gt(0.4 + radius - 1e-4)
  expect(w:stats().has_nan):is_false()
end)

test("cloth over the bump: no particle below the surface at any step", function()
  local height = surface.of(tether.load_obj("shapes/meshes/floor_bump.obj"))
  local w = tether.load("scripts/drape.lua", { over = "bump", n = 20 })
  local lowest, on_ridge = math.huge, false
  for _ = 1, 240 do
    w:step()
    for _, p in ipairs(movable(w)) do
      local x, y, z = w:pos(p)
      lowest = math.min(lowest, y - height(x, z))
    end
  end
  for _, p in ipairs(movable(w)) do
    local x, y = w:pos(p)
    on_ridge = on_ridge or (math.abs(x) < 0.05 and y > 0.15)
  end
  expect(lowest, "lowest particle above the surface, m"):gt(radius - 1e-4)
  expect(on_ridge, "the cloth hangs over the ridge"):is_true()
  expect(w:stats().has_nan):is_false()
end)
