-- Sticks are internal forces: each projection moves its two particles by
-- amounts in inverse proportion to their masses (m_a·Δx_a = −m_b·Δx_b), so in
-- zero gravity, with nothing held, total linear momentum Σ m·v stays put.
local cloth = require "cloth"

local function momentum(w)
  local px, py, pz = 0, 0, 0
  for i = 1, w:count() do
    local p = w:particle_at(i)
    local m = w:mass(p)
    local vx, vy, vz = w:vel(p)
    px, py, pz = px + m * vx, py + m * vy, pz + m * vz
  end
  return px, py, pz
end

-- Random velocities around a drift of (1, −0.5, 2) m/s, so the total is far
-- from 0 and a relative error means something.
local function shake(w)
  for i = 1, w:count() do
    local p = w:particle_at(i)
    w:set_vel(p, 1 + 4 * (math.random() - 0.5), -0.5 + 4 * (math.random() - 0.5), 2 + 4 * (math.random() - 0.5))
  end
end

-- Positions are floats: every write of a position (the integrator's, and
-- each stick projection's) rounds it by up to half an ulp, ~5e-7 m a few
-- metres from the origin, and v = (x − x_prev)/dt turns that into a random
-- walk of the velocities. Over 300 steps, 8 passes and several seeds the
-- relative change of Σ m·v measured 4e-6–1e-5 for the cloth and 2e-5–2e-4
-- for the chain (larger projections); 2e-3 is the bound. Holding one
-- particle still, which does take momentum out, changes it by ~0.5 (the
-- last test), so the bound still tells a conserving step from a leaking one.
local function relative_change(w)
  local p0 = { momentum(w) }
  local size = math.sqrt(p0[1] ^ 2 + p0[2] ^ 2 + p0[3] ^ 2)
  w:step(300)
  expect(w:stats().has_nan):is_false()
  local p1 = { momentum(w) }
  return math.sqrt((p1[1] - p0[1]) ^ 2 + (p1[2] - p0[2]) ^ 2 + (p1[3] - p0[3]) ^ 2) / size
end

local function check_conserved(w)
  expect(relative_change(w), "relative momentum change"):lt(2e-3)
  -- The sticks did their work: the random part of the motion is still
  -- held to the cloth's or chain's shape (measured RMS stretch 1e-3–2e-2).
  expect(w:stats().rms_stretch, "rms stretch"):lt(0.1)
end

test("a free cloth with random velocities keeps its total momentum in zero gravity", function()
  math.randomseed(7)
  local w = tether.world { gravity = { 0, 0, 0 } }
  cloth.grid(w, { nx = 16, shear = true, bend = true })
  shake(w)
  check_conserved(w)
end)

-- Unequal masses from 0.2 to 5 kg: only the mass-weighted projection keeps Σ m·v.
local function chain(w, first_mass)
  local previous
  for k = 0, 40 do
    local mass = 0.2 + 4.8 * math.random()
    local p = w:particle { pos = { 0.05 * k, 0, 0 }, mass = k == 0 and first_mass or mass }
    if previous then w:stick(previous, p) end
    previous = p
  end
end

test("a free chain of unequal masses keeps its total momentum in zero gravity", function()
  math.randomseed(11)
  local w = tether.world { gravity = { 0, 0, 0 } }
  chain(w, 1)
  shake(w)
  check_conserved(w)
end)

test("control: the same chain held at one end loses momentum to its holder", function()
  math.randomseed(11)
  local w = tether.world { gravity = { 0, 0, 0 } }
  chain(w, 0)
  shake(w)
  -- Measured 0.48: the holder stops the drift of the whole chain. 0.05 is
  -- 25× the conservation bound.
  expect(relative_change(w), "relative momentum change"):gt(0.05)
end)
