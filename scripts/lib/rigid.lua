-- rigid: a body's particles read as one rigid body — its frame (centre of
-- mass and orientation), its momentum, setting it in motion, and driving it
-- toward a target frame. body.lua re-exports these as body.frame, ...; any
-- table with particles, rest and weights (what the body builders return, a
-- ragdoll's torso) is a body here.
local mat3 = require "mat3"
local options = require "options"

local rigid = {}

local function check_body(what, b)
  if type(b) ~= "table" or type(b.particles) ~= "table" or type(b.rest) ~= "table" or type(b.weights) ~= "table" then
    error(string.format("%s: expected a body (a table with particles, rest and weights), got %s", what,
      options.show(b)), 3)
  end
end

local function weighted_centre(points, weights)
  local c, total = { 0, 0, 0 }, 0
  for k, x in ipairs(points) do
    c = mat3.add(c, mat3.scale(weights[k], x))
    total = total + weights[k]
  end
  return mat3.scale(1 / total, c)
end

-- body.frame(w, b): where the body is and how it is turned, relative to how
-- it was built: { center = {x, y, z}, rotation = R (3×3, rows), rest_center,
-- inverted }. center is the weighted centre of its particles (the centre of
-- mass of a free body); R is the rotation that best maps the built shape onto
-- the current one — the orthogonal factor of A = Σ wᵢ (xᵢ − c)(rᵢ − c₀)ᵀ, as
-- in shape matching — so a body that is not exactly rigid still gets a proper
-- rotation. Its columns are the body's x, y and z axes in the world. A shape
-- turned inside out (mirrored) gives det R = −1: inverted = true.
function rigid.frame(w, b)
  check_body("body.frame", b)
  local x = {}
  for k, p in ipairs(b.particles) do x[k] = { w:pos(p) } end
  local c, c0 = weighted_centre(x, b.weights), weighted_centre(b.rest, b.weights)
  local A = { { 0, 0, 0 }, { 0, 0, 0 }, { 0, 0, 0 } }
  for k = 1, #x do
    A = mat3.plus(A, mat3.times(b.weights[k], mat3.outer(mat3.sub(x[k], c), mat3.sub(b.rest[k], c0))))
  end
  local R = mat3.polar(A)
  if not R then error("body.frame: the body's particles are (nearly) flat or collapsed: it has no orientation", 2) end
  return { center = c, rotation = R, rest_center = c0, inverted = mat3.det(R) < 0 }
end

-- body.to_world(frame, point): where a point given in the body's built place
-- (an embedded shape's corner, a joint) is now: c + R·(point − c₀).
function rigid.to_world(frame, point)
  return mat3.add(frame.center, mat3.apply(frame.rotation, mat3.sub(point, frame.rest_center)))
end

-- body.momentum(w, b): the motion of the body's movable particles, with
-- velocities (x − x*)/dt: { mass, center (of mass), velocity (of the centre),
-- linear = Σ m v, angular = Σ m (x − c) × (v − V) (about the centre of mass) }.
-- In doubles; the particles' positions themselves are floats.
function rigid.momentum(w, b)
  check_body("body.momentum", b)
  local mass, mx, mv = 0, { 0, 0, 0 }, { 0, 0, 0 }
  local x, v, m = {}, {}, {}
  for k, p in ipairs(b.particles) do
    m[k], x[k], v[k] = w:mass(p), { w:pos(p) }, { w:vel(p) }
    mass = mass + m[k]
    mx, mv = mat3.add(mx, mat3.scale(m[k], x[k])), mat3.add(mv, mat3.scale(m[k], v[k]))
  end
  if mass == 0 then error("body.momentum: the body has no movable particle", 2) end
  local c, V = mat3.scale(1 / mass, mx), mat3.scale(1 / mass, mv)
  local L = { 0, 0, 0 }
  for k = 1, #x do
    L = mat3.add(L, mat3.scale(m[k], mat3.cross(mat3.sub(x[k], c), mat3.sub(v[k], V))))
  end
  return { mass = mass, center = c, velocity = V, linear = mv, angular = L }
end

local motion_spec = {
  velocity = options.vec3 { default = { 0, 0, 0 } },
  spin = options.vec3 { default = { 0, 0, 0 } },
}

-- body.set_motion(w, b, {velocity = V, spin = ω}): moves the body as a rigid
-- body — every particle at V + ω × (x − c), c its frame's centre — by setting
-- the particles' previous positions (w:set_vel).
function rigid.set_motion(w, b, opts)
  check_body("body.set_motion", b)
  local o = options.check("body.set_motion", motion_spec, opts)
  local c = rigid.frame(w, b).center
  for _, p in ipairs(b.particles) do
    local v = mat3.add(o.velocity, mat3.cross(o.spin, mat3.sub({ w:pos(p) }, c)))
    w:set_vel(p, v[1], v[2], v[3])
  end
end

local drive_spec = { compliance = options.number { default = 0, min = 0 } }

-- body.drive(w, b, {compliance = α}): motion control — a pin on each of the
-- body's particles, holding it where it is now; body.steer moves the pins'
-- targets. With compliance 0 the body follows exactly; with α > 0 (m/N, the
-- pin's XPBD spring) it is pulled along, and anything jointed to it follows
-- through the constraints. Returns a drive { body, pins = {items} }.
function rigid.drive(w, b, opts)
  check_body("body.drive", b)
  local o = options.check("body.drive", drive_spec, opts)
  local d = { body = b, pins = {} }
  for k, p in ipairs(b.particles) do d.pins[k] = w:add("pin", { p = p, compliance = o.compliance }) end
  return d
end

-- body.steer(w, drive, center, rotation): sets the drive's targets to the
-- body's built shape placed at `center` turned by `rotation` (3×3, rows;
-- default unturned): particle k's target is center + R·(rest_k − c₀).
function rigid.steer(w, d, center, rotation)
  if type(d) ~= "table" or type(d.pins) ~= "table" then
    error("body.steer: expected a drive from body.drive as the second argument, got " .. options.show(d), 2)
  end
  local c = options.vec3_value(center)
  if not c then error("body.steer: center = " .. options.show(center) .. ": expected {x, y, z}", 2) end
  local R, why = mat3.identity(), nil
  if rotation ~= nil then R, why = mat3.rotation_value(rotation) end
  if not R then error("body.steer: rotation = " .. options.show(rotation) .. ": " .. why, 2) end
  local frame = { center = c, rotation = R,
    rest_center = weighted_centre(d.body.rest, d.body.weights) }
  for k, pin in ipairs(d.pins) do w:set(pin, { at = rigid.to_world(frame, d.body.rest[k]) }) end
end

return rigid
