-- rope.chain: a chain held at one end, released from horizontal, comes to
-- hang straight down under its pin.
local rope = require "rope"

local function settled_chain(iterations)
  -- Damping 0.02 removes 2 % of the velocity per step: after 1200 steps (20 s,
  -- ten swings of a 1 m pendulum) 0.98^1200 ≈ 3e-11 of it is left.
  local w = tether.world { iterations = iterations, damping = 0.02 }
  local r = rope.chain(w, { from = { 0, 2, 0 }, to = { 1, 2, 0 }, links = 20 })
  w:step(1200)
  return w, r
end

test("a chain pinned at one end hangs straight down, its length stretched a little", function()
  local w, r = settled_chain(20)
  expect(#r.particles):eq(21)
  expect(#r.sticks):eq(20)
  expect(w:stats().has_nan):is_false()
  local px, py, pz = w:pos(r.particles[1])
  expect(px):eq(0); expect(py):eq(2); expect(pz):eq(0)  -- the pin (mass 0) never moves
  -- Straight down: the swing has died out (at rest every link lies within
  -- float rounding, ~1e-6 m, of the vertical through the pin); 1e-4 m leaves
  -- room for the last 1e-11 of the swing.
  for k, p in ipairs(r.particles) do
    local x, _, z = w:pos(p)
    expect(x, "x of particle " .. k):near(px, 1e-4)
    expect(z, "z of particle " .. k):near(pz, 1e-4)
  end
  -- Bottom at pin − length, within 5 %: with 20 relaxation passes the chain
  -- settles 2.3 % long overall, its top links (which carry the whole weight)
  -- 4.3 % (RMS over links 2.6 %).
  local _, bottom = w:pos(r.particles[21])
  expect(bottom, "bottom y"):near(py - 1, 0.05)
  expect(bottom, "bottom y"):lt(py - 1)  -- sticks stretch, never shrink, under load
  expect(w:stats().rms_stretch, "rms stretch"):lt(0.05)
end)

test("more relaxation passes make the hanging chain stretch less", function()
  -- Each pass corrects a share of the stretch; 8 passes leave 6.3 % RMS, 50
  -- 1.0 % (0.9 % longer overall): the order must hold, and the stiff chain's
  -- bottom must be within 2 % of 1 m below the pin.
  local rms = {}
  for _, n in ipairs { 8, 50 } do
    local w, r = settled_chain(n)
    rms[n] = w:stats().rms_stretch
    if n == 50 then
      local _, bottom = w:pos(r.particles[21])
      expect(bottom, "bottom y at 50 passes"):near(1, 0.02)
    end
  end
  expect(rms[50]):lt(rms[8] / 3)
end)

test("pin_end holds both ends; links and mass are per the options", function()
  local w = tether.world {}
  local r = rope.chain(w, { from = { 0, 0, 0 }, to = { 2, 0, 0 }, links = 8, mass = 0.5, pin_end = true })
  expect(#r.particles):eq(9)
  expect(w:mass(r.particles[1])):eq(0)
  expect(w:mass(r.particles[9])):eq(0)
  expect(w:mass(r.particles[5])):eq(0.5)
  w:step(300)
  local x, y = w:pos(r.particles[9])
  expect(x):eq(2); expect(y):eq(0)
  local _, middle = w:pos(r.particles[5])
  expect(middle, "the middle sags"):lt(-0.1)
end)
