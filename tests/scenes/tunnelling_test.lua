-- Fast bodies against a zero-thickness floor (shapes/meshes/floor_100.obj) at
-- the default dt = 1/60. Contacts are speculative: found from where a step
-- begins, grown by how far the body moves in it, so nothing gets through
-- however fast: a sphere at 1000 m/s (17 m a step) stops on the floor. Where
-- it does give out is the body: a stop of many body sizes in one step is more
-- than a tetra-body's four stick passes can carry, and it is crushed flat.
local body = require "body"
local collision = require "collision"

local function drop(shape, speed)
  local w = tether.world {}
  collision.load_mesh(w, "shapes/meshes/floor_100.obj")
  local particles
  if shape == "sphere" then
    particles = { w:particle { pos = { 0.3, 1.0, 0.2 } } }
    w:add("hull_vertex", { a = particles[1], b = particles[1], c = particles[1], d = particles[1], body = 1e6, radius = 0.05 })
  else
    local b = body.tetra(w, { center = { 0.3, 1.0, 0.2 }, size = 0.3 })
    if shape == "tetra" then collision.tetra(w, b) else collision.cube(w, b) end
    particles = b.particles
  end
  for _, p in ipairs(particles) do w:set_vel(p, 0, -speed, 0) end
  return w, particles
end

local function lowest(w, particles)
  local y = math.huge
  for _, p in ipairs(particles) do
    local _, py = w:pos(p)
    y = math.min(y, py)
  end
  return y
end

for _, case in ipairs { { "sphere", 1000 }, { "tetra", 20 }, { "cube", 100 } } do
  local shape, top = case[1], case[2]
  test(string.format("%s dropped at up to %d m/s onto a zero-thickness floor never gets below it", shape, top), function()
    for _, speed in ipairs { 5, top / 4, top } do
      local w, particles = drop(shape, speed)
      local worst = math.huge
      for _ = 1, 120 do
        w:step()
        worst = math.min(worst, lowest(w, particles))
      end
      expect(worst, string.format("lowest particle at %g m/s, m", speed)):gt(-1e-4)
      expect(w:stats().has_nan):is_false()
    end
  end)
end

test("the limit: a tetra-body stopped from 100 m/s (6 sizes a step) in one step is crushed flat", function()
  local w, particles = drop("tetra", 100)
  local function volume()
    local p = {}
    for k = 1, 4 do p[k] = { w:pos(particles[k]) } end
    local a, b, c = {}, {}, {}
    for i = 1, 3 do a[i], b[i], c[i] = p[2][i] - p[1][i], p[3][i] - p[1][i], p[4][i] - p[1][i] end
    return math.abs(a[1] * (b[2] * c[3] - b[3] * c[2]) - a[2] * (b[1] * c[3] - b[3] * c[1]) + a[3] * (b[1] * c[2] - b[2] * c[1])) / 6
  end
  local rest = volume()
  w:step()
  expect(lowest(w, particles), "lowest particle after the stop, m"):gt(-1e-4)
  expect(volume() / rest, "volume left after the stop"):lt(0.01)
end)
