-- XPBD: a compliant stick's stiffness does not depend on the substep count.
-- A mass m hanging on a stick of compliance α stretches by α·m·g at rest.
local function static_stretch(substeps, compliance, mass)
  local w = tether.world { integrator = "xpbd", substeps = substeps, damping = 0.05 }
  local top = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local bob = w:particle { pos = { 0, -1, 0 }, mass = mass }
  w:add("stick", { a = top, b = bob, compliance = compliance })
  w:step(1200)  -- 20 s, settled by the damping
  local _, y = w:pos(bob)
  return -y - 1
end

test("static stretch matches compliance times load to 1%, for 1, 4 and 16 substeps", function()
  local compliance, mass = 1e-3, 2
  local expected = compliance * mass * 9.81
  for _, substeps in ipairs { 1, 4, 16 } do
    local stretch = static_stretch(substeps, compliance, mass)
    expect(stretch, substeps .. " substeps"):near(expected, 0.01 * expected)
  end
end)

test("a rigid stick (compliance 0) does not stretch", function()
  expect(math.abs(static_stretch(4, 0, 2))):lt(1e-5)
end)

test("xpbd settings are checked", function()
  expect_error(function() tether.world { integrator = "xpbd", substeps = 2.5 } end, "substeps = 2.5: must be a whole number")
  expect_error(function() tether.world { integrator = "xpbd", substeps = 0 } end, "parameter 'substeps' = 0")
end)

test("substeps keep the world's velocity between steps", function()
  -- w:set_vel places x* one step behind, which starts Verlet off by half a
  -- step of gravity: after t seconds y is off by g·h·t/2 with h the (sub)step.
  local w = tether.world { integrator = "xpbd", substeps = 8 }
  local p = w:particle { pos = { 0, 0, 0 } }
  w:set_vel(p, 1, 2, 0)
  w:step(60)
  local x, y = w:pos(p)
  local exact_y = 2 - 9.81 / 2
  expect(y):near(exact_y, 9.81 * (1 / 480) / 2 * 1.05)
  expect(x):near(1, 1e-4)
  local vx, vy = w:vel(p)
  expect(vx):near(1, 1e-3)
  expect(vy):near(2 - 9.81, 0.02)
end)
