-- measure: the figures of a stress case, taken after every step — where the
-- watchdog stopped it (if it did), whether any state was not finite, how far
-- the total energy rose above its start, and the constraint error — and the
-- checks every case shares.
--
--   package.path = "tests/stress/?.lua;" .. package.path
--   local measure = require "measure"
--   local f = measure.run(w, 600)
--   measure.print("chain 1:1e4", f)
--   measure.expect_stable(f, 0.01)   -- finite, not stopped, energy rise <= 1% of the scale
local measure = {}

-- The scene's energy scale as the watchdog takes it: the kinetic energy it
-- starts with, plus what gravity could give its whole mass across its size
-- (at least a metre), plus that mass crossing its size in a second. Energy
-- rises are stated as fractions of it.
function measure.scale(w, gravity)
  local g = gravity or 9.81
  local lo, hi, mass = { math.huge, math.huge, math.huge }, { -math.huge, -math.huge, -math.huge }, 0
  for i = 1, w:count() do
    local p = w:particle_at(i)
    local x = { w:pos(p) }
    for k = 1, 3 do
      lo[k], hi[k] = math.min(lo[k], x[k]), math.max(hi[k], x[k])
    end
    mass = mass + w:mass(p)
  end
  local reach = math.max(1, math.sqrt((hi[1] - lo[1]) ^ 2 + (hi[2] - lo[2]) ^ 2 + (hi[3] - lo[3]) ^ 2))
  return w:stats().kinetic_energy + mass * g * reach + 0.5 * mass * reach * reach, mass
end

local function finite(v) return v == v and v ~= math.huge and v ~= -math.huge end

-- Runs up to `steps` steps. Total energy is kinetic plus potential at the
-- time the velocity estimate (x − x*)/dt refers to: half a step back under
-- position Verlet (so the potential energy is the mean of this step's and
-- the last), the last substep's end under xpbd (opts.energy = "end"). Taken
-- this way, free fall keeps its energy exactly, and a rise is the method's.
--   opts.energy   "midpoint" (default) or "end"
--   opts.gravity  |g| for the scale (default 9.81)
--   opts.each     function(w, step) called after every step, for a case's own checks
--   opts.from     a scene that starts with its constraints violated gets
--                 their correction as velocity in its first steps (position
--                 Verlet cannot tell it from motion): for that many steps the
--                 energy may rise, and the peak is reported as `injected`;
--                 after them it may not exceed the higher of its start and
--                 its level then (a swinging cloth's energy dips while its
--                 sticks are stretched and comes back: that is no rise)
-- Returns { steps, stopped = watchdog message or nil, finite, start, scale,
-- rise = (max E after `from` − ceiling) / scale, injected = (max E up to
-- `from` − start) / scale, max_stretch (over all steps), final = w:stats() }.
function measure.run(w, steps, opts)
  opts = opts or {}
  local from = opts.from or 0
  local f = { finite = true, max_stretch = 0 }
  f.scale = measure.scale(w, opts.gravity)
  local s = w:stats()
  f.start = s.kinetic_energy + s.potential_energy
  local ceiling, transient_peak, highest = f.start, f.start, -math.huge
  local previous_potential = s.potential_energy
  for k = 1, steps do
    local ok, message = pcall(w.step, w)
    if not ok then
      f.stopped = message
      break
    end
    s = w:stats()
    local potential = opts.energy == "end" and s.potential_energy or (s.potential_energy + previous_potential) / 2
    previous_potential = s.potential_energy
    local energy = s.kinetic_energy + potential
    f.finite = f.finite and not s.has_nan and finite(energy) and finite(s.max_stretch)
    if k <= from then
      transient_peak = math.max(transient_peak, energy)
      if k == from then ceiling = math.max(ceiling, energy) end
    else
      highest = math.max(highest, energy)
    end
    f.max_stretch = math.max(f.max_stretch, s.max_stretch)
    if opts.each then opts.each(w, k) end
  end
  f.final = w:stats()
  f.steps = f.final.steps
  f.rise = math.max(0, highest - ceiling) / f.scale
  f.injected = (transient_peak - f.start) / f.scale
  return f
end

-- One line of figures: what the suite's output shows for each case.
function measure.print(name, f)
  print(string.format("  %-44s %5d steps  energy rise %9.3g of %9.3g J%s  stretch max %9.3g, final rms %9.3g max %9.3g%s%s",
    name, f.steps, f.rise, f.scale, f.injected > 0 and string.format(" (after %.3g injected)", f.injected) or "",
    f.max_stretch, f.final.rms_stretch, f.final.max_stretch,
    f.finite and "" or "  NOT FINITE", f.stopped and ("  STOPPED: " .. f.stopped) or ""))
end

-- What every stable case promises: every state finite, the watchdog quiet,
-- and the total energy never above its start by more than `margin` of the scale.
function measure.expect_stable(f, margin)
  expect(f.finite, "every state finite"):is_true()
  expect(f.stopped, "the watchdog did not stop it"):eq(nil)
  expect(f.rise, "energy rise above the start, fraction of the scale"):le(margin)
end

-- The centre of mass of particles (a list) along axis k (1..3).
function measure.centre(w, particles, k)
  local sum, mass = 0, 0
  for _, p in ipairs(particles) do
    local m = w:mass(p)
    sum, mass = sum + m * select(k, w:pos(p)), mass + m
  end
  return sum / mass
end

return measure
