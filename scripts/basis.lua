-- A basis body: the seed's other rigid body — particles at the origin and at
-- the tips of three 0.5 m axes, held by three sticks and three orthogonal
-- (dot-product) constraints — thrown spinning into the seed's cube world
-- (box_world, 2 m across), where it bounces off the walls and comes to lie
-- on the floor. With zero_g = true it tumbles freely instead.
--   tether run scripts/basis.lua --set zero_g=true --set shake=false
-- Returns the world and { body = the basis body }.
local body = require "body"

local w = tether.world { gravity = tether.args.zero_g and { 0, 0, 0 } or { 0, -9.81, 0 }, dt = 1 / 60 }
if not tether.args.zero_g then w:add("box_world", { min = { -1, -1, -1 }, max = { 1, 1, 1 } }) end
local shake = tether.args.shake
if shake == nil then shake = true end
-- Its particles weigh 1, 0.5, 0.8 and 1.2 kg, so it is lopsided and tumbles.
local b = body.basis(w, { origin = { -0.2, -0.2, -0.2 }, size = 0.5, masses = { 1, 0.5, 0.8, 1.2 },
  iterations = tether.args.iterations or 4, shake = shake })
body.set_motion(w, b, { velocity = tether.args.zero_g and { 0, 0, 0 } or { 2, 3, -1 }, spin = { 4, -2, 5 } })
return w, { body = b }
