-- The basis body of scripts/basis.lua: three sticks and three orthogonal
-- constraints hold four particles as a rigid body.
local body = require "body"
local mat3 = require "mat3"

-- The worst edge-length error and the worst |cos| between two axes.
local function shape_error(w, b)
  local o = { w:pos(b.particles[1]) }
  local axes, stretch, skew = {}, 0, 0
  for k = 2, 4 do
    axes[k - 1] = mat3.sub({ w:pos(b.particles[k]) }, o)
    stretch = math.max(stretch, math.abs(mat3.norm(axes[k - 1]) - 0.5) / 0.5)
  end
  for k = 1, 3 do
    local u, v = axes[k], axes[k % 3 + 1]
    skew = math.max(skew, math.abs(mat3.dot(u, v)) / (mat3.norm(u) * mat3.norm(v)))
  end
  return stretch, skew
end

-- Measured: lengths 9.8e-5, |cos| 5.3e-5, |ΔL|/|L| 1.6e-5 (4 iterations).
test("tumbling free, it keeps its lengths and right angles and, with shake, its angular momentum", function()
  local w, scene = tether.load("scripts/basis.lua", { zero_g = true })
  local b = scene.body
  local L0 = body.momentum(w, b).angular
  local worst_stretch, worst_skew, drift = 0, 0, 0
  for _ = 1, 600 do
    w:step()
    local stretch, skew = shape_error(w, b)
    worst_stretch, worst_skew = math.max(worst_stretch, stretch), math.max(worst_skew, skew)
    drift = math.max(drift, mat3.norm(mat3.sub(body.momentum(w, b).angular, L0)) / mat3.norm(L0))
  end
  expect(worst_stretch, "worst relative axis length error"):lt(1e-3)
  expect(worst_skew, "worst |cos| between axes"):lt(1e-3)
  expect(drift, "angular momentum drift |ΔL|/|L|"):lt(1e-4)
  expect(w:stats().counters["orthogonal.linear_steps"], "orthogonal linear steps"):eq(0)
end)

test("the world's residual reports the orthogonal constraints' |cos| with the sticks' stretch", function()
  local w, scene = tether.load("scripts/basis.lua", { zero_g = true })
  w:step(100)
  local stretch, skew = shape_error(w, scene.body)
  local s = w:stats()
  expect(s.constraints.orthogonal):eq(3)
  expect(s.constraints.stick):eq(3)
  expect(s.max_stretch, "max_stretch"):near(math.max(stretch, skew), 1e-6)
end)

test("thrown into the cube world it stays inside, keeps its shape and ends lying on the floor", function()
  local w, scene = tether.load("scripts/basis.lua")
  local b = scene.body
  local worst_stretch, worst_skew = 0, 0
  for _ = 1, 600 do
    w:step()
    local stretch, skew = shape_error(w, b)
    worst_stretch, worst_skew = math.max(worst_stretch, stretch), math.max(worst_skew, skew)
    for _, p in ipairs(b.particles) do
      local x, y, z = w:pos(p)
      expect(math.max(math.abs(x), math.abs(y), math.abs(z)), "|coordinate|"):le(1 + 1e-6)
    end
  end
  -- Walls push particles one at a time, so the shape gives a little on
  -- impact (measured: 2.7e-2 and 2.6e-2) and recovers.
  expect(worst_stretch, "worst relative axis length error"):lt(0.05)
  expect(worst_skew, "worst |cos| between axes"):lt(0.05)
  local stretch, skew = shape_error(w, b)
  expect(stretch, "final axis length error"):lt(1e-3)
  expect(skew, "final |cos|"):lt(1e-3)
  expect(body.frame(w, b).inverted, "inside out"):is_false()
  local on_floor = 0
  for _, p in ipairs(b.particles) do
    local _, y = w:pos(p)
    if y < -1 + 1e-3 then on_floor = on_floor + 1 end
  end
  expect(on_floor, "particles on the floor"):eq(3)
  -- The floor has no friction: it slides, slower after each wall it meets
  -- (31 J thrown, measured 0.083 J left after 10 s).
  expect(w:stats().kinetic_energy, "kinetic energy after 10 s, J"):lt(0.1)
end)

test("body.basis checks its options", function()
  local w = tether.world {}
  expect_error(function() body.basis(w, { size = 0 }) end, "body.basis: option 'size' = 0: must be > 0")
  expect_error(function() body.basis(w, { masses = { 1, 2, 3 } }) end, "option 'masses'")
  expect_error(function() body.basis(w, { group = w:group { iterations = 2 }, iterations = 3 }) end,
    "give option 'group' or option 'iterations', not both")
  expect_error(function() body.basis({}, {}) end, "expected a world")
end)
