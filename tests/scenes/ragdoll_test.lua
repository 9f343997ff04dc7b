-- The ragdoll (scripts/lib/ragdoll.lua) and its scene (scripts/ragdoll.lua):
-- it falls, lands, never folds through itself and settles.
local body = require "body"
local mat3 = require "mat3"
local ragdoll = require "ragdoll"

-- How far, in radians, a limit's bend (and a hinge's lean) is outside its
-- bounds, measured here from the positions.
local function overshoot(w, limit)
  local bend, lean = ragdoll.bend(w, limit)
  return math.max(limit.min - bend, bend - limit.max, limit.lean and math.abs(lean) - limit.lean or 0, 0)
end

test("tether run scripts/ragdoll.lua --steps 600: settled below 0.05 J, no NaN, no limb inside out", function()
  local w, scene = tether.load("scripts/ragdoll.lua")
  local r = scene.ragdoll
  local worst, worst_name, inverted, lowest = 0, "", false, math.huge
  for step = 1, 600 do
    w:step()
    -- Once settled into its limits (after the first second, which includes
    -- the landing), no joint is more than 2° outside them.
    if step > 60 then
      for _, limit in ipairs(r.limits) do
        local o = overshoot(w, limit)
        if o > worst then worst, worst_name = o, limit.name end
      end
    end
    inverted = inverted or body.frame(w, r.torso).inverted
    for _, p in pairs(r.particles) do
      local _, y = w:pos(p)
      lowest = math.min(lowest, y)
    end
  end
  local s = w:stats()
  expect(s.has_nan):is_false()
  -- Measured 1.3e-4 J; it starts with 633 J to fall and a 12 J push.
  expect(s.kinetic_energy, "kinetic energy after 10 s, J"):lt(0.05)
  -- Measured 0.22° (a hip), during the flailing.
  expect(math.deg(worst), "largest limit overshoot after 1 s, ° (" .. worst_name .. ")"):lt(2)
  expect(inverted, "torso inside out at some step"):is_false()
  expect(lowest, "lowest particle y"):ge(-1e-6)
  -- It fell: the head, 1.75 m up at the start, lies near the floor.
  local _, head_y = w:pos(r.particles.head)
  expect(head_y, "head height, m"):lt(0.3)
  expect(s.counters["hinge_limit.degenerate"], "hinge limits without a plane"):eq(0)
end)

test("a humanoid of 15 particles, 70 kg, a rigid torso, 12 joint limits", function()
  local w = tether.world {}
  local r = ragdoll.humanoid(w, { origin = { 1, 0, 2 } })
  expect(w:count()):eq(15)
  local mass = 0
  for _, p in pairs(r.particles) do mass = mass + w:mass(p) end
  expect(mass, "total mass, kg"):near(70, 1e-5)  -- inverse masses are floats
  local s = w:stats()
  expect(s.constraints.stick, "15 torso pairs + 9 bones"):eq(24)
  expect(s.constraints.angle_limit + s.constraints.hinge_limit):eq(12)
  expect(s.constraints.min_distance):eq(2)
  -- Built standing inside every limit, feet at the origin given.
  for _, limit in ipairs(r.limits) do expect(overshoot(w, limit), limit.name):eq(0) end
  local _, ankle_y = w:pos(r.particles.ankle_l)
  local _, head_y = w:pos(r.particles.head)
  expect(ankle_y):near(0.08, 1e-6)
  expect(head_y):near(1.70, 1e-6)
  -- Its torso faces +z: the sternum is in front of the shoulders.
  local _, _, sternum_z = w:pos(r.particles.sternum)
  expect(sternum_z):gt(2)
  expect(body.frame(w, r.torso).inverted):is_false()
end)

test("height scales the figure and rotation turns it about its feet", function()
  local w = tether.world {}
  local quarter = { { 0, 0, 1 }, { 0, 1, 0 }, { -1, 0, 0 } }  -- a quarter turn about y
  local r = ragdoll.humanoid(w, { height = 0.9, rotation = quarter })
  local x, y, z = w:pos(r.particles.sternum)
  -- Built at (0, 1.30, 0.10), halved, then turned: (0.05, 0.65, 0).
  expect(x):near(0.05, 1e-6)
  expect(y):near(0.65, 1e-6)
  expect(z):near(0, 1e-6)
end)

test("ragdoll.humanoid checks its options", function()
  local w = tether.world {}
  expect_error(function() ragdoll.humanoid(w, { height = -1 }) end, "ragdoll.humanoid: option 'height' = -1: must be > 0")
  expect_error(function() ragdoll.humanoid(w, { rotation = { { 2, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }) end,
    "not a rotation")
  expect_error(function() ragdoll.humanoid(w, { rotation = { { -1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } }) end,
    "not a rotation")
  expect_error(function() ragdoll.humanoid(w, { arms = 3 }) end, "option 'arms' is unknown")
end)
