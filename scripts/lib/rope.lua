-- rope: a chain of particles joined by sticks, laid out straight from one
-- point to another; its ends can be held still (mass 0).
--
--   local rope = require "rope"
--   local r = rope.chain(w, { from = { 0, 2, 0 }, to = { 1, 2, 0 }, links = 20 })
--   -- r.particles[1] is held at `from`; r.particles[#r.particles] is the free end
local options = require "options"
local sticks = require "sticks"

local rope = {}

-- rope.chain(w, opts):
--   from, to    {x, y, z} of the first and the last particle (required)
--   links       number of sticks (whole, >= 1); links + 1 particles          10
--   mass        mass of each movable particle, kg (> 0)                      1
--   approx      square-root approximation (as everywhere in the library)     true
--   pin_start   hold the first particle still                                true
--   pin_end     hold the last particle still                                 false
--   group       a w:group{...} for the sticks' pass count                    none
-- Returns { particles = list from `from` to `to`, sticks = list (stick
-- records, see sticks.lua) }.
local spec = {
  from = options.vec3 { required = true },
  to = options.vec3 { required = true },
  links = options.whole { min = 1, default = 10 },
  mass = options.number { above = 0, default = 1 },
  approx = options.boolean { default = true },
  pin_start = options.boolean { default = true },
  pin_end = options.boolean { default = false },
  group = options.group {},
}

function rope.chain(w, opts)
  options.world("rope.chain", w)
  local o = options.check("rope.chain", spec, opts)
  local a, b, n = o.from, o.to, o.links
  if a[1] == b[1] and a[2] == b[2] and a[3] == b[3] then
    error(string.format("rope.chain: options 'from' and 'to' are the same point %s", options.show(a)), 2)
  end
  local particles, list, so = {}, {}, sticks.options(o)
  for k = 0, n do
    local t = k / n
    local fixed = (k == 0 and o.pin_start) or (k == n and o.pin_end)
    particles[k + 1] = w:particle {
      pos = { a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]), a[3] + t * (b[3] - a[3]) },
      mass = fixed and 0 or o.mass,
    }
    if k > 0 then sticks.add(w, list, particles[k], particles[k + 1], so) end
  end
  return { particles = particles, sticks = list }
end

return rope
