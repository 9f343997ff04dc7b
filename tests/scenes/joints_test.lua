-- Joints by shared particles (body.hinge, body.ball) and joint limits (the
-- limits plugin's angle_limit and hinge_limit).
local body = require "body"
local mat3 = require "mat3"

local function unit(v) return mat3.scale(1 / mat3.norm(v), v) end

-- The angle of a rotation matrix.
local function rotation_angle(R)
  return math.acos(math.max(-1, math.min(1, (R[1][1] + R[2][2] + R[3][3] - 1) / 2)))
end

test("a chain of hinges turns about the hinge axes only: off-axis drift under 1e-3 rad for 10 s", function()
  local w, chain = tether.load("scripts/hinge_chain.lua")
  expect(#chain.links):eq(6)
  local off_axis, turned = 0, 0
  for _ = 1, 600 do
    w:step()
    for k = 1, #chain.links - 1 do
      local A, B = chain.links[k], chain.links[k + 1]
      local fa, fb = body.frame(w, A), body.frame(w, B)
      -- The hinge's direction as each body carries it from its built pose:
      -- turning about the hinge leaves it where it is; any other turn moves it.
      local axis = unit(mat3.sub(A.rest[4], A.rest[3]))
      off_axis = math.max(off_axis, mat3.angle(mat3.apply(fa.rotation, axis), mat3.apply(fb.rotation, axis)))
      turned = math.max(turned, rotation_angle(mat3.mul(mat3.transpose(fa.rotation), fb.rotation)))
    end
  end
  -- Measured: 5.0e-4 rad off the axes while the hinges turn by up to 0.42 rad.
  expect(off_axis, "largest off-axis turn between linked bodies, rad"):lt(1e-3)
  expect(turned, "largest turn about a hinge, rad"):gt(0.3)
  expect(w:stats().has_nan):is_false()
end)

test("hinged bodies share the two hinge particles and not the stick between them", function()
  local w, chain = tether.load("scripts/hinge_chain.lua", { links = 3 })
  local b = chain.links[2]
  expect(b.particles[1] == chain.links[1].particles[3]):is_true()
  expect(b.particles[2] == chain.links[1].particles[4]):is_true()
  expect(#b.sticks):eq(5)
  expect(b.joint.parent == chain.links[1]):is_true()
  expect(w:count(), "particles: 2 fixed + 2 per link"):eq(8)
  expect(w:stats().constraints.stick, "sticks: 6 + 5 + 5"):eq(16)
  -- A basis body's two axis tips have no stick between them: a body hinged
  -- on them brings its own, or it could not be rigid.
  local basis = body.basis(w, { origin = { 2, 0, 0 }, size = 0.5 })
  local tips = { { w:pos(basis.particles[2]) }, { w:pos(basis.particles[3]) } }
  local hinged = body.hinge(w, basis, 2, 3, { points = { mat3.add(tips[1], { 0.3, 0.3, 0.4 }), mat3.add(tips[2], { 0.1, 0.4, 0.6 }) } })
  expect(#hinged.sticks):eq(6)
end)

-- Two tetra-bodies sharing one particle, spun apart in zero gravity: each
-- keeps its shape, the shared particle stays where both frames put it, and
-- they turn freely relative to each other.
test("a ball joint keeps the shared particle where both bodies' frames put it", function()
  local w = tether.world { gravity = { 0, 0, 0 } }
  local a = body.tetra(w, { center = { -0.25, 0, 0 }, size = 0.4, mass = 2, iterations = 8, shake = true })
  local joint_at = { w:pos(a.particles[1]) }
  local b = body.ball(w, a, 1, { points = { mat3.add(joint_at, { 0.35, 0.1, 0 }), mat3.add(joint_at, { 0.2, -0.25, 0.1 }),
    mat3.add(joint_at, { 0.25, 0.05, -0.3 }) }, mass = 1.5, iterations = 8, shake = true })
  expect(b.particles[1] == a.particles[1]):is_true()
  expect(#b.sticks):eq(6)
  body.set_motion(w, a, { spin = { 0, 0, 3 } })
  body.set_motion(w, b, { spin = { 4, -2, 0 } })
  local apart, relative = 0, 0
  for _ = 1, 600 do
    w:step()
    local here = { w:pos(a.particles[1]) }
    local fa, fb = body.frame(w, a), body.frame(w, b)
    apart = math.max(apart, mat3.norm(mat3.sub(body.to_world(fa, a.rest[1]), here)),
      mat3.norm(mat3.sub(body.to_world(fb, b.rest[1]), here)))
    relative = math.max(relative, rotation_angle(mat3.mul(mat3.transpose(fa.rotation), fb.rotation)))
  end
  -- Measured: 4.7e-5 m off (bodies 0.4 m across) while they turn 3.14 rad apart.
  expect(apart, "joint off either frame's place, m"):lt(1e-3)
  expect(relative, "largest relative turn, rad"):gt(1)
  expect(w:stats().max_stretch, "relative edge error"):lt(1e-3)
end)

-- A two-bone arm held at the shoulder, straight out, its hand flung up at
-- 8 m/s: the forearm whips round and slams into the elbow limit. Bends are
-- computed here from the positions, independently of the plugin.
local function arm(w, limit_kind, limit)
  local shoulder = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local elbow = w:particle { pos = { 0.3, 0, 0 }, mass = 1 }
  local wrist = w:particle { pos = { 0.6, 0, 0.01 }, mass = 0.5 }
  w:stick(shoulder, elbow)
  w:stick(elbow, wrist)
  local axis = { w:particle { pos = { 0, 0, -1 }, mass = 0 }, w:particle { pos = { 0, 0, 1 }, mass = 0 } }
  if limit_kind == "angle_limit" then
    w:add("angle_limit", { a = shoulder, b = elbow, c = wrist, max = limit })
  elseif limit_kind == "hinge_limit" then
    w:add("hinge_limit", { a = shoulder, b = elbow, c = wrist, axis_a = axis[1], axis_b = axis[2], min = 0, max = limit })
  end
  w:set_vel(wrist, 0, 8, 0)
  return function()
    local s, e, x = { w:pos(shoulder) }, { w:pos(elbow) }, { w:pos(wrist) }
    local u, v = mat3.sub(e, s), mat3.sub(x, e)
    return mat3.angle(u, v), mat3.signed_angle(u, v, { 0, 0, 1 })
  end
end

-- Runs 10 s; returns the largest unsigned bend and the signed range, over
-- the whole run and after the first second.
local function swing(limit_kind, limit)
  local w = tether.world { iterations = 16 }
  local bend = arm(w, limit_kind, limit)
  local worst, worst_settled, low, high = 0, 0, math.huge, -math.huge
  for step = 1, 600 do
    w:step()
    local b, signed = bend()
    worst = math.max(worst, b)
    if step > 60 then worst_settled = math.max(worst_settled, b) end
    if step > 60 then low, high = math.min(low, signed), math.max(high, signed) end
  end
  expect(w:stats().has_nan):is_false()
  return worst, worst_settled, low, high
end

test("an elbow limit of 90° is never exceeded by more than 2° once settled", function()
  local free = swing(nil)
  local _, free = swing(nil)
  expect(math.deg(free), "unlimited elbow's largest bend after 1 s, °"):gt(110)  -- measured 116°
  local worst, settled = swing("angle_limit", math.rad(90))
  -- Measured: 90.00° at most, over the whole run and after the first second.
  expect(math.deg(settled), "largest bend after 1 s, °"):lt(92)
  expect(math.deg(worst), "largest bend, °"):lt(92)
  expect(math.deg(settled), "largest bend after 1 s, °"):gt(85)  -- it did reach the limit
end)

test("a knee limit bends one way only: the signed bend stays in [0°, 60°] within 2°", function()
  local _, _, free_low, free_high = swing(nil)
  expect(math.deg(free_low), "unlimited knee's smallest signed bend, °"):lt(-30)  -- measured −84° and +116°
  expect(math.deg(free_high), "unlimited knee's largest signed bend, °"):gt(90)
  local _, _, low, high = swing("hinge_limit", math.rad(60))
  expect(math.deg(low), "smallest signed bend after 1 s, °"):gt(-2)
  expect(math.deg(high), "largest signed bend after 1 s, °"):lt(62)
  expect(math.deg(high), "largest signed bend after 1 s, °"):gt(55)  -- measured 60.00°: it got there
end)

test("body.ball and body.hinge check their parent and options", function()
  local w = tether.world {}
  local a = body.tetra(w, {})
  expect_error(function() body.ball(w, a, 5, { points = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }) end,
    "body.ball: particle index 5: expected a whole number in 1..4")
  expect_error(function() body.ball(w, {}, 1, { points = { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }) end,
    "expected a body")
  expect_error(function() body.ball(w, a, 1, {}) end, "body.ball: option 'points' is required")
  expect_error(function() body.hinge(w, a, 1, 1, { points = { { 1, 0, 0 }, { 0, 1, 0 } } }) end,
    "the two shared particles must differ")
  expect_error(function() body.hinge(w, a, 1, 2, { points = { { 1, 0, 0 } } }) end, "expected 2 points")
  local p1, p2 = { w:pos(a.particles[1]) }, { w:pos(a.particles[2]) }
  expect_error(function() body.hinge(w, a, 1, 2, { points = { mat3.add(p1, mat3.sub(p2, p1)), mat3.scale(0.5, mat3.add(p1, p2)) } }) end,
    "coplanar")
  expect_error(function() body.tetra(w, { points = { a.particles[1], { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, masses = { 1, 1, 1, 1 } }) end,
    "point 1 is a shared particle, which keeps its own mass; give false")
end)

test("the limit kinds refuse bad parameters with the scene's line, the key and the value", function()
  local w = tether.world {}
  local a, b, c = w:particle { pos = { 0, 0, 0 } }, w:particle { pos = { 1, 0, 0 } }, w:particle { pos = { 1, 1, 0 } }
  local message = expect_error(function() w:add("angle_limit", { a = a, b = b, c = c, max = 4 }) end,
    "w:add('angle_limit'): parameter 'max' = 4: must be in [0, 3.14159]")
  expect(message:find("joints_test.lua:%d+:") ~= nil, "names the line"):is_true()
  expect_error(function() w:add("angle_limit", { a = a, b = b, c = c, min = 1, max = 0.5 }) end,
    "angle_limit: min 1 is greater than max 0.5 (radians)")
  expect_error(function() w:add("hinge_limit", { a = a, b = b, c = c, axis_a = a, axis_b = a }) end,
    "hinge_limit: axis_a and axis_b are the same particle")
  expect_error(function() w:add("hinge_limit", { a = a, b = b, c = c, axis_a = a, axis_b = c, lean = 2 }) end,
    "parameter 'lean' = 2: must be in [0, 1.5708]")
  expect_error(function() w:add("distance_range", { a = a, b = b, max = 1 }) end, "missing parameter 'min'")
  expect_error(function() w:add("orthogonal", { o = a, a = b, b = b }) end, "three different particles")
  expect_error(function() w:add("pin", { p = a, compliance = -1 }) end, "parameter 'compliance' = -1: must be in [0, 1e+30]")
end)
