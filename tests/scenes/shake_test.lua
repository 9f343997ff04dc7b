-- SHAKE, the start-of-step projection: position Verlet with constraints that
-- keeps energy, and a safeguard that makes it never worse than the classic one.
local g = 9.81
local exact_period = 2.36784  -- 1 m pendulum from 90°: 4·sqrt(L/g)·K(sin 45°)

local function period(shake, dt)
  local w = tether.load("scripts/pendulum.lua", { shake = shake, dt = dt })
  local bob = w:particle_at(2)
  local crossings, last_x, t = {}, 1, 0
  for _ = 1, math.floor(12 / dt) do
    w:step()
    t = t + dt
    local x = w:pos(bob)
    if (x < 0) ~= (last_x < 0) then crossings[#crossings + 1] = t - dt + dt * last_x / (last_x - x) end
    last_x = x
  end
  return 2 * (crossings[#crossings] - crossings[1]) / (#crossings - 1)
end

test("the pendulum's period is within 0.1% of exact at dt 1/60 (classic: far off)", function()
  local shake = period(true, 1 / 60)
  expect(math.abs(shake - exact_period) / exact_period, "SHAKE relative period error"):lt(1e-3)
  local classic = period(false, 1 / 60)
  expect(math.abs(classic - exact_period) / exact_period, "classic relative period error"):gt(0.02)
end)

local function energy(w)
  local s = w:stats()
  return s.kinetic_energy + s.potential_energy
end

test("the double pendulum keeps its energy within 1% of m·g·L over 60 s at dt 1/240", function()
  local w = tether.load("scripts/double_pendulum.lua", { shake = true })
  local e0, worst = energy(w), 0
  for _ = 1, 60 do
    w:step(240)
    worst = math.max(worst, math.abs(energy(w) - e0))
  end
  -- m·g·L of the whole drop: both unit masses falling the 2 m chain length.
  expect(worst / (2 * g * 2), "largest energy change / m g L"):lt(0.01)
  expect(w:stats().has_nan):is_false()
  print(string.format("      double pendulum, SHAKE: largest energy change %.3g of m g L", worst / (2 * g * 2)))
end)

test("the classic projection drains the double pendulum (the reason for SHAKE)", function()
  local w = tether.load("scripts/double_pendulum.lua", { shake = false })
  local e0 = energy(w)
  w:step(60 * 240)
  expect((e0 - energy(w)) / (2 * g * 2)):gt(0.3)
end)

-- Runs a cloth; the watchdog may stop a diverging one (w:step raises), which
-- leaves its state finite and says so in stats().diverged.
local function run_cloth(scene, n, iterations, shake)
  local w = tether.load(scene, { n = n, iterations = iterations, shake = shake })
  pcall(w.step, w, n == 128 and 120 or 300)
  return w:stats()
end

test("the safeguard keeps SHAKE never worse than the classic projection on the cloths, and counts its fallbacks", function()
  for _, scene in ipairs { "scripts/cloth.lua", "scripts/drop_cloth.lua" } do
    for _, n in ipairs { 16, 64, 128 } do
      for _, iterations in ipairs { 1, 2, 8 } do
        local what = string.format("%s n=%d iterations=%d", scene, n, iterations)
        local shake = run_cloth(scene, n, iterations, true)
        expect(shake.has_nan, what .. ": NaN"):is_false()
        if shake.diverged then
          expect(run_cloth(scene, n, iterations, false).diverged ~= nil, what .. ": SHAKE diverged where the classic did not"):is_true()
        end
        expect(shake.counters["stick.shake_fallbacks"], what .. ": fallbacks reported"):ge(0)
        if n >= 64 and iterations <= 2 then
          expect(shake.counters["stick.shake_fallbacks"], what .. ": under-converged, the safeguard acted"):gt(0)
        end
      end
    end
  end
end)
