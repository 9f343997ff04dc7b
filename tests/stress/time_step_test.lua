-- The reference cloth (scripts/cloth.lua: 32×32, two corners held, 8 passes,
-- square-root approximation) and a 20-link chain, at time steps from 1/600 s
-- to 1/10 s, for six simulated seconds each.
--
-- A longer step lets gravity stretch the sticks by g·dt² each step against
-- the same 8 passes, so the stretch grows with dt (the figures printed: the
-- cloth at 1/10 s swings between 150% and 800% rms), but nothing may blow up:
-- every state finite, energy only lost, and the stretch bounded — the last
-- three seconds never exceed the first three by more than a quarter.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"
local rope = require "rope"

local rates = { 600, 240, 60, 30, 10 }

-- scripts/cloth.lua as written, with the world's dt replaced.
local function reference_cloth(dt)
  local world = tether.world
  tether.world = function(settings)
    settings.dt = dt
    return world(settings)
  end
  local ok, w = pcall(tether.load, "scripts/cloth.lua")
  tether.world = world
  assert(ok, w)
  return w
end

local function chain(dt)
  local w = tether.world { dt = dt, iterations = 8 }
  rope.chain(w, { from = { 0, 0, 0 }, to = { 1, 0, 0 }, links = 20 })
  return w
end

-- Runs 6 s and compares the largest rms stretch of the last 3 s with the first's.
local function run(name, w, rate)
  local first, later = 0, 0
  local f = measure.run(w, 6 * rate, {
    each = function(_, n)
      local rms = w:stats().rms_stretch
      if n <= 3 * rate then first = math.max(first, rms) else later = math.max(later, rms) end
    end,
  })
  measure.print(string.format("%s, dt 1/%d", name, rate), f)
  print(string.format("    largest rms stretch: first 3 s %.3g, last 3 s %.3g", first, later))
  measure.expect_stable(f, 1e-3)
  expect(later, "largest rms stretch of the last 3 s against the first 3 s"):le(1.25 * first)
  return f
end

test("the reference cloth from dt 1/600 to 1/10 s: finite, dissipative, bounded", function()
  for _, rate in ipairs(rates) do
    local w = reference_cloth(1 / rate)
    expect(w:count()):eq(32 * 32)
    run("reference cloth", w, rate)
  end
end)

test("a chain from dt 1/600 to 1/10 s: finite, dissipative, bounded", function()
  for _, rate in ipairs(rates) do run("20-link chain", chain(1 / rate), rate) end
end)
