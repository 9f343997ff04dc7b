-- A free tetra-body spinning in zero gravity: its edge lengths should hold
-- and its angular momentum about the centre of mass be kept.
local sweep = require "sweep"
local body = require "body"

local omega = { 1.3, 4.1, -0.7 }  -- rad/s

local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end

-- Σ m (x − c) × v, with c the centre of mass (in double, from float state).
local function angular_momentum(w, particles)
  local c, m_sum = { 0, 0, 0 }, 0
  for _, p in ipairs(particles) do
    local m, x, y, z = w:mass(p), w:pos(p)
    c[1], c[2], c[3], m_sum = c[1] + m * x, c[2] + m * y, c[3] + m * z, m_sum + m
  end
  for k = 1, 3 do c[k] = c[k] / m_sum end
  local l = { 0, 0, 0 }
  for _, p in ipairs(particles) do
    local m, x, y, z = w:mass(p), w:pos(p)
    local r = cross({ x - c[1], y - c[2], z - c[3] }, { w:vel(p) })
    for k = 1, 3 do l[k] = l[k] + m * r[k] end
  end
  return l
end

return {
  name = "tetra_spin",
  doc = "free tetra-body spinning in zero gravity for 10 s: angular-momentum drift and edge-length error",
  seconds = 10,
  sweep = {
    quick = sweep.product { iterations = { 1, 4 }, approx = { false, true }, dt = { 1 / 60 } },
    full = sweep.product { iterations = { 1, 2, 4, 8 }, approx = { false, true }, dt = { 1 / 60, 1 / 240 } },
  },
  build = function(config)
    local w = tether.world { gravity = { 0, 0, 0 } }
    local b = body.tetra(w, { size = 0.5, masses = { 1, 2, 3, 4 }, iterations = config.iterations, approx = config.approx })
    for _, p in ipairs(b.particles) do
      local x, y, z = w:pos(p)
      local v = cross(omega, { x, y, z })
      w:set_vel(p, v[1], v[2], v[3])
    end
    -- The first step's projection removes the radial error of v = ω × r
    -- taken over one step; measure from there.
    w:step(1)
    return w, { particles = b.particles, l0 = angular_momentum(w, b.particles) }
  end,
  errors = function(w, s)
    local l = angular_momentum(w, s.particles)
    local d, n = 0, 0
    for k = 1, 3 do d, n = d + (l[k] - s.l0[k]) ^ 2, n + s.l0[k] ^ 2 end
    return { momentum_drift = math.sqrt(d / n), max_stretch = w:stats().max_stretch }
  end,
}
