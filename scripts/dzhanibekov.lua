-- The intermediate-axis flip (Dzhanibekov effect): a rigid body spun about
-- the axis of its middle principal moment, with a small nudge, does not keep
-- spinning about it; it flips over, again and again, with a steady period.
-- The body is a tetra-body with four equal masses m at (±a, 0, c) and
-- (0, ±b, −c): its principal axes are x, y and z, with moments
-- I = m·(2b² + 4c², 2a² + 4c², 2a² + 2b²) = (0.49, 0.66, 0.83) kg·m² (b is
-- chosen to put the middle one halfway). Spun at `spin` rad/s about y, with
-- `nudge`·spin about x and about z. Its sticks use shake, so the spin keeps.
--   tether run scripts/dzhanibekov.lua --set spin=4 --set nudge=0.02
-- Returns the world and { body, moments = {Ix, Iy, Iz}, omega = initial ω }.
local body = require "body"

local spin = tether.args.spin or 2 * math.pi
local nudge = tether.args.nudge or 0.05
local m, a, c = 1, 0.5, 0.2
local b = math.sqrt((a * a + 2 * c * c) / 2)

local w = tether.world { gravity = { 0, 0, 0 }, dt = tether.args.dt or 1 / 60 }
local t = body.tetra(w, {
  points = { { a, 0, c }, { -a, 0, c }, { 0, b, -c }, { 0, -b, -c } },
  masses = { m, m, m, m },
  iterations = tether.args.iterations or 4,
  shake = true,
})
local omega = { nudge * spin, spin, nudge * spin }
body.set_motion(w, t, { spin = omega })
local moments = { m * (2 * b * b + 4 * c * c), m * (2 * a * a + 4 * c * c), m * (2 * a * a + 2 * b * b) }
return w, { body = t, moments = moments, omega = omega }
