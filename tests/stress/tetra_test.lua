-- Tetra-bodies (four particles, six sticks, their own group of 4 passes)
-- that are degenerate: flat, collinear, inverted, or started inside the
-- ground. body.tetra refuses coplanar points by design, so they are built
-- here from w:particle and sticks.
--
-- Six distances fix four points only up to a mirror image: an inverted body
-- is as valid to the sticks as the original, and stays inverted. A flat one
-- is rigid but has no stiffness out of its plane to first order.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"

local s = 1 / math.sqrt(8)
local regular = { { s, s, s }, { s, -s, -s }, { -s, s, -s }, { -s, -s, s } }  -- edge 1

local function sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
local function length(v) return math.sqrt(v[1] ^ 2 + v[2] ^ 2 + v[3] ^ 2) end

-- Six times the signed volume of the tetrahedron p1..p4 (points).
local function volume6(p)
  local a, b, c = sub(p[2], p[1]), sub(p[3], p[1]), sub(p[4], p[1])
  return a[1] * (b[2] * c[3] - b[3] * c[2]) - a[2] * (b[1] * c[3] - b[3] * c[1]) + a[3] * (b[1] * c[2] - b[2] * c[1])
end

-- A tetra-body at `points`, its sticks at the lengths of `shape` (default:
-- the points themselves), spinning at `spin` rad/s about y.
local function tetra(w, points, shape, spin)
  shape, spin = shape or points, spin or 0
  local particles, group = {}, w:group { iterations = 4 }
  for k = 1, 4 do particles[k] = w:particle { pos = points[k], mass = 0.25 } end
  for i = 1, 3 do
    for j = i + 1, 4 do
      w:stick(particles[i], particles[j], { group = group, rest = length(sub(shape[i], shape[j])) })
    end
  end
  for _, p in ipairs(particles) do
    local x, _, z = w:pos(p)
    w:set_vel(p, spin * z, 0, -spin * x)
  end
  return particles
end

local function positions(w, particles)
  local out = {}
  for k, p in ipairs(particles) do out[k] = { w:pos(p) } end
  return out
end

test("flat and collinear bodies spin rigidly", function()
  local square = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 0, 0, 1 } }
  local line = { { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } }
  for _, case in ipairs { { "flat square", square }, { "collinear", line } } do
    local w = tether.world { gravity = { 0, 0, 0 } }
    tetra(w, case[2], nil, 10)
    local f = measure.run(w, 600, { gravity = 0 })
    measure.print(case[1] .. ", 10 rad/s", f)
    measure.expect_stable(f, 1e-3)
    expect(f.final.max_stretch, "stretch"):lt(1e-3)
  end
end)

-- Flat means no first-order stiffness across the plane: a vertex kicked out
-- of it meets resistance only as the square of its excursion. The body
-- flaps; it must neither lose its shape for good nor gain energy.
test("a flat body kicked across its plane flaps but keeps its shape and energy", function()
  local w = tether.world { gravity = { 0, 0, 0 } }
  local p = tetra(w, { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 0, 1 }, { 0, 0, 1 } })
  w:set_vel(p[1], 0, 1, 0)
  local f = measure.run(w, 1200, { gravity = 0 })
  measure.print("flat square, one vertex kicked across at 1 m/s", f)
  measure.expect_stable(f, 1e-3)
  expect(f.max_stretch, "largest stretch while flapping"):lt(0.1)
end)

-- The fourth vertex at the centroid of the other three: its sticks are 42%
-- short and push it only within the plane, so it pops out one side within
-- a few steps; the correction becomes velocity there, and from then on the
-- body is an ordinary spinning tetrahedron.
test("a body started flat with a regular tetrahedron's lengths pops into shape", function()
  local c = {}
  for k = 1, 3 do c[k] = (regular[1][k] + regular[2][k] + regular[3][k]) / 3 end
  local w = tether.world {}
  local p = tetra(w, { regular[1], regular[2], regular[3], c }, regular)
  local f = measure.run(w, 600, { from = 30 })
  measure.print("vertex 4 in the plane of 1-2-3", f)
  measure.expect_stable(f, 1e-3)
  expect(f.final.max_stretch, "stretch once popped"):lt(1e-3)
  expect(math.abs(volume6(positions(w, p))), "6 × volume, as the regular body's"):near(math.abs(volume6(regular)), 1e-3)
end)

-- Without gravity, so that the energy is not the float resolution of a body
-- that has fallen 500 m (see far_from_origin_test.lua).
test("an inverted body stays inverted, rigid, and keeps its energy", function()
  local c = {}
  for k = 1, 3 do c[k] = (regular[1][k] + regular[2][k] + regular[3][k]) / 3 end
  local mirrored = { regular[1], regular[2], regular[3], { 2 * c[1] - regular[4][1], 2 * c[2] - regular[4][2], 2 * c[3] - regular[4][3] } }
  local half = { regular[1], regular[2], regular[3], { 1.5 * c[1] - 0.5 * regular[4][1], 1.5 * c[2] - 0.5 * regular[4][2], 1.5 * c[3] - 0.5 * regular[4][3] } }
  expect(volume6(mirrored) * volume6(regular), "the mirror image has the opposite orientation"):lt(0)
  for _, spin in ipairs { 2, 10 } do
    local w = tether.world { gravity = { 0, 0, 0 } }
    local p = tetra(w, mirrored, regular, spin)
    local f = measure.run(w, 600, { gravity = 0 })
    measure.print(string.format("mirrored body, %g rad/s", spin), f)
    measure.expect_stable(f, 1e-3)
    expect(f.max_stretch, "stretch"):lt(1e-3)
    expect(volume6(positions(w, p)), "6 × volume"):near(volume6(mirrored), 1e-3)
    -- Half way through the mirror: lengths violated, it resolves to one side.
    w = tether.world { gravity = { 0, 0, 0 } }
    p = tetra(w, half, regular, spin)
    f = measure.run(w, 600, { from = 30, gravity = 0 })
    measure.print(string.format("vertex 4 half way through its face, %g rad/s", spin), f)
    measure.expect_stable(f, 1e-3)
    expect(f.final.max_stretch, "stretch once resolved"):lt(1e-3)
    expect(math.abs(volume6(positions(w, p))), "6 × |volume|"):near(math.abs(volume6(regular)), 1e-3)
  end
end)

-- Started inside the ground, every vertex below it is pushed out by the
-- plane in the first pass, x* with it, so nothing is thrown out at the speed
-- of that move. Partly inside (0.1 m), the body comes out and sits on the
-- ground. Wholly inside (5 m), all four vertices land in the plane y = 0,
-- where every stick's correction lies in the plane too: distance constraints
-- alone cannot lift a vertex out again, so the body stays flattened (30%
-- stretch), spinning on the frictionless ground with what its first steps'
-- fight gave it — a limit of tetra-bodies without a volume constraint, and
-- of colliders that push particles rather than bodies out.
test("a body started inside the ground comes out, or lies flattened without gaining energy", function()
  local body = require "body"
  for _, depth in ipairs { 0.1, 5 } do
    local w = tether.world {}
    w:add("plane", {})
    local b = body.tetra(w, { center = { 0, -depth, 0 }, size = 0.5, mass = 1 })
    local f = measure.run(w, 600, { from = 10 })
    measure.print(string.format("tetra-body %g m inside the ground", depth), f)
    measure.expect_stable(f, 1e-3)
    for k, p in ipairs(b.particles) do
      local _, y = w:pos(p)
      expect(y, "vertex " .. k .. " height"):ge(0):lt(1)
    end
    if depth < 0.5 then expect(f.final.max_stretch, "stretch once out"):lt(1e-3) end
  end
end)
