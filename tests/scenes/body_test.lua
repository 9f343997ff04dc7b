-- The body library's building blocks: body.tetra's interface, shared
-- points, frames (including a mirrored shape), momentum and rigid motion,
-- and mat3's polar decomposition.
local body = require "body"
local mat3 = require "mat3"

local function turn(axis, angle)  -- Rodrigues: the rotation by angle about the unit axis
  local a, c, s = axis, math.cos(angle), math.sin(angle)
  local K = { { 0, -a[3], a[2] }, { a[3], 0, -a[1] }, { -a[2], a[1], 0 } }
  return mat3.plus(mat3.plus(mat3.identity(), mat3.times(s, K)), mat3.times(1 - c, mat3.mul(K, K)))
end
local function difference(A, B) return mat3.size(mat3.plus(A, mat3.times(-1, B))) end

test("body.tetra: four particles, six sticks of length size, its own group, mass spread evenly", function()
  local w = tether.world {}
  local b = body.tetra(w, { center = { 0, 1, 0 }, size = 0.5, mass = 4 })
  expect(#b.particles):eq(4)
  expect(#b.sticks):eq(6)
  expect(tostring(b.group):find("^tether%.group") ~= nil):is_true()
  for _, s in ipairs(b.sticks) do
    expect(mat3.norm(mat3.sub({ w:pos(s.a) }, { w:pos(s.b) })), "edge"):near(0.5, 1e-6)
    expect(tostring(s.item):find("^tether%.item stick") ~= nil):is_true()
  end
  for k, p in ipairs(b.particles) do
    expect(w:mass(p)):eq(1)
    expect(mat3.norm(mat3.sub(b.rest[k], { w:pos(p) }))):lt(1e-7)
  end
  expect(mat3.norm(mat3.sub(body.frame(w, b).center, { 0, 1, 0 }))):lt(1e-7)
end)

test("body.tetra: a point given as a particle is shared and keeps its mass", function()
  local w = tether.world {}
  local anchor = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local b = body.tetra(w, { points = { anchor, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, masses = { false, 1, 2, 3 } })
  expect(b.particles[1] == anchor):is_true()
  expect(w:count()):eq(4)
  expect(w:mass(b.particles[1])):eq(0)
  expect(w:mass(b.particles[3])):eq(2)
  -- The immovable particle counts in the frame as the mean of the others.
  expect(b.weights[1]):near(2, 1e-6)
end)

test("body.tetra checks its options", function()
  local w = tether.world {}
  expect_error(function() body.tetra(w, { points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } } }) end,
    "body.tetra: the four points are coplanar")
  expect_error(function() body.tetra(w, { points = { { 0, 0, 0 }, { 1, 0, 0 } } }) end,
    "option 'points' = {{...}, {...}}: expected 4 points")
  expect_error(function() body.tetra(w, { masses = { 1, false, 1, 1 } }) end,
    "point 2 is a new particle and needs a mass")
  expect_error(function() body.tetra(w, { sise = 1 }) end, "option 'sise' is unknown")
  local message = expect_error(function() body.tetra(w, { size = -1 }) end, "must be > 0")
  expect(message:find("body_test.lua:%d+:") ~= nil, "error names the scene's line"):is_true()
end)

-- Every particle placed at t + R·(rest − c₀): the frame gives back t and R.
test("body.frame recovers the rotation and centre a body was moved to", function()
  local w = tether.world {}
  local b = body.tetra(w, { points = { { 0.6, 0.1, 0.05 }, { -0.3, 0.5, -0.2 }, { -0.25, -0.45, 0.3 }, { 0.1, -0.1, -0.55 } },
    masses = { 1, 2, 1.5, 0.7 } })
  local c0 = body.frame(w, b).center
  local R, t = turn(mat3.scale(1 / math.sqrt(3), { 1, 1, -1 }), 2.5), { 0.3, -0.2, 0.1 }
  for k, p in ipairs(b.particles) do
    local x = mat3.add(mat3.add(c0, t), mat3.apply(R, mat3.sub(b.rest[k], c0)))
    w:set_pos(p, x[1], x[2], x[3])
  end
  local f = body.frame(w, b)
  expect(difference(f.rotation, R), "|R − R_true|"):lt(1e-6)  -- float positions
  expect(mat3.norm(mat3.sub(f.center, mat3.add(c0, t))), "centre"):lt(1e-6)
  expect(f.inverted):is_false()
end)

test("body.frame of a mirrored body is inverted; of a flattened one, an error", function()
  local w = tether.world {}
  local b = body.tetra(w, {})
  for _, p in ipairs(b.particles) do
    local x, y, z = w:pos(p)
    w:set_pos(p, -x, y, z)  -- mirrored in the plane x = 0
  end
  local f = body.frame(w, b)
  expect(f.inverted):is_true()
  expect(mat3.det(f.rotation)):near(-1, 1e-12)
  for _, p in ipairs(b.particles) do
    local x, _, z = w:pos(p)
    w:set_pos(p, x, 0, z)
  end
  local message = expect_error(function() body.frame(w, b) end, "flat or collapsed")
  expect(message:find("body_test.lua:%d+:") ~= nil, "error names the scene's line"):is_true()
end)

-- set_motion gives every particle V + ω × (x − c); for a rigid body that
-- is an angular momentum I·ω, with I = Σ m (|r|² 1 − r rᵀ) about c.
test("body.set_motion sets a rigid motion: P = M·V and L = I·ω", function()
  local w = tether.world {}
  local b = body.tetra(w, { points = { { 0.6, 0.1, 0.05 }, { -0.3, 0.5, -0.2 }, { -0.25, -0.45, 0.3 }, { 0.1, -0.1, -0.55 } },
    masses = { 1, 2, 1.5, 0.7 } })
  local V, omega = { 0.5, -1, 2 }, { 3, -1, 0.5 }
  body.set_motion(w, b, { velocity = V, spin = omega })
  local m = body.momentum(w, b)
  local I = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }
  for _, p in ipairs(b.particles) do
    local r = mat3.sub({ w:pos(p) }, m.center)
    I = mat3.plus(I, mat3.times(w:mass(p), mat3.plus(mat3.times(mat3.dot(r, r), mat3.identity()), mat3.times(-1, mat3.outer(r, r)))))
  end
  expect(m.mass):near(5.2, 1e-6)
  expect(mat3.norm(mat3.sub(m.linear, mat3.scale(m.mass, V))), "|P − M·V|"):lt(1e-4)
  local L = mat3.apply(I, omega)
  -- Velocities come back through float positions: (x − x*)/dt, ~1e-5 relative.
  expect(mat3.norm(mat3.sub(m.angular, L)) / mat3.norm(L), "|L − I·ω|/|L|"):lt(1e-4)
end)

-- A = R·S with S symmetric positive definite: the polar factor is R.
test("mat3.polar returns the rotation of A = R·S, and nil for a singular A", function()
  local R = turn(mat3.scale(1 / math.sqrt(14), { 1, 2, 3 }), 1.2)
  local S = { { 2, 0.3, -0.1 }, { 0.3, 1, 0.2 }, { -0.1, 0.2, 0.5 } }
  expect(difference(mat3.polar(mat3.mul(R, S)), R), "|polar(R·S) − R|"):lt(1e-12)
  local mirrored = mat3.mul(mat3.mul(R, { { -1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }), S)
  expect(mat3.det(mat3.polar(mirrored))):near(-1, 1e-12)
  expect(mat3.polar({ { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 } }) == nil):is_true()
end)
