-- Tether's demo: Jakobsen's "Advanced Character Physics" in one scene — a
-- hexagonal-mesh cloth draped from four pins, a chain released from
-- horizontal that swings down onto the floor, and a plant braced by support
-- sticks.
--   tether run scripts/demo.lua [--steps 1200] [--json] [--set quiet=true]
local cloth = require "cloth"
local rope = require "rope"
local plant = require "plant"

local w = tether.world { iterations = 8 }
w:add("plane", { normal = { 0, 1, 0 }, offset = 0 })

-- Cloth: 18 × 18 vertices 7 cm apart, lying flat at 1.5 m and held at the
-- two ends of its first and last rows, so it sags between them.
local rows, cols = 18, 18
local vertices, triangles, at = cloth.hex_mesh { rows = rows, cols = cols, spacing = 0.07, origin = { -0.6, 1.5, -0.5 },
  plane = "xz" }
local sheet = cloth.from_mesh(w, vertices, triangles,
  { pinned = { at[1][1], at[1][cols], at[rows][1], at[rows][cols] } })

-- Chain: 2 m long, held 1.6 m up, so its end comes to lie on the floor.
local chain = rope.chain(w, { from = { 1.0, 1.6, 0 }, to = { 3.0, 1.6, 0 }, links = 25 })
local fern = plant.stem(w, { base = { -1.4, 0, 0 }, height = 1.2, leaves = 5 })

if not tether.args.quiet then
  print(string.format("demo: cloth of %d particles and %d sticks (hexagonal mesh) draped from 4 pins;",
    #sheet.particles, #sheet.sticks))
  print(string.format("      a %d-link chain swinging down from one pin onto the floor; a plant of %d sticks, %d of them support sticks.",
    #chain.sticks, #fern.sticks + #fern.support, #fern.support))
  print("      Each step: position Verlet, then 8 relaxation passes over every stick and the floor.")
end
return w
