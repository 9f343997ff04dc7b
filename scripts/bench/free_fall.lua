-- A particle thrown under gravity: Verlet is exact for constant
-- acceleration, so the error is float rounding only, at any dt, once the
-- start is right: x* = x0 − v0·dt + ½·g·dt² (x* = x0 − v0·dt would be off by
-- half a step of gravity for the whole flight). xpbd takes x − x* between
-- steps as the velocity now times dt (so that a particle at rest has x = x*
-- under any load), so its start is x* = x0 − v0·dt, and within the step its
-- substeps are off by half a substep of gravity: ½·g·h·t, plus rounding.
local sweep = require "sweep"

local g, v0 = -9.81, { 3, 12, -1 }

return {
  name = "free_fall",
  doc = "thrown particle against x0 + v0 t + g t^2 / 2",
  seconds = 2,
  sweep = {
    quick = sweep.product { integrator = { "verlet", "xpbd" }, dt = { 1 / 60, 1 / 240 } },
    full = sweep.product { integrator = { "verlet", "xpbd" }, dt = { 1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 960 } },
  },
  build = function(config)
    local w = tether.world { gravity = { 0, g, 0 } }
    local dt = config.dt
    local p = w:particle { pos = { 0, 0, 0 } }
    local lag = config.integrator == "xpbd" and 0 or 0.5 * g * dt
    w:set_vel(p, v0[1], v0[2] - lag, v0[3])  -- x* = x0 − v0·dt + ½·g·dt² for Verlet
    return w, { p = p, worst = 0, dt = dt }
  end,
  sample_every = 1,
  sample = function(w, s, t)
    local x, y, z = w:pos(s.p)
    local ex, ey, ez = v0[1] * t, v0[2] * t + 0.5 * g * t * t, v0[3] * t
    s.worst = math.max(s.worst, math.sqrt((x - ex) ^ 2 + (y - ey) ^ 2 + (z - ez) ^ 2))
  end,
  errors = function(_, s) return { position_m = s.worst } end,
}
