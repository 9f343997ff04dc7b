-- Motion control: a pin's compliance (an XPBD spring) and body.drive /
-- body.steer, which pin a body's particles to a moving target frame.
local body = require "body"
local mat3 = require "mat3"

-- A 2 kg particle on a pin of compliance α under gravity, damped to rest:
-- it hangs at at + α·m·g whatever the pass count (XPBD's multiplier).
test("a soft pin under gravity sags by compliance·m·g, with 1 pass or 8", function()
  for _, iterations in ipairs { 1, 8 } do
    local w = tether.world { iterations = iterations, damping = 0.05 }
    local p = w:particle { pos = { 0, 1, 0 }, mass = 2 }
    w:add("pin", { p = p, at = { 0, 1, 0 }, compliance = 0.001 })
    w:step(600)
    local x, y = w:pos(p)
    expect(x):eq(0)
    -- α·m·g = 0.001 · 2 · 9.81 = 0.01962 m.
    expect(1 - y, "sag with " .. iterations .. " passes, m"):near(0.01962, 0.01962 * 0.01)
  end
end)

-- Undamped, the same spring swings with ω = 1/√(m·α): here 1 kg and
-- α = 0.01 m/N, ω = 10 rad/s, period 0.628 s (38 steps at 1/60 s).
-- Without gravity the watchdog's energy scale (initial kinetic energy plus
-- what gravity could give) is zero: the energy the spring holds is beyond
-- it, so the watchdog is off in these worlds.
test("a soft pin without gravity oscillates with the period 2π√(m·α), within 3%", function()
  local w = tether.world { gravity = { 0, 0, 0 }, watchdog = false }
  local p = w:particle { pos = { 0.1, 0, 0 }, mass = 1 }
  w:add("pin", { p = p, at = { 0, 0, 0 }, compliance = 0.01 })
  local crossings, previous = {}, 0.1
  for step = 1, 600 do
    w:step()
    local x = w:pos(p)
    if (previous > 0) ~= (x > 0) then crossings[#crossings + 1] = (step - 1 + previous / (previous - x)) / 60 end
    previous = x
  end
  expect(#crossings, "zero crossings in 10 s"):ge(20)
  local period = 2 * (crossings[#crossings] - crossings[1]) / (#crossings - 1)
  expect(period, "period, s"):near(2 * math.pi * math.sqrt(0.01), 0.03 * 2 * math.pi * math.sqrt(0.01))
end)

-- A tetra-body steered along a circle by a stiff drive: it follows the
-- target frame, turning with it, and its shape holds.
local function circle(t) return { math.cos(t), 1 + 0.2 * math.sin(2 * t), math.sin(t) } end
local function turn_y(t)
  local c, s = math.cos(t), math.sin(t)
  return { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } }
end

local function steer_around(compliance)
  local w = tether.world { gravity = { 0, -9.81, 0 }, damping = 0.02 }
  local b = body.tetra(w, { center = circle(0), size = 0.3, mass = 1, iterations = 8 })
  local d = body.drive(w, b, { compliance = compliance })
  local off, turned = 0, 0
  for step = 1, 600 do
    local t = step / 60 * 0.5
    body.steer(w, d, circle(t), turn_y(t))
    w:step()
    if step > 120 then
      local f = body.frame(w, b)
      off = math.max(off, mat3.norm(mat3.sub(f.center, circle(t))))
      local R = mat3.mul(mat3.transpose(turn_y(t)), f.rotation)
      turned = math.max(turned, math.acos(math.max(-1, math.min(1, (R[1][1] + R[2][2] + R[3][3] - 1) / 2))))
    end
  end
  return off, turned, w:stats().max_stretch
end

test("a hard drive holds a body exactly on its moving target frame", function()
  local off, turned, stretch = steer_around(0)
  expect(off, "centre off target, m"):lt(1e-5)
  expect(turned, "turned off target, rad"):lt(1e-4)
  expect(stretch, "stretch"):lt(1e-5)
end)

-- The soft drive is a spring on each particle: α = 0.005 m/N on 0.25 kg
-- (ω = 28 rad/s) sags by α·m·g = 1.2 cm under gravity and trails the moving
-- target a little (measured: 1.3 cm off, 7.6e-4 rad; the hard drive 4e-8 m
-- and 2e-7 rad).
test("a soft drive pulls a body along behind its target, near it and turning with it", function()
  local off, turned, stretch = steer_around(0.005)
  expect(off, "centre off target, m"):lt(0.05)
  expect(off, "centre off target, m"):gt(0.005)  -- it is a spring, not a pin
  expect(turned, "turned off target, rad"):lt(0.1)
  expect(stretch, "stretch"):lt(1e-3)
end)

-- Motion control through the joints: a free body with two bodies hinged
-- behind it, in zero gravity; only the first is driven, 1 m along x in 2 s,
-- and the others follow through their shared particles.
test("dragging the first of three hinged bodies brings the others along", function()
  local w = tether.world { gravity = { 0, 0, 0 }, damping = 0.05, watchdog = false }  -- the drive brings the energy
  local a = body.tetra(w, { center = { 0, 0, 0 }, size = 0.3, iterations = 16 })
  local p3, p4 = { w:pos(a.particles[3]) }, { w:pos(a.particles[4]) }
  local down = { 0, -0.2, 0 }
  local b = body.hinge(w, a, 3, 4, { points = { mat3.add(p3, down), mat3.add(p4, mat3.add(down, { 0.1, 0, 0.1 })) },
    iterations = 16 })
  local c = body.ball(w, b, 3, { points = { mat3.add({ w:pos(b.particles[3]) }, { 0.1, -0.2, 0 }),
    mat3.add({ w:pos(b.particles[3]) }, { -0.1, -0.2, 0.05 }), mat3.add({ w:pos(b.particles[3]) }, { 0, -0.15, -0.15 }) },
    iterations = 16 })
  local d = body.drive(w, a, { compliance = 0 })
  local start = body.frame(w, c).center
  for step = 1, 600 do
    body.steer(w, d, { math.min(1, step / 120), 0, 0 })
    w:step()
  end
  local moved = mat3.sub(body.frame(w, c).center, start)
  -- Measured: the last body moved 0.74 m along x (swinging round behind the
  -- first as it went), and every shape held (stretch 1.5e-7).
  expect(moved[1], "last body moved along x, m"):gt(0.5)
  expect(w:stats().max_stretch, "stretch"):lt(1e-3)
end)

test("body.drive and body.steer check their arguments", function()
  local w = tether.world {}
  local b = body.tetra(w, {})
  local d = body.drive(w, b, { compliance = 0.01 })
  expect_error(function() body.drive(w, b, { compliance = -1 }) end, "body.drive: option 'compliance' = -1: must be >= 0")
  expect_error(function() body.drive(w, {}, {}) end, "body.drive: expected a body")
  expect_error(function() body.steer(w, {}, { 0, 0, 0 }) end, "body.steer: expected a drive")
  expect_error(function() body.steer(w, d, { 0, 0 }) end, "body.steer: center = {0, 0}: expected {x, y, z}")
  expect_error(function() body.steer(w, d, { 0, 0, 0 }, { { 2, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }) end,
    "body.steer: rotation = {{...}, {...}, {...}}: not a rotation")
end)
