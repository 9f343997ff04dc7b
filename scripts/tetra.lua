-- A tumbling tetra-body: four particles of unequal masses (1, 2, 1.5 and
-- 0.7 kg) at the corners of an irregular tetrahedron, six sticks, spun in
-- zero gravity about an axis that is none of its principal axes, so it
-- tumbles: its angular velocity wanders while its angular momentum stays
-- put. The sticks move along the start-of-step direction (shake), which is
-- what keeps that momentum; the seed's projection brakes the spin instead.
--   tether run scripts/tetra.lua --set shake=false --set approx=true --set iterations=3
-- Returns the world and { body = the tetra-body }.
local body = require "body"

local w = tether.world { gravity = { 0, 0, 0 }, dt = 1 / 60 }
local shake = tether.args.shake
if shake == nil then shake = true end
local b = body.tetra(w, {
  points = { { 0.6, 0.1, 0.05 }, { -0.3, 0.5, -0.2 }, { -0.25, -0.45, 0.3 }, { 0.1, -0.1, -0.55 } },
  masses = { 1, 2, 1.5, 0.7 },
  iterations = tether.args.iterations or 4,
  approx = tether.args.approx or false,
  shake = shake,
})
-- 6.9 rad/s (about a turn a second), drifting 3 cm/s: it stays near the
-- origin, where float positions are finest.
body.set_motion(w, b, { velocity = { 0.02, -0.01, 0.015 }, spin = { 3, 6, 1.5 } })
return w, { body = b }
