-- The paper's cloth: a hexagonal mesh of equilateral triangles, one particle
-- per vertex and one stick per edge, hanging in the x–y plane from the two
-- ends of its top row.
--   tether run scripts/hex_cloth.lua --set rows=40 --set cols=40 --set bend=true
local cloth = require "cloth"

local rows, cols = tether.args.rows or 24, tether.args.cols or 24
local w = tether.world { iterations = tether.args.iterations or 8 }
local vertices, triangles, at = cloth.hex_mesh { rows = rows, cols = cols, spacing = 1 / (cols - 1) }
cloth.from_mesh(w, vertices, triangles, { bend = tether.args.bend or false, pinned = { at[1][1], at[1][cols] } })
return w
