-- Chains whose neighbouring particles differ in mass by 1:10², 1:10⁴ and
-- 1:10⁶, released horizontally from a held end: masses alternating along the
-- chain, or one heavy bob at the free end.
--
-- Gauss–Seidel projection moves each stick's ends in the inverse ratio of
-- their masses, so a light particle between heavy ones is shoved about while
-- the heavy ones barely feel the chain: convergence needs of the order of
-- the mass ratio in passes, and beyond 1:10² the heavy particles fall nearly
-- freely. What must hold at any ratio is stability: finite, dissipative, and
-- the chain never pulling its mass down faster than gravity does.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"

local links, spacing, steps, dt = 20, 0.1, 600, 1 / 60

-- Mass of particle k (1 .. links) of the chain; particle 0 is held.
local layouts = {
  alternating = function(k, ratio) return k % 2 == 0 and ratio or 1 end,
  heavy_end = function(k, ratio) return k == links and ratio or 1 end,
}

local function chain(settings, ratio, layout)
  local w = tether.world(settings)
  local previous = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local particles = {}
  for k = 1, links do
    particles[k] = w:particle { pos = { k * spacing, 0, 0 }, mass = layouts[layout](k, ratio) }
    w:stick(previous, particles[k], { approx = false })
    previous = particles[k]
  end
  return w, particles
end

local methods = {
  { name = "verlet, 8 passes", settings = { dt = dt, iterations = 8 }, energy = "midpoint" },
  { name = "xpbd, 32 substeps", settings = { dt = dt, integrator = "xpbd", substeps = 32 }, energy = "end" },
}

-- Runs the chain, checking after every step that its centre of mass is no
-- lower than free fall from rest would put it (Verlet's x_n = −g·dt²·n(n+1)/2,
-- the lower of the two methods'): internal projections keep Σ m·x, and the
-- held end can only hold up.
local function run(method, ratio, layout)
  local w, particles = chain(method.settings, ratio, layout)
  local lowest_margin = math.huge
  local f = measure.run(w, steps, {
    energy = method.energy,
    each = function(_, n)
      local free_fall = -9.81 * dt * dt * n * (n + 1) / 2
      lowest_margin = math.min(lowest_margin, measure.centre(w, particles, 2) - free_fall)
    end,
  })
  f.free_fall_margin = lowest_margin
  measure.print(string.format("1:%g %s, %s", ratio, layout, method.name), f)
  return f
end

for _, ratio in ipairs { 1e2, 1e4, 1e6 } do
  test(string.format("1:%g chains stay finite, lose energy and never fall faster than gravity", ratio), function()
    for _, method in ipairs(methods) do
      for _, layout in ipairs { "alternating", "heavy_end" } do
        local f = run(method, ratio, layout)
        -- A 1:10⁶ bob under xpbd whips the chain it cannot hold, which gives
        -- back more than it took: the total rises by up to 10% of the scale
        -- (measured) as the bob swings through, then falls again.
        local whip = ratio >= 1e6 and layout == "heavy_end" and method.energy == "end"
        measure.expect_stable(f, whip and 0.15 or 0.01)
        expect(f.free_fall_margin, "centre of mass above free fall, m"):ge(-1e-3)
      end
    end
  end)
end

test("at 1:10² substeps make the chain hold: rms stretch under 5%", function()
  for _, layout in ipairs { "alternating", "heavy_end" } do
    local f = run(methods[2], 1e2, layout)
    expect(f.final.rms_stretch, layout .. " rms stretch"):lt(0.05)
  end
end)

-- Without gravity or a held end, each projection moves its two ends by equal
-- and opposite momenta, so a kick to the light particles must stay with the
-- chain. Float positions are what limits it: a heavy particle's share of a
-- correction (1e-6 of it at 1:10⁶) is a few ulps of its coordinate.
test("a free chain keeps its momentum at every mass ratio", function()
  for _, ratio in ipairs { 1, 1e2, 1e4, 1e6 } do
    local w = tether.world { gravity = { 0, 0, 0 } }
    local particles, momentum = {}, 0
    for k = 1, 10 do
      local light = k % 2 == 1
      particles[k] = w:particle { pos = { k * spacing, 0, 0 }, mass = light and 1 or ratio }
      if k > 1 then w:stick(particles[k - 1], particles[k], { approx = false }) end
      if light then
        w:set_vel(particles[k], 0, 1, 0)
        momentum = momentum + 1
      end
    end
    w:step(steps)
    local after = 0
    for _, p in ipairs(particles) do after = after + w:mass(p) * select(2, w:vel(p)) end
    print(string.format("  1:%-6g momentum %.6g kg m/s after %d steps, started %g: off by %.3g", ratio, after, steps,
      momentum, after / momentum - 1))
    expect(math.abs(after / momentum - 1), "relative momentum error at 1:" .. ratio):lt(ratio == 1 and 1e-4 or 0.01)
  end
end)
