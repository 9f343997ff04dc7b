-- The divergence watchdog stops an exploding world before its state turns
-- to NaN, and says where; it leaves an inaccurate but bounded run alone.
test("an exploding cloth is stopped with the step, the particle and the constraint kind", function()
  local w = tether.load("scripts/cloth.lua", { n = 64, iterations = 1 })
  local message = expect_error(function() w:step(600) end, "w:step: the world diverged at step ")
  expect(message:find("particle #%d+ at %(") ~= nil, "names the particle"):is_true()
  expect(message:find("largest constraint error in kind stick", 1, true) ~= nil, "names the kind"):is_true()
  local s = w:stats()
  expect(s.has_nan, "the state it stopped at is finite"):is_false()
  expect(s.diverged):eq(message:match("the world (diverged.*)$"))
  expect(s.steps):lt(600)
  expect_error(function() w:step() end, "diverged")  -- and it stays stopped
end)

test("the 128x128 reference cloth at 8 iterations is inaccurate, not diverged: it runs to the end", function()
  local w = tether.load("scripts/cloth.lua", { n = 128, iterations = 8 })
  w:step(600)
  local s = w:stats()
  expect(s.diverged):eq(nil)
  expect(s.rms_stretch, "rms stretch (about 3.8)"):gt(1)
end)

test("watchdog = false lets a world run on", function()
  local w = tether.world { watchdog = false, iterations = 1 }
  local a = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local b = w:particle { pos = { 1, 0, 0 } }
  w:stick(a, b)
  w:set_vel(b, 1e30, 0, 0)
  w:step(10)
  expect(w:stats().diverged):eq(nil)
end)

test("a kick the scene gives between steps is not a divergence", function()
  local w = tether.world {}
  local b = w:particle { pos = { 0, 0, 0 } }
  w:step(10)
  -- 200 m/s: 2e4 J against a scale of 10 J taken before the first step (the
  -- limit 1000 times that); the watchdog takes the scale again after the
  -- scene's own edit.
  w:set_vel(b, 0, 200, 0)
  w:step(10)
  expect(w:stats().diverged):eq(nil)
end)

test("a world without gravity has an energy scale too", function()
  local w = tether.world { gravity = { 0, 0, 0 } }
  local a = w:particle { pos = { 0, 0, 0 } }
  local b = w:particle { pos = { 0, 0, 0 } }
  w:stick(a, b, { rest = 0.5 })  -- coincident: pushed apart in the first step
  w:step(10)
  expect(w:stats().diverged):eq(nil)
end)
