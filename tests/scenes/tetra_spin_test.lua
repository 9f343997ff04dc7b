-- A free tetra-body spinning in zero gravity (scripts/tetra.lua: unequal
-- masses, tumbling about no principal axis, 6.9 rad/s) keeps its shape and
-- its momenta over 10 s at dt = 1/60 with 4 iterations when its sticks
-- project along the start-of-step direction (shake); the seed's projection,
-- exact or with the square-root approximation, keeps the shape but not the
-- spin. Momenta are computed in doubles from float positions.
local body = require "body"
local mat3 = require "mat3"

-- Runs the scene 600 steps and returns the worst, over every step, of the
-- relative stick error, |ΔL|/|L₀| and |ΔP|/Σ m|v|.
local function run(args)
  local w, scene = tether.load("scripts/tetra.lua", args)
  local b = scene.body
  local m0 = body.momentum(w, b)
  -- The body's momentum scale: what rounding acts on. Its drift |P| is only
  -- 0.14 kg·m/s (it must stay near the origin, where floats are finest), and
  -- float32 positions round every step by ~3e-8 m: that alone walks Σ m·v by
  -- ~1e-3 of |P| in 10 s (measured 1.2–1.4e-3), whatever the projection.
  local scale = 0
  for _, p in ipairs(b.particles) do scale = scale + w:mass(p) * mat3.norm({ w:vel(p) }) end
  local stretch, dl, dp = 0, 0, 0
  for _ = 1, 600 do
    w:step()
    local m = body.momentum(w, b)
    stretch = math.max(stretch, w:stats().max_stretch)
    dl = math.max(dl, mat3.norm(mat3.sub(m.angular, m0.angular)) / mat3.norm(m0.angular))
    dp = math.max(dp, mat3.norm(mat3.sub(m.linear, m0.linear)) / scale)
  end
  expect(w:stats().has_nan):is_false()
  return stretch, dl, dp, w:stats().counters["stick.shake_fallbacks"]
end

-- Measured: stretch 1.1e-4, |ΔL|/|L| 8.9e-6, |ΔP|/Σm|v| 1.2e-5; no fallbacks.
test("spinning tetra-body with shake, 4 iterations: edges within 1e-3, momenta within 1e-4 for 10 s", function()
  local stretch, dl, dp, fallbacks = run {}
  expect(stretch, "worst relative edge error"):lt(1e-3)
  expect(dl, "angular momentum drift |ΔL|/|L|"):lt(1e-4)
  expect(dp, "linear momentum drift |ΔP|/Σm|v|"):lt(1e-4)
  expect(fallbacks, "shake fallbacks"):eq(0)
end)

-- SHAKE solves |δ + g·d| = r by Newton steps, with no square root to
-- approximate: the approximation changes nothing, to the bit.
test("with shake the square-root approximation changes nothing", function()
  local exact, approx = tether.load("scripts/tetra.lua", { approx = false }), tether.load("scripts/tetra.lua", { approx = true })
  exact:step(600)
  approx:step(600)
  expect(approx:state_hash()):eq(exact:state_hash())
end)

-- Why bodies use shake: the seed's projection along the current direction
-- turns every correction ahead of the stick's start line and brakes the spin.
-- Measured, exact / approx: |ΔL|/|L| 0.733 / 0.733 after 10 s, stretch
-- 9.9e-5 / 9.7e-5, |ΔP|/Σm|v| 1.4e-5 / 8.6e-6 — shape and linear momentum as well
-- kept as with shake.
for _, approx in ipairs { false, true } do
  test(string.format("the seed's projection (approx=%s) keeps shape and linear momentum, loses the angular",
    tostring(approx)), function()
    local stretch, dl, dp = run { shake = false, approx = approx }
    expect(stretch, "worst relative edge error"):lt(1e-3)
    expect(dp, "linear momentum drift |ΔP|/Σm|v|"):lt(1e-4)
    expect(dl, "angular momentum drift |ΔL|/|L|"):gt(0.3)
  end)
end

test("its frame turns with it: the built shape mapped by the frame lands on the particles", function()
  local w, scene = tether.load("scripts/tetra.lua")
  local b = scene.body
  w:step(300)
  local f = body.frame(w, b)
  expect(f.inverted, "inverted"):is_false()
  expect(mat3.size(mat3.plus(mat3.mul(mat3.transpose(f.rotation), f.rotation), mat3.times(-1, mat3.identity()))),
    "|RᵀR − I|"):lt(1e-12)
  expect(mat3.det(f.rotation), "det R"):near(1, 1e-12)
  -- 300 steps at 6.9 rad/s: it has turned far from where it started.
  expect(mat3.size(mat3.plus(f.rotation, mat3.times(-1, mat3.identity()))), "|R − I|"):gt(0.5)
  local worst = 0
  for k, p in ipairs(b.particles) do
    worst = math.max(worst, mat3.norm(mat3.sub(body.to_world(f, b.rest[k]), { w:pos(p) })))
  end
  expect(worst, "worst particle off its frame's place, m"):lt(1e-3)
  expect(mat3.norm(mat3.sub(f.center, body.momentum(w, b).center)), "frame centre vs centre of mass"):lt(1e-12)
end)
