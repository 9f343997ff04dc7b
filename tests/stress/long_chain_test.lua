-- Chains of 1,000 and 10,000 links (1 cm each, 10 m and 100 m long),
-- released horizontally from a held end.
--
-- Gauss–Seidel carries a correction along a chain one link per pass, so at 8
-- passes (or 8 substeps) a long chain does not converge: it stretches while
-- it falls and swings, and its stretch follows the swing rather than
-- settling (the figures printed). What must hold at any length: every state
-- finite, the watchdog quiet, energy only lost, and the chain never pulling
-- its mass down faster than gravity.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"
local rope = require "rope"

local dt, steps = 1 / 60, 300

local methods = {
  { name = "verlet, 8 passes", settings = { dt = dt, iterations = 8 }, energy = "midpoint" },
  { name = "xpbd, 8 substeps", settings = { dt = dt, integrator = "xpbd", substeps = 8 }, energy = "end" },
}

for _, links in ipairs { 1000, 10000 } do
  test(string.format("a chain of %d links stays finite and dissipative", links), function()
    for _, method in ipairs(methods) do
      local w = tether.world(method.settings)
      local r = rope.chain(w, { from = { 0, 0, 0 }, to = { links / 100, 0, 0 }, links = links, approx = false })
      local lowest_margin = math.huge
      local f = measure.run(w, steps, {
        energy = method.energy,
        each = function(_, n)
          if n % 30 ~= 0 then return end  -- the centre of mass is 10,000 calls: every half second
          local free_fall = -9.81 * dt * dt * n * (n + 1) / 2
          lowest_margin = math.min(lowest_margin, measure.centre(w, r.particles, 2) - free_fall)
        end,
      })
      measure.print(string.format("%d links, %s", links, method.name), f)
      -- XPBD's energy estimate is off by its last substep's m·g·v·dt/16.
      measure.expect_stable(f, 0.01)
      expect(lowest_margin, "centre of mass above free fall, m"):ge(-1e-3)
    end
  end)
end
