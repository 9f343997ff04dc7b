-- ragdoll: a humanoid of particles at its joints, sticks for its bones, a
-- rigid torso, and joint limits at the neck, shoulders, elbows, hips and
-- knees that keep it from folding through itself (Jakobsen's stick figure).
--
--   local ragdoll = require "ragdoll"
--   local r = ragdoll.humanoid(w, { origin = { 0, 0, 0 }, height = 1.8, mass = 70 })
--   -- r.particles.head, r.torso (a body: body.frame(w, r.torso)), r.limits
--
-- Built standing, facing +z, its left on +x, feet at `origin`. 15 particles:
-- head, neck, sternum (the chest's front, which gives the torso depth),
-- shoulders, elbows, wrists, hips, knees and ankles, each side _l and _r.
-- The torso (neck, sternum, shoulders, hips) is one rigid body of sticks
-- between all its pairs; the head, arms and legs hang from it by sticks.
--
-- Limits, as bends between two bones (0 = in line; see plugins/limits):
--   neck       nod about the shoulder line [−15°, 75°] and any bend ≤ 60°
--   shoulder   the upper arm against the shoulder line (outward): [0°, 135°]
--   elbow      [0°, 150°], any direction (an upper arm has no twist here)
--   hip        swing about the hip line [−120°, 20°] (forward is negative)
--              and the thigh against the hip line: [45°, 105°]
--   knee       about the hip line, one way only: [0°, 140°], the shin
--              leaning out of the knee's plane by at most 15°
--   knees and ankles at least 12 cm apart, so the legs do not pass through
--   each other.
local mat3 = require "mat3"
local options = require "options"
local sticks = require "sticks"

local ragdoll = {}

-- Joint places for a 1.8 m figure and each particle's share of the mass.
local joints = {
  { "head", { 0, 1.70, 0.02 }, 0.07 },
  { "neck", { 0, 1.52, 0 }, 0.05 },
  { "sternum", { 0, 1.30, 0.10 }, 0.15 },
  { "shoulder_l", { 0.19, 1.45, 0 }, 0.06 }, { "shoulder_r", { -0.19, 1.45, 0 }, 0.06 },
  { "elbow_l", { 0.22, 1.17, 0 }, 0.025 }, { "elbow_r", { -0.22, 1.17, 0 }, 0.025 },
  { "wrist_l", { 0.24, 0.92, 0.02 }, 0.02 }, { "wrist_r", { -0.24, 0.92, 0.02 }, 0.02 },
  { "hip_l", { 0.10, 0.95, 0 }, 0.12 }, { "hip_r", { -0.10, 0.95, 0 }, 0.12 },
  { "knee_l", { 0.10, 0.52, 0.01 }, 0.08 }, { "knee_r", { -0.10, 0.52, 0.01 }, 0.08 },
  { "ankle_l", { 0.10, 0.08, 0 }, 0.06 }, { "ankle_r", { -0.10, 0.08, 0 }, 0.06 },
}
ragdoll.names = {}
for k, j in ipairs(joints) do ragdoll.names[k] = j[1] end

local torso = { "neck", "sternum", "shoulder_l", "shoulder_r", "hip_l", "hip_r" }
local bones = {
  { "neck", "head" }, { "shoulder_l", "elbow_l" }, { "elbow_l", "wrist_l" }, { "shoulder_r", "elbow_r" },
  { "elbow_r", "wrist_r" }, { "hip_l", "knee_l" }, { "knee_l", "ankle_l" }, { "hip_r", "knee_r" },
  { "knee_r", "ankle_r" },
}

-- name, kind, particles (a, b, c), hinge axis (from, to) or nil, min°, max°
-- and, for a hinge, the largest lean° (none: any).
local limits = {
  { "neck nod", "hinge_limit", { "sternum", "neck", "head" }, { "shoulder_r", "shoulder_l" }, -15, 75 },
  { "neck", "angle_limit", { "sternum", "neck", "head" }, nil, 0, 60 },
}
for _, side in ipairs { { "l", "r" }, { "r", "l" } } do
  local s, o = side[1], side[2]
  local list = {
    { "shoulder_" .. s, "angle_limit", { "shoulder_" .. o, "shoulder_" .. s, "elbow_" .. s }, nil, 0, 135 },
    { "elbow_" .. s, "angle_limit", { "shoulder_" .. s, "elbow_" .. s, "wrist_" .. s }, nil, 0, 150 },
    { "hip swing_" .. s, "hinge_limit", { "shoulder_" .. s, "hip_" .. s, "knee_" .. s }, { "hip_r", "hip_l" }, -120, 20 },
    { "hip spread_" .. s, "angle_limit", { "hip_" .. o, "hip_" .. s, "knee_" .. s }, nil, 45, 105 },
    { "knee_" .. s, "hinge_limit", { "hip_" .. s, "knee_" .. s, "ankle_" .. s }, { "hip_r", "hip_l" }, 0, 140, 15 },
  }
  for _, limit in ipairs(list) do limits[#limits + 1] = limit end
end
local apart = { { "knee_l", "knee_r" }, { "ankle_l", "ankle_r" } }

local spec = {
  origin = options.vec3 { default = { 0, 0, 0 } },
  height = options.number { default = 1.8, above = 0 },
  mass = options.number { default = 70, above = 0 },
  rotation = options.custom { check = mat3.rotation_value },
  iterations = options.whole { default = 8 },
  approx = options.boolean { default = false },
}

-- ragdoll.humanoid(w, opts):
--   origin      {x, y, z} between the feet                                 {0, 0, 0}
--   height      m (the figure scales)                                       1.8
--   mass        kg, shared over the particles as a body's is               70
--   rotation    3×3 (rows) turning the standing figure about origin         none
--   iterations  relaxation passes of its constraints' own group            8
--   approx      square-root approximation for its sticks                   false
-- Returns { particles = {name → particle}, torso = a body (body.frame works on
-- it), sticks = stick records, limits = { {name, kind, item, particles =
-- {a, b, c}, axis = {from, to} or nil, min, max, lean or nil (radians)} },
-- group }.
function ragdoll.humanoid(w, opts)
  options.world("ragdoll.humanoid", w)
  local o = options.check("ragdoll.humanoid", spec, opts)
  local R, scale = o.rotation or mat3.identity(), o.height / 1.8
  local r = { particles = {}, sticks = {}, limits = {}, group = w:group { iterations = o.iterations } }
  local place = {}
  for _, j in ipairs(joints) do
    place[j[1]] = mat3.add(o.origin, mat3.apply(R, mat3.scale(scale, j[2])))
    r.particles[j[1]] = w:particle { pos = place[j[1]], mass = o.mass * j[3] }
  end
  local p, so = r.particles, { approx = o.approx, group = r.group }
  r.torso = { particles = {}, rest = {}, weights = {} }
  for k, name in ipairs(torso) do
    r.torso.particles[k], r.torso.rest[k], r.torso.weights[k] = p[name], place[name], w:mass(p[name])
    for i = 1, k - 1 do sticks.add(w, r.sticks, p[torso[i]], p[name], so) end
  end
  for _, bone in ipairs(bones) do sticks.add(w, r.sticks, p[bone[1]], p[bone[2]], so) end
  for _, l in ipairs(limits) do
    local name, kind, abc, axis, min, max = l[1], l[2], l[3], l[4], math.rad(l[5]), math.rad(l[6])
    local params = { a = p[abc[1]], b = p[abc[2]], c = p[abc[3]], min = min, max = max, group = r.group }
    if axis then params.axis_a, params.axis_b = p[axis[1]], p[axis[2]] end
    params.lean = l[7] and math.rad(l[7])
    r.limits[#r.limits + 1] = { name = name, kind = kind, item = w:add(kind, params),
      particles = { params.a, params.b, params.c }, axis = axis and { params.axis_a, params.axis_b }, min = min, max = max,
      lean = params.lean }
  end
  for _, pair in ipairs(apart) do
    w:add("min_distance", { a = p[pair[1]], b = p[pair[2]], min = 0.12 * scale, group = r.group })
  end
  return r
end

-- ragdoll.bend(w, limit): a limit's bend now, in radians, measured as its
-- kind measures it: unsigned, or for a hinge signed about its axis made
-- normal to the first bone; a hinge's lean out of its plane is the second
-- value.
function ragdoll.bend(w, limit)
  local a, b, c = { w:pos(limit.particles[1]) }, { w:pos(limit.particles[2]) }, { w:pos(limit.particles[3]) }
  local u, v = mat3.sub(b, a), mat3.sub(c, b)
  if not limit.axis then return mat3.angle(u, v), 0 end
  local axis = mat3.sub({ w:pos(limit.axis[2]) }, { w:pos(limit.axis[1]) })
  local n = mat3.sub(axis, mat3.scale(mat3.dot(axis, u) / mat3.dot(u, u), u))
  n = mat3.scale(1 / mat3.norm(n), n)
  return mat3.signed_angle(u, v, n), math.pi / 2 - mat3.angle(v, n)
end

return ragdoll
