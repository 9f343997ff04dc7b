-- A chain of `links` sticks held at its first particle, released from
-- horizontal: it swings down and, with damping, comes to hang straight.
--   tether run scripts/rope.lua --set links=40 --set damping=0.01
local rope = require "rope"

local w = tether.world {
  iterations = tether.args.iterations or 8,
  damping = tether.args.damping or 0,
}
rope.chain(w, { from = { 0, 0, 0 }, to = { 1, 0, 0 }, links = tether.args.links or 20 })
return w
