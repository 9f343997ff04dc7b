-- body: rigid bodies made of particles and sticks (the paper's tetra-bodies).
--
--   local body = require "body"
--   local b = body.tetra(w, { center = {0, 1, 0}, size = 0.5, mass = 4 })
--   -- b.particles = {p1, p2, p3, p4}, b.sticks = six stick records, b.group
--
-- A tetra-body is four particles joined by all six sticks, relaxed in a group
-- of its own with `iterations` passes (3–4 per the paper), so a scene's cloth
-- can keep 1 pass while its bodies keep their shape. Giving `points` places
-- the four particles anywhere (not coplanar), and `masses` sets each one:
-- both shape the body's inertia tensor.
local options = require "options"
local sticks = require "sticks"

local body = {}

-- A regular tetrahedron with unit edge length, centred at the origin.
local s = 1 / math.sqrt(8)
local regular = { { s, s, s }, { s, -s, -s }, { -s, s, -s }, { -s, -s, s } }

local tetra_spec = {
  center = options.vec3 { default = { 0, 0, 0 } },
  size = options.number { default = 1, above = 0 },
  points = options.custom { check = function(v)
    if type(v) ~= "table" or #v ~= 4 then return nil, "expected four {x, y, z} points" end
    local out = {}
    for k = 1, 4 do
      out[k] = options.vec3_value(v[k])
      if not out[k] then return nil, "point " .. k .. " is not {x, y, z} of finite numbers" end
    end
    return out
  end },
  mass = options.number { default = 1, min = 0 },
  masses = options.custom { check = function(v)
    if type(v) ~= "table" or #v ~= 4 then return nil, "expected four masses" end
    for k = 1, 4 do
      if not options.finite(v[k]) or v[k] < 0 then return nil, "mass " .. k .. " is not a finite number >= 0" end
    end
    return v
  end },
  iterations = options.whole { default = 4 },
  approx = options.boolean { default = false },
}

local function volume6(p)
  local a = { p[2][1] - p[1][1], p[2][2] - p[1][2], p[2][3] - p[1][3] }
  local b = { p[3][1] - p[1][1], p[3][2] - p[1][2], p[3][3] - p[1][3] }
  local c = { p[4][1] - p[1][1], p[4][2] - p[1][2], p[4][3] - p[1][3] }
  return a[1] * (b[2] * c[3] - b[3] * c[2]) - a[2] * (b[1] * c[3] - b[3] * c[1]) + a[3] * (b[1] * c[2] - b[2] * c[1])
end

-- Four particles and six sticks; `mass` is the whole body's, spread evenly
-- unless `masses` gives each particle's.
function body.tetra(w, opts)
  options.world("body.tetra", w)
  local o = options.check("body.tetra", tetra_spec, opts)
  local points = o.points
  if not points then
    points = {}
    for k = 1, 4 do
      local r = regular[k]
      points[k] = { o.center[1] + o.size * r[1], o.center[2] + o.size * r[2], o.center[3] + o.size * r[3] }
    end
  end
  if math.abs(volume6(points)) < 1e-12 then
    error("body.tetra: the four points are coplanar: a tetra-body needs volume", 2)
  end
  local b = { particles = {}, sticks = {}, rest = points }
  b.group = w:group { iterations = o.iterations }
  for k = 1, 4 do
    local m = o.masses and o.masses[k] or o.mass / 4
    b.particles[k] = w:particle { pos = points[k], mass = m }
  end
  local stick_options = { approx = o.approx, group = b.group }
  for i = 1, 3 do
    for j = i + 1, 4 do sticks.add(w, b.sticks, b.particles[i], b.particles[j], stick_options) end
  end
  return b
end

return body
