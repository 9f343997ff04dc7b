-- A chain held at both ends, settled by damping: its shape against the
-- catenary y = a·cosh((x − D/2)/a) − a·cosh(D/(2a)) with 2a·sinh(D/(2a)) = L.
local sweep = require "sweep"

local D, L, links = 1, 1.5, 40

-- Solve 2a·sinh(D/(2a)) = L for a by bisection (the left side falls with a).
local function catenary_a()
  local lo, hi = 1e-3, 100
  for _ = 1, 200 do
    local mid = (lo + hi) / 2
    if 2 * mid * math.sinh(D / (2 * mid)) > L then lo = mid else hi = mid end
  end
  return (lo + hi) / 2
end
local a = catenary_a()
local function sag(x) return a * math.cosh((x - D / 2) / a) - a * math.cosh(D / (2 * a)) end

return {
  name = "catenary",
  doc = string.format("chain of %d links, length %.1f m, ends %g m apart, at rest: RMS distance to the catenary", links, L, D),
  seconds = 20,
  sweep = {
    quick = sweep.join(sweep.product { solver = { "gauss_seidel" }, iterations = { 4, 32 } },
      sweep.product { integrator = { "xpbd" }, substeps = { 8 } }),
    full = sweep.join(
      sweep.product { solver = { "gauss_seidel", "coloured" }, iterations = { 1, 2, 4, 8, 16, 32 }, approx = { false, true } },
      sweep.product { integrator = { "xpbd" }, substeps = { 2, 4, 8, 16 }, approx = { false } }),
  },
  build = function(config)
    -- Damping settles the chain (xpbd spreads it over its substeps). It starts
    -- as a V of the right length, every stick at rest, both ends held.
    local w = tether.world { damping = 0.02 }
    local depth = math.sqrt((L / 2) ^ 2 - (D / 2) ^ 2)
    local particles = {}
    for k = 0, links do
      local s = k * L / links  -- arc length along the V
      local f = s <= L / 2 and s / (L / 2) or (L - s) / (L / 2)
      local x = s <= L / 2 and f * D / 2 or D - f * D / 2
      particles[k + 1] = w:particle { pos = { x, -f * depth, 0 }, mass = (k == 0 or k == links) and 0 or 1 }
      if k > 0 then w:stick(particles[k], particles[k + 1], { rest = L / links, approx = config.approx }) end
    end
    return w, { particles = particles }
  end,
  errors = function(w, s)
    local sum = 0
    for _, p in ipairs(s.particles) do
      local x, y = w:pos(p)
      sum = sum + (y - sag(x)) ^ 2
    end
    return { shape_rms_m = math.sqrt(sum / #s.particles) }
  end,
}
