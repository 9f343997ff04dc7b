-- A chain of hinged bodies: `links` regular tetra-bodies, each sharing an
-- edge with the next — a hinge — and the opposite edge with the one before,
-- so the hinge axes turn by 90° from link to link, like a chain of universal
-- joints. The top hinge is two immovable particles. Released 60° from
-- hanging, a little out of its plane, it swings and twists under gravity.
-- The whole chain hangs from its top, so every pass must carry its weight
-- through every link, and Gauss–Seidel brings the stretch down only about
-- as 1/passes: hence 48 iterations, where the hinges stay within 5e-4 rad
-- of their axes (16: 3e-3 rad).
--   tether run scripts/hinge_chain.lua --set links=10 --set iterations=16 --set shake=true
-- Returns the world and { links = {bodies}, hinges = {{p, q}, ...} }: hinge
-- k joins links[k] and links[k + 1].
local body = require "body"
local mat3 = require "mat3"

local links = tether.args.links or 6
local w = tether.world { dt = 1 / 60 }
local edge = 0.2                   -- every edge of every tetra-body
local spacing = edge / math.sqrt(2) -- between opposite edges of a regular tetrahedron

-- The chain's direction d and the two hinge directions, e1 and e2, normal to it.
local d = mat3.scale(1 / mat3.norm { 0.15, -0.5, 0.866 }, { 0.15, -0.5, 0.866 })
local e1 = mat3.sub({ 1, 0, 0 }, mat3.scale(d[1], d))
e1 = mat3.scale(1 / mat3.norm(e1), e1)
local e2 = mat3.cross(d, e1)

-- The two ends of hinge k (k = 0 at the top).
local function hinge_points(k)
  local middle = mat3.scale(k * spacing, d)
  local along = mat3.scale(edge / 2, k % 2 == 0 and e1 or e2)
  return mat3.sub(middle, along), mat3.add(middle, along)
end

local top1, top2 = hinge_points(0)
local chain = { links = {}, hinges = {} }
local iterations = tether.args.iterations or 48
local opts = { mass = 0.5, iterations = iterations, shake = tether.args.shake or false }
local a, b = hinge_points(1)
opts.points = { w:particle { pos = top1, mass = 0 }, w:particle { pos = top2, mass = 0 }, a, b }
chain.links[1] = body.tetra(w, opts)
for k = 2, links do
  local p, q = hinge_points(k)
  chain.links[k] = body.hinge(w, chain.links[k - 1], 3, 4, { points = { p, q }, mass = 0.5, iterations = iterations,
    shake = opts.shake })
  chain.hinges[k - 1] = { chain.links[k - 1].particles[3], chain.links[k - 1].particles[4] }
end
return w, chain
