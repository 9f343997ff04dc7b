-- A 1 m pendulum released at 90°: its period against the exact one,
-- T = 4·sqrt(L/g)·K(sin 45°) = 2.36784 s, and its energy drift against m·g·L.
local sweep = require "sweep"

local L, g = 1, 9.81

-- K(k) = π / (2·AGM(1, sqrt(1 − k²))): the complete elliptic integral.
local function elliptic_k(k)
  local a, b = 1, math.sqrt(1 - k * k)
  for _ = 1, 30 do a, b = (a + b) / 2, math.sqrt(a * b) end
  return math.pi / (2 * a)
end
local exact_period = 4 * math.sqrt(L / g) * elliptic_k(math.sin(math.pi / 4))

return {
  name = "pendulum",
  doc = string.format("1 m pendulum from 90 deg: period against the exact %.5f s, energy drift", exact_period),
  seconds = 12,
  sweep = {
    quick = sweep.join(sweep.product { integrator = { "verlet" }, dt = { 1 / 60, 1 / 240 }, shake = { false, true } },
      sweep.product { integrator = { "xpbd" }, substeps = { 4, 16 }, dt = { 1 / 60 }, shake = { false } }),
    full = sweep.join(
      sweep.product { integrator = { "verlet" }, dt = { 1 / 60, 1 / 240, 1 / 960, 1 / 3840 }, approx = { false, true },
        shake = { false } },
      sweep.product { integrator = { "verlet" }, dt = { 1 / 60, 1 / 240, 1 / 960 }, shake = { true } },
      sweep.product { integrator = { "xpbd" }, substeps = { 1, 2, 4, 8, 16 }, dt = { 1 / 60 }, shake = { false, true } }),
  },
  build = function(config)
    local w = tether.world { gravity = { 0, -g, 0 }, iterations = 1 }
    local pivot = w:particle { pos = { 0, 0, 0 }, mass = 0 }
    local bob = w:particle { pos = { L, 0, 0 }, mass = 1 }
    w:stick(pivot, bob, { approx = config.approx == true, shake = config.shake == true })
    local s = w:stats()
    return w, { bob = bob, last_x = L, last_t = 0, crossings = {}, energy0 = s.kinetic_energy + s.potential_energy }
  end,
  sample_every = 1,
  sample = function(w, s, t)
    local x = w:pos(s.bob)
    -- x crosses 0 twice a period; interpolate the time of each crossing.
    if (x < 0) ~= (s.last_x < 0) then
      s.crossings[#s.crossings + 1] = s.last_t + (t - s.last_t) * s.last_x / (s.last_x - x)
    end
    s.last_x, s.last_t = x, t
  end,
  errors = function(w, s)
    local c = s.crossings
    local st = w:stats()
    local drift = math.abs(st.kinetic_energy + st.potential_energy - s.energy0) / (1 * g * L)
    if #c < 3 then return { period_rel = math.huge, energy_drift = drift } end
    local period = 2 * (c[#c] - c[1]) / (#c - 1)
    return { period_rel = math.abs(period - exact_period) / exact_period, energy_drift = drift }
  end,
}
