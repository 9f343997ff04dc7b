-- The spring example plugin does what a spring does: Hooke's law at rest,
-- the period of a mass on a spring, and a stick's rigidity at compliance 0.
-- Run from this folder: `ctest` in a build of it, or
--   TETHER_PLUGIN_PATH=build/lib/tether/plugins tether test tests
local g = 9.81

-- The bottom mass's height after `steps` steps of scenes/spring.lua.
local function settle(args, steps)
  local w = tether.load("scenes/spring.lua", args)
  w:step(steps)
  expect(w:stats().has_nan):is_false()
  return w, select(2, w:pos(w:particle_at(w:count())))
end

test("a mass on a spring settles at Hooke's extension m*g/k, for any load and stiffness", function()
  -- Damping 0.02 leaves 0.98^1500 ≈ 7e-14 of the bounce. XPBD balances
  -- C = α·(force) exactly at rest, so what is left is float rounding: a
  -- position rounds by ~1e-7 m, and the rest height moves by that times
  -- 1 + α/(dt²·w) (10 to 73 here), since only that share of a shift is
  -- pulled back. Measured up to 4.7e-6 m; 1e-4 of the extension is the bound.
  for _, case in ipairs { { mass = 1, k = 100 }, { mass = 2, k = 100 }, { mass = 1, k = 400 }, { mass = 0.5, k = 25 } } do
    local _, y = settle({ mass = case.mass, k = case.k, damping = 0.02 }, 1500)
    local label = string.format("extension at m = %g kg, k = %g N/m", case.mass, case.k)
    local extension = case.mass * g / case.k
    expect(-1 - y, label):near(extension, 1e-4 * extension)
  end
end)

test("in a chain each spring carries the weight below it", function()
  -- Three 1 kg masses on three springs of 300 N/m: the springs stretch by
  -- 3, 2 and 1 times m*g/k, so the bottom sits 6*m*g/k below the unstretched 1 m.
  local w = settle({ links = 3, k = 300, damping = 0.02, iterations = 20 }, 1500)
  local step = g / 300
  local expected = { -1 / 3 - 3 * step, -2 / 3 - 5 * step, -1 - 6 * step }
  for i = 1, 3 do
    local _, y = w:pos(w:particle_at(i + 1))
    expect(y, "height of mass " .. i):near(expected[i], 1e-5)
  end
end)

-- Upward crossings of the rest height, linearly interpolated, in seconds.
local function crossings(w, rest_y, dt, steps)
  local bob, times, previous = w:particle_at(w:count()), {}, nil
  for n = 1, steps do
    w:step()
    local _, y = w:pos(bob)
    local d = y - rest_y
    if previous and previous < 0 and d >= 0 then times[#times + 1] = (n - 1 + previous / (previous - d)) * dt end
    previous = d
  end
  return times
end

test("undamped, a mass on a spring oscillates with period 2*pi*sqrt(m/k)", function()
  -- XPBD's step is implicit: its discrete period is 2*pi*dt/atan(omega*dt),
  -- 0.058 % (0.00036 s) longer than 2*pi*sqrt(m/k) at dt = 1/240 (0.9 % at
  -- 1/60). Measured: within 1e-6 s of the discrete period; 5e-5 s allows
  -- for float rounding of the positions, and still tells the two apart.
  local m, k, dt = 1, 100, 1 / 240
  local w = tether.load("scenes/spring.lua", { mass = m, k = k, dt = dt, drop = m * g / k + 0.05 })
  local times = crossings(w, -1 - m * g / k, dt, 820)
  expect(#times, "upward crossings in 3.4 s"):ge(5)
  local period = (times[#times] - times[1]) / (#times - 1)
  local omega = math.sqrt(k / m)
  expect(period, "period"):near(2 * math.pi * dt / math.atan(omega * dt), 5e-5)
  expect(period, "period"):near(2 * math.pi / omega, 1e-3)
end)

test("at dt = 1/60 the implicit step damps the swing by 1/sqrt(1 + (omega*dt)^2) a step", function()
  -- From rest at `amplitude` off equilibrium the swing is exactly
  -- amplitude * r^(n/2) * cos(n*theta), r = 1/(1 + (omega*dt)^2),
  -- theta = atan(omega*dt): XPBD's numerical damping, 1.4 % a step here.
  local m, k, dt, amplitude = 1, 100, 1 / 60, 0.05
  local rest_y = -1 - m * g / k
  local w = tether.load("scenes/spring.lua", { mass = m, k = k, dt = dt, drop = m * g / k + amplitude })
  local bob, r = w:particle_at(2), 1 / (1 + (math.sqrt(k / m) * dt) ^ 2)
  w:step(180)
  -- Over 20 steps, more than half a period (19 steps), some step has
  -- |cos(n*theta)| >= cos(theta/2) = 0.9966.
  local peak = 0
  for n = 181, 200 do
    w:step()
    local _, y = w:pos(bob)
    peak = math.max(peak, math.abs(y - rest_y) / (amplitude * r ^ (n / 2)))
  end
  expect(peak, "peak swing / predicted envelope"):near(0.9983, 0.0018)
end)

test("compliance 0 holds the rest length like a stick", function()
  local _, y = settle({ k = math.huge }, 600)
  expect(y, "bottom height"):near(-1, 1e-6)
end)

test("a spring refuses bad input with the reason", function()
  local w = tether.world {}
  local p = w:particle { pos = { 0, 0, 0 } }
  local q = w:particle { pos = { 1, 0, 0 } }
  expect_error(function() w:add("spring", { a = p, b = p }) end, "spring: a and b are the same particle")
  expect_error(function() w:add("spring", { a = p, b = q, compliance = -1 }) end,
    "parameter 'compliance' = -1: must be in [0, 1e+30]")
  expect_error(function() w:add("spring", { a = p }) end, "missing parameter 'b'")
  -- Left out, rest is the distance when the spring is added: nothing moves.
  w:add("spring", { a = p, b = q })
  w:step(10)
  local x = w:pos(q)
  expect(x, "x of the second particle after 10 steps"):near(1, 1e-6)
end)
