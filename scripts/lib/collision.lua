-- collision: things that collide as whole convex shapes, not just at their
-- particles (the ccd_world plugin's hull_vertex kind; the seed's "Rigid
-- Bodies"). A shape is the convex hull of a few vertices grown by a radius;
-- each vertex is a fixed blend of up to four particles. World pieces stand on
-- immovable particles this module creates; bodies are embedded in particles a
-- scene already has (a tetra-body's, a stick's, a cloth's).
--
--   local body, collision = require "body", require "collision"
--   collision.load_mesh(w, "shapes/meshes/bowl.obj")
--   local b = body.tetra(w, { center = { 0, 1, 0 }, size = 0.3 })
--   collision.cube(w, b)                      -- or collision.tetra(w, b)
--
-- Every function returns { body = first body number, bodies = how many,
-- items = { hull_vertex handles } } (world pieces also `particles`), and
-- takes these options besides its own:
--   radius            the shape grown by this, m (>= 0)             see each function
--   friction          static and kinetic Coulomb coefficient at once  (kind's: 0.5 and 0.4)
--   friction_static, friction_kinetic   each on its own (override `friction`)
--   epa               GJK+EPA instead of MPR for overlaps            false
-- Bodies (not world pieces) also take
--   family            bodies of one family never collide with each other: a
--                     number from collision.family(w)
-- A pair's friction is the geometric mean of its two bodies'.
local options = require "options"

local collision = {}

-- Body and family numbers, per world.
local counters = setmetatable({}, { __mode = "k" })
local function next_number(w, what)
  local c = counters[w]
  if not c then
    c = { body = 0, family = 0 }
    counters[w] = c
  end
  c[what] = c[what] + 1
  return c[what]
end

-- collision.family(w): a family number no other call has given out in w.
function collision.family(w)
  options.world("collision.family", w)
  return next_number(w, "family")
end

local shape_spec = {
  radius = options.number { min = 0 },
  friction = options.number { min = 0 },
  friction_static = options.number { min = 0 },
  friction_kinetic = options.number { min = 0 },
  epa = options.boolean {},
}

-- The spec of a function: the shared options, the body ones if asked, and its own.
local function spec(own, is_body)
  local s = {}
  for k, v in pairs(shape_spec) do s[k] = v end
  if is_body then s.family = options.whole {} end
  for k, v in pairs(own or {}) do s[k] = v end
  return s
end

-- The hull_vertex parameters every vertex of a shape shares; absent options
-- are left out, so the kind's defaults apply.
local function shared(o, body_number, radius)
  return {
    body = body_number,
    radius = o.radius or radius,
    friction_static = o.friction_static or o.friction,
    friction_kinetic = o.friction_kinetic or o.friction,
    epa = o.epa,
    family = o.family,
  }
end

local function add_vertex(w, items, particles, fields, at)
  local t = { a = particles[1], b = particles[2] or particles[1], c = particles[3] or particles[1],
              d = particles[4] or particles[1], at = at }
  for k, v in pairs(fields) do t[k] = v end
  items[#items + 1] = w:add("hull_vertex", t)
end

-- A static piece: one immovable particle per point, one hull over them.
local function piece(w, points, o, radius)
  local out = { body = next_number(w, "body"), bodies = 1, items = {}, particles = {} }
  local fields = shared(o, out.body, radius)
  for k, p in ipairs(points) do
    out.particles[k] = w:particle { pos = p, mass = 0 }
    add_vertex(w, out.items, { out.particles[k] }, fields)
  end
  return out
end

-- Rotation of v by `angle` degrees about the unit vector `axis` (Rodrigues).
local function rotate(v, axis, angle)
  local a = math.rad(angle)
  local c, s = math.cos(a), math.sin(a)
  local k = axis
  local dot = k[1] * v[1] + k[2] * v[2] + k[3] * v[3]
  local cross = { k[2] * v[3] - k[3] * v[2], k[3] * v[1] - k[1] * v[3], k[1] * v[2] - k[2] * v[1] }
  local out = {}
  for i = 1, 3 do out[i] = v[i] * c + cross[i] * s + k[i] * dot * (1 - c) end
  return out
end

local function unit(v, what, name)
  local len = math.sqrt(v[1] ^ 2 + v[2] ^ 2 + v[3] ^ 2)
  if len == 0 then error(string.format("%s: option '%s' = %s: must not be zero", what, name, options.show(v)), 3) end
  return { v[1] / len, v[2] / len, v[3] / len }
end

-- The 8 corners of a box of full extents `size` centred at `center`, turned
-- by `angle` degrees about `axis`; corner k takes +size/2 on axis i when bit i
-- of k is set.
local function box_corners(center, size, axis, angle)
  local corners = {}
  for k = 0, 7 do
    local offset = {}
    for i = 1, 3 do offset[i] = (((k >> (i - 1)) & 1) == 1 and 0.5 or -0.5) * size[i] end
    local r = rotate(offset, axis, angle)
    corners[k + 1] = { center[1] + r[1], center[2] + r[2], center[3] + r[3] }
  end
  return corners
end

-- collision.box(w, opts): a static box.
--   center   {x, y, z}                                   {0, 0, 0}
--   size     {sx, sy, sz}: full extents, m (> 0)          required
--   axis, angle   turned by angle degrees about axis     {0, 0, 1}, 0
--   radius   rounds its edges                            0
local box_spec = spec {
  center = options.vec3 { default = { 0, 0, 0 } },
  size = options.vec3 { required = true },
  axis = options.vec3 { default = { 0, 0, 1 } },
  angle = options.number { default = 0 },
}
function collision.box(w, opts)
  options.world("collision.box", w)
  local o = options.check("collision.box", box_spec, opts)
  for k = 1, 3 do
    if o.size[k] <= 0 then error(string.format("collision.box: option 'size' = %s: extents must be > 0", options.show(o.size)), 2) end
  end
  return piece(w, box_corners(o.center, o.size, unit(o.axis, "collision.box", "axis"), o.angle), o, 0)
end

-- collision.sphere(w, opts): a static sphere: center {x, y, z} (default the
-- origin), radius (> 0, required).
local sphere_spec = spec { center = options.vec3 { default = { 0, 0, 0 } }, radius = options.number { above = 0, required = true } }
function collision.sphere(w, opts)
  options.world("collision.sphere", w)
  local o = options.check("collision.sphere", sphere_spec, opts)
  return piece(w, { o.center }, o)
end

-- collision.capsule(w, opts): a static capsule from `from` to `to` (required), radius (> 0, required).
local capsule_spec = spec {
  from = options.vec3 { required = true }, to = options.vec3 { required = true },
  radius = options.number { above = 0, required = true },
}
function collision.capsule(w, opts)
  options.world("collision.capsule", w)
  local o = options.check("collision.capsule", capsule_spec, opts)
  return piece(w, { o.from, o.to }, o)
end

local function points_rule(min)
  return options.custom { check = function(v)
    if type(v) ~= "table" or #v < min then return nil, "expected a list of at least " .. min .. " {x, y, z} points" end
    local out = {}
    for k = 1, #v do
      out[k] = options.vec3_value(v[k])
      if not out[k] then return nil, "point " .. k .. " is not {x, y, z} of finite numbers" end
    end
    return out
  end }
end

-- Points moved by scale then offset (for placing a mesh).
local placement = { offset = options.vec3 { default = { 0, 0, 0 } }, scale = options.number { above = 0, default = 1 } }
local function placed(points, o)
  local out = {}
  for k, p in ipairs(points) do
    out[k] = { o.offset[1] + o.scale * p[1], o.offset[2] + o.scale * p[2], o.offset[3] + o.scale * p[3] }
  end
  return out
end

-- collision.hull(w, points, opts): a static convex piece, the hull of points
-- (a list of {x, y, z}); offset, scale place them; radius rounds it (0).
local hull_spec = spec(placement)
function collision.hull(w, points, opts)
  options.world("collision.hull", w)
  local o = options.check("collision.hull", hull_spec, opts)
  local list, why = points_rule(1).check(points)
  if not list then error("collision.hull: points: " .. why, 2) end
  return piece(w, placed(list, o), o, 0)
end

-- collision.mesh(w, vertices, triangles, opts): a static non-convex world, one
-- piece per triangle, sharing one immovable particle per vertex; vertices and
-- triangles as tether.load_obj returns them. offset, scale place it; radius
-- thickens every triangle (0).
local mesh_spec = spec(placement)
function collision.mesh(w, vertices, triangles, opts)
  options.world("collision.mesh", w)
  local o = options.check("collision.mesh", mesh_spec, opts)
  local list, why = points_rule(3).check(vertices)
  if not list then error("collision.mesh: vertices: " .. why, 2) end
  if type(triangles) ~= "table" or #triangles == 0 then error("collision.mesh: triangles: expected a list of {a, b, c}", 2) end
  local out = { items = {}, particles = {}, bodies = #triangles }
  for k, p in ipairs(placed(list, o)) do out.particles[k] = w:particle { pos = p, mass = 0 } end
  for t, tri in ipairs(triangles) do
    local ok = type(tri) == "table" and #tri == 3
    for c = 1, 3 do ok = ok and math.type(tri[c]) == "integer" and tri[c] >= 1 and tri[c] <= #list end
    if not ok then
      error(string.format("collision.mesh: triangle %d = %s: expected 3 vertex indices in 1..%d", t, options.show(tri), #list), 2)
    end
    local n = next_number(w, "body")
    out.body = out.body or n
    local fields = shared(o, n, 0)
    for c = 1, 3 do add_vertex(w, out.items, { out.particles[tri[c]] }, fields) end
  end
  return out
end

-- collision.load_mesh(w, path, opts): collision.mesh of an OBJ file.
function collision.load_mesh(w, path, opts)
  local vertices, triangles = tether.load_obj(path)
  return collision.mesh(w, vertices, triangles, opts)
end

local function check_body(what, b)
  if type(b) ~= "table" or type(b.particles) ~= "table" or #b.particles ~= 4 then
    error(what .. ": expected a body from body.tetra(w, {...}) (a table with four particles)", 3)
  end
end

local function body_shape(w, o, radius)
  local out = { body = next_number(w, "body"), bodies = 1, items = {} }
  return out, shared(o, out.body, radius)
end

-- collision.tetra(w, b, opts): b's own tetrahedron is its shape; radius 0.
local body_spec = spec({}, true)
function collision.tetra(w, b, opts)
  options.world("collision.tetra", w)
  check_body("collision.tetra", b)
  local o = options.check("collision.tetra", body_spec, opts)
  local out, fields = body_shape(w, o, 0)
  for _, p in ipairs(b.particles) do add_vertex(w, out.items, { p }, fields) end
  return out
end

-- Points fixed in a tetra-body: each vertex's weights over its four particles
-- are derived (by the plugin) from where the point is when it is added.
local function embed(w, b, points, o)
  local out, fields = body_shape(w, o, 0)
  for _, p in ipairs(points) do add_vertex(w, out.items, b.particles, fields, p) end
  return out
end

local function centroid(w, b)
  local c = { 0, 0, 0 }
  for _, p in ipairs(b.particles) do
    local x, y, z = w:pos(p)
    c[1], c[2], c[3] = c[1] + x / 4, c[2] + y / 4, c[3] + z / 4
  end
  return c
end

-- collision.cube(w, b, opts): a cube embedded in tetra-body b (the seed's
-- Figure 6), centred on its particles' centroid, its edges along the world
-- axes turned by `angle` degrees about `axis` (default: not turned).
-- size: its edge, m (> 0); default the cube whose alternate corners are the
-- particles of body.tetra's regular tetrahedron (edge / sqrt 2).
local cube_spec = spec({
  size = options.number { above = 0 },
  axis = options.vec3 { default = { 0, 0, 1 } },
  angle = options.number { default = 0 },
}, true)
function collision.cube(w, b, opts)
  options.world("collision.cube", w)
  check_body("collision.cube", b)
  local o = options.check("collision.cube", cube_spec, opts)
  local c = centroid(w, b)
  local size = o.size
  if not size then
    local x1, y1, z1 = w:pos(b.particles[1])
    local x2, y2, z2 = w:pos(b.particles[2])
    size = math.sqrt((x2 - x1) ^ 2 + (y2 - y1) ^ 2 + (z2 - z1) ^ 2) / math.sqrt(2)
  end
  return embed(w, b, box_corners(c, { size, size, size }, unit(o.axis, "collision.cube", "axis"), o.angle), o)
end

-- collision.cloud(w, b, points, opts): the hull of points (a list of {x, y, z},
-- e.g. a mesh's vertices) embedded in tetra-body b; offset and scale place
-- them first (default: as given).
local cloud_spec = spec(placement, true)
function collision.cloud(w, b, points, opts)
  options.world("collision.cloud", w)
  check_body("collision.cloud", b)
  local o = options.check("collision.cloud", cloud_spec, opts)
  local list, why = points_rule(1).check(points)
  if not list then error("collision.cloud: points: " .. why, 2) end
  return embed(w, b, placed(list, o), o)
end

-- collision.stick(w, a, b, opts): a capsule from particle a to particle b (a
-- stick body, 2 particles); radius 0.01.
local stick_spec = spec({}, true)
function collision.stick(w, a, b, opts)
  options.world("collision.stick", w)
  local o = options.check("collision.stick", stick_spec, opts)
  local out, fields = body_shape(w, o, 0.01)
  add_vertex(w, out.items, { a }, fields)
  add_vertex(w, out.items, { b }, fields)
  return out
end

-- collision.cloth(w, c, opts): every stick of a cloth (from cloth.grid or
-- cloth.from_mesh, or any { sticks = { {a, b}, ... } }) a capsule against the
-- world and other bodies, but not against each other: all in one family (a
-- new one unless given). radius 0.01.
local cloth_spec = spec({}, true)
function collision.cloth(w, c, opts)
  options.world("collision.cloth", w)
  if type(c) ~= "table" or type(c.sticks) ~= "table" then
    error("collision.cloth: expected a cloth from cloth.grid or cloth.from_mesh (a table with sticks)", 2)
  end
  local o = options.check("collision.cloth", cloth_spec, opts)
  o.family = o.family or collision.family(w)
  local out = { items = {}, bodies = #c.sticks, family = o.family }
  for _, s in ipairs(c.sticks) do
    local n = next_number(w, "body")
    out.body = out.body or n
    local fields = shared(o, n, 0.01)
    add_vertex(w, out.items, { s.a }, fields)
    add_vertex(w, out.items, { s.b }, fields)
  end
  return out
end

return collision
