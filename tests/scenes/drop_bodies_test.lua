-- A tetra-body and an embedded cube dropped into the bowl and thrown down the
-- staircase (scripts/drop_bodies.lua). Whole-shape collision keeps them out of
-- the world all the way (deepest contact under 1% of their 0.3 m size at
-- every step), and they come to rest where they should.
local size = 0.3

-- 10 s of the scene, checking every step; returns the world and the bodies' particles.
local function settle(into)
  local w = tether.load("scripts/drop_bodies.lua", { into = into, size = size })
  local deepest = 0
  for _ = 1, 600 do
    w:step()
    deepest = math.max(deepest, w:stats().max_penetration)
  end
  expect(deepest, "deepest contact at any step, m"):lt(0.01 * size)
  local s = w:stats()
  expect(s.has_nan):is_false()
  expect(s.kinetic_energy, "kinetic energy after 10 s, J"):lt(1e-6)
  local particles = {}
  for i = w:count() - 7, w:count() do particles[#particles + 1] = w:particle_at(i) end
  return w, particles
end

test("bowl: both bodies fall in and rest at the bottom, never 1% into the bowl", function()
  local w, particles = settle("bowl")
  for _, p in ipairs(particles) do
    local x, y, z = w:pos(p)
    -- Inside the bowl's sphere (radius 1.2 about (0, 1.2, 0)) and near its bottom.
    expect(math.sqrt(x * x + (y - 1.2) ^ 2 + z * z), "distance from the bowl's centre"):lt(1.2)
    expect(y, "height"):lt(0.35)
  end
end)

test("staircase: both bodies tumble down to the floor, never 1% into a step", function()
  local w, particles = settle("staircase")
  for _, p in ipairs(particles) do
    local x, y = w:pos(p)
    expect(x, "x: past the last step (2.0)"):gt(2.0)
    expect(y, "height above the floor"):lt(0.35)
    expect(y, "height above the floor"):gt(-1e-6)
  end
end)
