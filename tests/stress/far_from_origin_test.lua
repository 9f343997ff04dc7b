-- Positions far from the origin with float state. Tether keeps positions
-- (and previous positions) as 32-bit floats: 24 significant bits, so a
-- coordinate near D is a multiple of about D·6e-8 (an ulp: 7.6e-6 m at 100 m,
-- 6.1e-5 m at 1 km, 9.8e-4 m at 10 km, 7.8e-3 m at 100 km). A step moves a
-- particle by v·dt + g·dt², and whatever of that is below half an ulp is
-- lost: at 100 km from the origin with dt = 1/60, gravity's 2.7 mm per step²
-- does not even start a particle falling. Nothing becomes unstable — the
-- state just stops resolving motion — and the figures printed say where.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"
local cloth = require "cloth"

local dt = 1 / 60
local exact_fall = 9.81 * dt * dt * 60 * 61 / 2  -- position Verlet's fall after 1 s from rest

-- How far a particle at (d, d, d) falls in 1 s, against the exact 4.9868 m.
local function fall_error(d)
  local w = tether.world { dt = dt }
  local p = w:particle { pos = { d, d, d } }
  w:step(60)
  local _, y = w:pos(p)
  return math.abs((d - y) - exact_fall) / exact_fall
end

test("a falling particle's precision against its distance from the origin", function()
  local errors = {}
  for _, d in ipairs { 0, 1e2, 1e3, 1e4, 1e5 } do
    errors[d] = fall_error(d)
    print(string.format("  at %-6g m: 1 s of free fall off by %.3g%%", d, 100 * errors[d]))
  end
  expect(errors[0], "at the origin"):lt(1e-5)
  expect(errors[1e2], "at 100 m"):lt(1e-3)
  expect(errors[1e3], "at 1 km"):lt(0.01)
  expect(errors[1e4], "at 10 km"):lt(0.1)
  expect(errors[1e5], "at 100 km gravity's step is below half an ulp: nothing falls"):eq(1)
end)

-- The reference cloth moved to (d, d, d): stable everywhere; it hangs like
-- the one at the origin while the stick lengths (3.2 cm) are many ulps, and
-- stops moving once its steps are below half an ulp.
test("the reference cloth far from the origin: stable, and as accurate as float lets it be", function()
  local at_origin
  for _, d in ipairs { 0, 1e3, 1e4, 1e5 } do
    local w = tether.world { iterations = 8 }
    cloth.grid(w, { nx = 32, origin = { d, d, d }, pinned = { { 1, 1 }, { 32, 1 } } })
    local f = measure.run(w, 300)
    measure.print(string.format("reference cloth at (%g, %g, %g) m", d, d, d), f)
    measure.expect_stable(f, 1e-3)
    if d == 0 then at_origin = f.final.rms_stretch end
    if d <= 1e3 then expect(f.final.rms_stretch, "rms stretch against the origin's"):near(at_origin, 0.05 * at_origin) end
    if d >= 1e5 then expect(f.final.kinetic_energy, "frozen: nothing resolves a step"):eq(0) end
  end
end)
