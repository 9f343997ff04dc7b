-- Huge initial velocities: the reference cloth held at its corners and a
-- free cloth thrown at up to 1e12 m/s, a chain spun at up to 1e9 m/s at its
-- tips; and a start so fast that one step would overflow float.
--
-- A held cloth thrown at speed is yanked back by its corners every step, a
-- violent but dissipative fight; a free one flies off, soon far enough from
-- the origin that float no longer resolves its sticks (see
-- far_from_origin_test.lua), which scrambles its shape but not its energy.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"
local cloth = require "cloth"
local rope = require "rope"

local function thrown(pinned, v)
  local w = tether.world { iterations = 8 }
  cloth.grid(w, { nx = 16, pinned = pinned and { { 1, 1 }, { 16, 1 } } or nil })
  for i = 1, w:count() do w:set_vel(w:particle_at(i), v, 0.5 * v, 0) end
  return w
end

for _, v in ipairs { 1e3, 1e6, 1e12 } do
  test(string.format("cloths thrown at %g m/s stay finite and lose energy", v), function()
    for _, pinned in ipairs { true, false } do
      local f = measure.run(thrown(pinned, v), 120)
      measure.print(string.format("%s cloth at %g m/s", pinned and "held" or "free", v), f)
      -- Float resolves a velocity n steps out from the origin to about
      -- n·6e-8 of itself: 120 steps leave the energy 1.4e-5 uncertain.
      measure.expect_stable(f, 1e-4)
    end
  end)
end

test("a chain spun at up to 1e9 m/s stays finite and loses energy", function()
  for _, v in ipairs { 1e3, 1e6, 1e9 } do
    local w = tether.world { gravity = { 0, 0, 0 } }
    local r = rope.chain(w, { from = { 0, 0, 0 }, to = { 1, 0, 0 }, links = 10, pin_start = false })
    for k, p in ipairs(r.particles) do w:set_vel(p, 0, v * (k - 6) / 5, 0) end
    local f = measure.run(w, 120, { gravity = 0 })
    measure.print(string.format("chain spun at %g m/s at its tips", v), f)
    measure.expect_stable(f, 1e-4)
  end
end)

-- At 1e30 m/s the previous position is 1.7e28 m away: the very first step's
-- squared distances would overflow float into NaN. The watchdog refuses to
-- start from such a state and says why; the state stays as it was.
test("a start too fast for float is refused before the first step, the state kept", function()
  local w = thrown(true, 1e30)
  local x0, y0 = w:pos(w:particle_at(2))
  local message = expect_error(function() w:step() end, "diverged at step 0: positions out of range")
  print("  " .. message)
  local s = w:stats()
  expect(s.steps, "steps taken"):eq(0)
  expect(s.has_nan, "the state is finite"):is_false()
  local x, y = w:pos(w:particle_at(2))
  expect(x):eq(x0)
  expect(y):eq(y0)
end)
