-- A ragdoll falling onto the floor: a 1.8 m, 70 kg humanoid of particles at
-- its joints (scripts/lib/ragdoll.lua), standing 5 cm above a plane, tipped
-- forward by 25° and 8° sideways, its chest pushed forward at 1.5 m/s. It
-- topples, lands on its front, its limbs flail and, held by its joint
-- limits, never fold through each other, and it comes to rest within 10 s.
-- The plane has no friction (the collision branch brings friction and the
-- staircase), so the world damps 1% of every velocity per step — air and
-- joint friction — without which it would slide about for ever (2 J left
-- after 10 s; with it, 1e-4 J).
--   tether run scripts/ragdoll.lua --steps 600 --json
--   tether run scripts/ragdoll.lua --set damping=0 --set iterations=4
-- Returns the world and { ragdoll = r }.
local ragdoll = require "ragdoll"
local mat3 = require "mat3"

local w = tether.world { iterations = tether.args.iterations or 8, damping = tether.args.damping or 0.01 }
w:add("plane", { normal = { 0, 1, 0 }, offset = 0 })

local function turn(axis, degrees)
  local a, c, s = axis, math.cos(math.rad(degrees)), math.sin(math.rad(degrees))
  local K = { { 0, -a[3], a[2] }, { a[3], 0, -a[1] }, { -a[2], a[1], 0 } }
  return mat3.plus(mat3.plus(mat3.identity(), mat3.times(s, K)), mat3.times(1 - c, mat3.mul(K, K)))
end
local tip = mat3.mul(turn({ 0, 0, 1 }, 8), turn({ 1, 0, 0 }, 25))
local r = ragdoll.humanoid(w, { origin = { 0, 0.05, 0 }, rotation = tip, iterations = tether.args.iterations or 8 })
w:set_vel(r.particles.sternum, 0, 0, 1.5)
return w, { ragdoll = r }
