-- body: rigid bodies made of particles and constraints (the paper's
-- tetra-bodies and basis bodies), joints between them by shared particles,
-- and what a scene asks of a body: its frame, its momentum, setting it in
-- motion, driving it toward a target.
--
--   local body = require "body"
--   local b = body.tetra(w, { center = {0, 1, 0}, size = 0.5, mass = 4 })
--   -- b.particles = {p1, p2, p3, p4}, b.sticks = six stick records, b.group
--   local f = body.frame(w, b)      -- f.center, f.rotation (3×3, rows): see rigid.lua
--
-- A tetra-body is four particles joined by all six sticks, relaxed in a group
-- of its own with `iterations` passes (3–4 per the paper), so a scene's cloth
-- can keep 1 pass while its bodies keep their shape. Giving `points` places
-- the four particles anywhere (not coplanar), and `masses` sets each one:
-- both shape the body's inertia tensor. A point given as an existing particle
-- is shared, not created: that is how bodies are jointed (body.ball,
-- body.hinge).
--
-- Every body table has particles, group, rest (the particles' places when it
-- was built, which its frame is measured against) and weights (each
-- particle's mass when built, an immovable one counted as the mean of the
-- others, so that a body held in place still has a frame).
local mat3 = require "mat3"
local options = require "options"
local rigid = require "rigid"
local sticks = require "sticks"

local body = {}

-- Frames, momentum, motion and drives: see rigid.lua.
body.frame, body.to_world, body.momentum = rigid.frame, rigid.to_world, rigid.momentum
body.set_motion, body.drive, body.steer = rigid.set_motion, rigid.drive, rigid.steer

-- A regular tetrahedron with unit edge length, centred at the origin.
local s = 1 / math.sqrt(8)
local regular = { { s, s, s }, { s, -s, -s }, { -s, s, -s }, { -s, -s, s } }

local function is_particle(v) return type(v) == "userdata" and tostring(v):find("^tether%.particle") ~= nil end

-- A list of n entries checked one by one by `entry`, which returns the value
-- or nil; `what` names an entry in messages.
local function list_of(n, what, entry)
  return function(v)
    if type(v) ~= "table" or #v ~= n then return nil, string.format("expected %d %ss", n, what) end
    local out = {}
    for k = 1, n do
      out[k] = entry(v[k])
      if out[k] == nil then return nil, string.format("%s %d = %s is not valid", what, k, options.show(v[k])) end
    end
    return out
  end
end

-- A point is {x, y, z} or a particle to share.
local function point(v) return is_particle(v) and v or options.vec3_value(v) end
-- A mass is a finite number >= 0; in body.tetra also false, for a shared
-- point (it keeps its own).
local function mass_value(v)
  if options.finite(v) and v >= 0 then return v end
end
local function mass_entry(v)
  if v == false then return v end
  return mass_value(v)
end

local shared_spec = {
  mass = options.number { default = 1, min = 0 },
  iterations = options.whole {},
  group = options.group {},
  approx = options.boolean { default = false },
  shake = options.boolean { default = false },
}

local function spec_with(extra)
  local spec = {}
  for k, v in pairs(shared_spec) do spec[k] = v end
  for k, v in pairs(extra) do spec[k] = v end
  return spec
end

local tetra_spec = spec_with {
  center = options.vec3 { default = { 0, 0, 0 } },
  size = options.number { default = 1, above = 0 },
  points = options.custom { check = list_of(4, "point", point) },
  masses = options.custom { check = list_of(4, "mass", mass_entry) },
}

local function volume6(p)
  return mat3.dot(mat3.sub(p[2], p[1]), mat3.cross(mat3.sub(p[3], p[1]), mat3.sub(p[4], p[1])))
end

-- Checks made by the public functions themselves, so an error points at the
-- scene's line (level 3: the caller of the function that calls these).
local function check_group(what, o, opts)
  if o.group and opts and opts.iterations ~= nil then
    error(what .. ": give option 'group' or option 'iterations', not both", 3)
  end
end

-- Four points (each {x, y, z} or a shared particle) with volume, and masses
-- that match them: false exactly for the shared points.
local function check_tetra(what, w, points, masses)
  local places = {}
  for k = 1, 4 do
    places[k] = is_particle(points[k]) and { w:pos(points[k]) } or points[k]
    local shared, given = is_particle(points[k]), masses and masses[k]
    if masses and shared and given ~= false then
      error(string.format("%s: option 'masses' entry %d = %s: point %d is a shared particle, which keeps its "
        .. "own mass; give false", what, k, options.show(given), k), 3)
    end
    if masses and not shared and given == false then
      error(string.format("%s: option 'masses' entry %d = false: point %d is a new particle and needs a mass",
        what, k, k), 3)
    end
  end
  if math.abs(volume6(places)) < 1e-12 then
    error(what .. ": the four points are coplanar: a tetra-body needs volume", 3)
  end
end

-- Weights for the frame: built masses, immovable particles as the mean of
-- the movable ones (1 if none moves).
local function frame_weights(w, particles)
  local masses, sum, movable = {}, 0, 0
  for k, p in ipairs(particles) do
    masses[k] = w:mass(p)
    if masses[k] > 0 then sum, movable = sum + masses[k], movable + 1 end
  end
  local mean = movable > 0 and sum / movable or 1
  for k = 1, #masses do
    if masses[k] == 0 then masses[k] = mean end
  end
  return masses
end

-- A body's particles, group and frame data from checked points: shared
-- particles are used as they are, new ones created with `mass` spread over
-- them unless `masses` gives each.
local function new_body(w, o, points)
  local fresh = 0
  for k = 1, #points do
    if not is_particle(points[k]) then fresh = fresh + 1 end
  end
  local b = { particles = {}, rest = {}, sticks = {} }
  b.group = o.group or w:group { iterations = o.iterations or 4 }
  for k, at in ipairs(points) do
    if is_particle(at) then
      b.particles[k], b.rest[k] = at, { w:pos(at) }
    else
      b.particles[k] = w:particle { pos = at, mass = o.masses and o.masses[k] or o.mass / fresh }
      b.rest[k] = at
    end
  end
  b.weights = frame_weights(w, b.particles)
  return b
end

local function stick_options(o, b) return { approx = o.approx, shake = o.shake, group = b.group } end

-- The tetra-body of four checked points, with its six sticks except one
-- between points 1 and 2 when `parent` (a hinge's) already joins them.
local function build_tetra(w, o, points, parent)
  local joined = {}
  for _, record in ipairs(parent and parent.sticks or {}) do joined[sticks.key(record.a, record.b)] = true end
  local b = new_body(w, o, points)
  local so = stick_options(o, b)
  for i = 1, 3 do
    for j = i + 1, 4 do
      local p, q = b.particles[i], b.particles[j]
      if not (i == 1 and j == 2 and joined[sticks.key(p, q)]) then sticks.add(w, b.sticks, p, q, so) end
    end
  end
  return b
end

-- body.tetra(w, opts): four particles and six sticks.
--   center, size  a regular tetrahedron of edge `size` about `center`     {0, 0, 0}, 1
--   points        four points instead: {x, y, z}, or a particle to share   —
--   mass          the body's mass, spread evenly over its new particles    1
--   masses        each point's mass instead (false for a shared point)     —
--   iterations    relaxation passes of the body's own group                4
--   group         a w:group{...} to put the sticks in instead              —
--   approx        the square-root approximation                            false
--   shake         project along the start-of-step direction (SHAKE):
--                 a free body keeps its angular momentum (stick README)     false
-- Returns { particles = {p1, p2, p3, p4}, sticks = six stick records, group,
-- rest, weights }.
function body.tetra(w, opts)
  options.world("body.tetra", w)
  local o = options.check("body.tetra", tetra_spec, opts)
  check_group("body.tetra", o, opts)
  local points = o.points
  if not points then
    points = {}
    for k = 1, 4 do points[k] = mat3.add(o.center, mat3.scale(o.size, regular[k])) end
  end
  check_tetra("body.tetra", w, points, o.masses)
  return build_tetra(w, o, points)
end

local basis_spec = spec_with {
  origin = options.vec3 { default = { 0, 0, 0 } },
  size = options.number { default = 1, above = 0 },
  masses = options.custom { check = list_of(4, "mass", mass_value) },
}

-- body.basis(w, opts): the seed's other rigid body, particles at the origin
-- and at the tips of the three axes, o, a = o + size·x̂, b = o + size·ŷ,
-- c = o + size·ẑ, held by three sticks (o–a, o–b, o–c) and three orthogonal
-- constraints ((a − o)·(b − o) = 0 and the two others): four particles and
-- six constraints, like the tetra-body.
--   origin, size  where o is, and the edge length                          {0, 0, 0}, 1
--   mass, masses, iterations, group, approx, shake: as body.tetra (approx for the sticks)
-- Returns { particles = {o, a, b, c}, sticks, orthogonals = {items}, group, rest, weights }.
function body.basis(w, opts)
  options.world("body.basis", w)
  local o = options.check("body.basis", basis_spec, opts)
  check_group("body.basis", o, opts)
  local points = { o.origin }
  for k = 1, 3 do
    local tip = { o.origin[1], o.origin[2], o.origin[3] }
    tip[k] = tip[k] + o.size
    points[k + 1] = tip
  end
  local b = new_body(w, o, points)
  b.orthogonals = {}
  local p, so = b.particles, stick_options(o, b)
  for k = 2, 4 do sticks.add(w, b.sticks, p[1], p[k], so) end
  for k = 2, 4 do
    local other = k % 3 + 2
    b.orthogonals[#b.orthogonals + 1] = w:add("orthogonal", { o = p[1], a = p[k], b = p[other], shake = o.shake,
      group = b.group })
  end
  return b
end

-- ---- joints: bodies that share particles --------------------------------

local function check_parent(what, parent, indices)
  if type(parent) ~= "table" or type(parent.particles) ~= "table" then
    error(string.format("%s: expected a body (a table with particles) as the parent, got %s", what,
      options.show(parent)), 3)
  end
  for _, k in ipairs(indices) do
    if math.type(k) ~= "integer" or k < 1 or k > #parent.particles then
      error(string.format("%s: particle index %s: expected a whole number in 1..%d", what, options.show(k),
        #parent.particles), 3)
    end
  end
end

-- Options of a joint's new body: body.tetra's without center and size,
-- `points` and `masses` for the new particles only (`n` of them).
local function joint_spec(n)
  return spec_with {
    points = options.custom { required = true, check = list_of(n, "point", options.vec3_value) },
    masses = options.custom { check = list_of(n, "mass", mass_value) },
  }
end
local ball_spec, hinge_spec = joint_spec(3), joint_spec(2)

-- The points and masses of a joint's new tetra-body: the shared particles
-- first, then the given points.
local function joint_points(shared, o)
  local points, masses = {}, o.masses and {}
  for k, p in ipairs(shared) do
    points[k] = p
    if masses then masses[k] = false end
  end
  for k, at in ipairs(o.points) do
    points[#shared + k] = at
    if masses then masses[#shared + k] = o.masses[k] end
  end
  o.masses = masses
  return points
end

-- body.ball(w, parent, k, opts): a new tetra-body sharing the parent's
-- particle k — a ball joint: the two turn freely about it. opts are
-- body.tetra's with `points` = the three new points (required) and
-- `masses` = their three masses. The result also has joint = {parent,
-- particles = {shared}}.
function body.ball(w, parent, k, opts)
  options.world("body.ball", w)
  local o = options.check("body.ball", ball_spec, opts)
  check_group("body.ball", o, opts)
  check_parent("body.ball", parent, { k })
  local shared = { parent.particles[k] }
  local points = joint_points(shared, o)
  check_tetra("body.ball", w, points, o.masses)
  local b = build_tetra(w, o, points)
  b.joint = { parent = parent, particles = shared }
  return b
end

-- body.hinge(w, parent, i, j, opts): a new tetra-body sharing the parent's
-- particles i and j — a hinge about the line through them. `points` = the two
-- new points, `masses` their masses. A tetra parent already has the stick
-- between i and j, so the new body adds five; any other parent (a basis
-- body's axis tips) gets the sixth from the new body.
function body.hinge(w, parent, i, j, opts)
  options.world("body.hinge", w)
  local o = options.check("body.hinge", hinge_spec, opts)
  check_group("body.hinge", o, opts)
  check_parent("body.hinge", parent, { i, j })
  if i == j then error("body.hinge: the two shared particles must differ, got " .. i .. " twice", 2) end
  local shared = { parent.particles[i], parent.particles[j] }
  local points = joint_points(shared, o)
  check_tetra("body.hinge", w, points, o.masses)
  local b = build_tetra(w, o, points, parent)
  b.joint = { parent = parent, particles = shared }
  return b
end

return body
