-- Two 1 m links released horizontal, 60 s: the largest energy change against
-- m·g·L of the whole drop. The classic projection drains it; SHAKE keeps it.
local sweep = require "sweep"

local g = 9.81

local function energy(w)
  local s = w:stats()
  return s.kinetic_energy + s.potential_energy
end

return {
  name = "double_pendulum",
  doc = "double pendulum from horizontal, 60 s: largest energy change / (m g L)",
  seconds = 60,
  sweep = {
    quick = sweep.product { dt = { 1 / 240 }, iterations = { 4, 16 }, shake = { false, true } },
    full = sweep.product { dt = { 1 / 60, 1 / 240, 1 / 960 }, iterations = { 1, 4, 16 }, shake = { false, true } },
  },
  build = function(config)
    local w = tether.load("scripts/double_pendulum.lua", { shake = config.shake })
    return w, { e0 = energy(w), worst = 0 }
  end,
  sample_every = 60,
  sample = function(w, s) s.worst = math.max(s.worst, math.abs(energy(w) - s.e0)) end,
  errors = function(w, s)
    if w:stats().has_nan then return { energy_change = math.huge } end
    return { energy_change = s.worst / (2 * g * 2) }
  end,
}
