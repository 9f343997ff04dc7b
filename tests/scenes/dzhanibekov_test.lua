-- The intermediate-axis flip of scripts/dzhanibekov.lua against the rigid
-- body it models: Euler's equations I·ω̇ = (I·ω) × ω, integrated here by RK4
-- with h = 5e-4 s (ω·h = 0.003) from the same ω in the same principal frame.
local body = require "body"
local mat3 = require "mat3"

local seconds = 30

-- Times at which f(t) changes sign, linearly interpolated between samples.
local function crossings(samples, dt)
  local times = {}
  for k = 2, #samples do
    local a, b = samples[k - 1], samples[k]
    if (a > 0) ~= (b > 0) then times[#times + 1] = (k - 2 + a / (a - b)) * dt end
  end
  return times
end

-- ω_y in the body frame changes sign exactly when the body's y axis crosses
-- the plane normal to L (L·ŷ_body = I_y ω_y): one flip.
local function reference_flips(I, omega)
  local function f(o)
    return { (I[2] - I[3]) * o[2] * o[3] / I[1], (I[3] - I[1]) * o[3] * o[1] / I[2], (I[1] - I[2]) * o[1] * o[2] / I[3] }
  end
  local h, o, samples = 5e-4, { omega[1], omega[2], omega[3] }, { omega[2] }
  for _ = 1, math.floor(seconds / h) do
    local k1 = f(o)
    local k2 = f(mat3.add(o, mat3.scale(h / 2, k1)))
    local k3 = f(mat3.add(o, mat3.scale(h / 2, k2)))
    local k4 = f(mat3.add(o, mat3.scale(h, k3)))
    o = mat3.add(o, mat3.scale(h / 6, mat3.add(mat3.add(k1, mat3.scale(2, k2)), mat3.add(mat3.scale(2, k3), k4))))
    samples[#samples + 1] = o[2]
  end
  return crossings(samples, h)
end

-- In the simulation: the body's y axis (its frame's second column) against
-- the direction of its angular momentum.
local function simulated_flips(w, b)
  local L = body.momentum(w, b).angular
  local along = mat3.scale(1 / mat3.norm(L), L)
  local dt = 1 / 60
  local samples, lowest, highest = {}, math.huge, -math.huge
  for step = 0, math.floor(seconds / dt) do
    if step > 0 then w:step() end
    local R = body.frame(w, b).rotation
    local s = mat3.dot({ R[1][2], R[2][2], R[3][2] }, along)
    samples[#samples + 1] = s
    lowest, highest = math.min(lowest, s), math.max(highest, s)
  end
  return crossings(samples, dt), lowest, highest
end

-- Measured at the defaults (4 iterations, dt = 1/60, nudge 0.05): reference
-- half-period 5.205 s, simulated 5.157–5.246 s (within 1%), first flip
-- 3.211 s against 3.208 s.
test("a body spun about its middle axis flips with the period of Euler's equations, within 5%", function()
  local w, scene = tether.load("scripts/dzhanibekov.lua")
  local reference = reference_flips(scene.moments, scene.omega)
  local flips, lowest, highest = simulated_flips(w, scene.body)
  -- It really turns over: the spin axis goes from along L to against it.
  expect(highest, "largest ŷ·L̂"):gt(0.95)
  expect(lowest, "smallest ŷ·L̂"):lt(-0.95)
  expect(#reference, "reference flips in 30 s"):ge(5)
  expect(#flips, "simulated flips in 30 s"):ge(#reference - 1)
  local period = reference[2] - reference[1]
  for k = 2, #flips do
    expect(flips[k] - flips[k - 1], "simulated half-period " .. (k - 1)):near(period, 0.05 * period)
  end
  expect(flips[1], "first flip, s"):near(reference[1], 0.05 * reference[1])
  expect(w:stats().max_stretch, "worst relative edge error"):lt(1e-3)
end)

test("spun about its smallest or largest axis it does not flip", function()
  for _, axis in ipairs { 1, 3 } do
    local w, scene = tether.load("scripts/dzhanibekov.lua")
    local omega = { 0.3, 0.3, 0.3 }
    omega[axis] = 2 * math.pi
    body.set_motion(w, scene.body, { spin = omega })
    local L = body.momentum(w, scene.body).angular
    local along, lowest = mat3.scale(1 / mat3.norm(L), L), math.huge
    for _ = 1, 1200 do
      w:step()
      local R = body.frame(w, scene.body).rotation
      lowest = math.min(lowest, mat3.dot({ R[1][axis], R[2][axis], R[3][axis] }, along))
    end
    -- A stable spin only wobbles: measured 0.993 (x) and 0.998 (z).
    expect(lowest, "smallest axis·L̂ spun about axis " .. axis):gt(0.9)
  end
end)
