-- Writes the OBJ meshes in this folder. Run from anywhere:
--   lua5.4 shapes/meshes/make_meshes.lua
-- Every mesh is a surface seen from above (+y), its triangles wound
-- counter-clockwise from there; lengths in metres.
local dir = arg[0]:match("^(.*)/[^/]*$") or "."

local function write(name, comment, vertices, triangles)
  local f = assert(io.open(dir .. "/" .. name, "w"))
  f:write("# ", name, ": ", comment, "\n")
  f:write(string.format("# %d vertices, %d triangles; written by make_meshes.lua\n", #vertices, #triangles))
  for _, v in ipairs(vertices) do f:write(string.format("v %.6f %.6f %.6f\n", v[1], v[2], v[3])) end
  for _, t in ipairs(triangles) do f:write(string.format("f %d %d %d\n", t[1], t[2], t[3])) end
  f:close()
end

-- A height field over a grid: xs and zs list the grid lines, height(x, z) the
-- surface; each cell is split along the same diagonal.
local function height_field(xs, zs, height)
  local vertices, triangles, at = {}, {}, {}
  for i, x in ipairs(xs) do
    at[i] = {}
    for j, z in ipairs(zs) do
      vertices[#vertices + 1] = { x, height(x, z), z }
      at[i][j] = #vertices
    end
  end
  for i = 1, #xs - 1 do
    for j = 1, #zs - 1 do
      local a, b, c, d = at[i][j], at[i][j + 1], at[i + 1][j + 1], at[i + 1][j]
      triangles[#triangles + 1] = { a, b, c }
      triangles[#triangles + 1] = { a, c, d }
    end
  end
  return vertices, triangles
end

local function grid(from, to, n)
  local t = {}
  for k = 0, n do t[#t + 1] = from + (to - from) * k / n end
  return t
end

-- The seed's Figure 4: a floor with a bump, here a ridge along z with a
-- triangular cross-section, 0.15 high and 0.6 wide at its foot.
local ridge_height, ridge_half = 0.15, 0.3
write("floor_bump.obj", "a 4 x 3 floor with a ridge 0.15 high along z at x = 0 (the seed's Figure 4)",
  height_field({ -2, -ridge_half, 0, ridge_half, 2 }, { -1.5, 1.5 }, function(x)
    return math.max(0, ridge_height * (1 - math.abs(x) / ridge_half))
  end))

-- A bowl: the inside of a sphere of radius 1.2 touching y = 0 at the origin,
-- up to 70° from the bottom (rim radius 1.13, rim height 0.79).
do
  local radius, rim, rings, segments = 1.2, math.rad(70), 10, 24
  local vertices, triangles = { { 0, 0, 0 } }, {}
  for i = 1, rings do
    local polar = rim * i / rings
    for j = 0, segments - 1 do
      local around = 2 * math.pi * j / segments
      local r = radius * math.sin(polar)
      vertices[#vertices + 1] = { r * math.cos(around), radius - radius * math.cos(polar), -r * math.sin(around) }
    end
  end
  local function ring(i, j) return 1 + (i - 1) * segments + (j % segments) + 1 end
  for j = 0, segments - 1 do triangles[#triangles + 1] = { 1, ring(1, j), ring(1, j + 1) } end
  for i = 1, rings - 1 do
    for j = 0, segments - 1 do
      triangles[#triangles + 1] = { ring(i, j), ring(i + 1, j), ring(i + 1, j + 1) }
      triangles[#triangles + 1] = { ring(i, j), ring(i + 1, j + 1), ring(i, j + 1) }
    end
  end
  write("bowl.obj", "the inside of a sphere of radius 1.2 resting on the origin, up to 70 degrees", vertices, triangles)
end

-- A staircase of 5 steps down along +x, each 0.4 deep and 0.2 high, 2 wide,
-- the top step at y = 1, then 2 of floor at y = 0.
do
  local steps, depth, rise, half_width = 5, 0.4, 0.2, 1
  local vertices, triangles = {}, {}
  local function quad(a, b, c, d)
    for _, v in ipairs({ a, b, c, d }) do vertices[#vertices + 1] = v end
    local n = #vertices
    triangles[#triangles + 1] = { n - 3, n - 2, n - 1 }
    triangles[#triangles + 1] = { n - 3, n - 1, n }
  end
  for k = 0, steps - 1 do
    local top, x0, x1 = (steps - k) * rise, k * depth, (k + 1) * depth
    quad({ x0, top, -half_width }, { x0, top, half_width }, { x1, top, half_width }, { x1, top, -half_width })
    quad({ x1, top, -half_width }, { x1, top, half_width }, { x1, top - rise, half_width }, { x1, top - rise, -half_width })
  end
  local x0 = steps * depth
  quad({ x0, 0, -half_width }, { x0, 0, half_width }, { x0 + 2, 0, half_width }, { x0 + 2, 0, -half_width })
  write("staircase.obj", "5 steps 0.4 deep and 0.2 high down along +x from y = 1, then floor", vertices, triangles)
end

-- Terrain: 8 x 8 of rolling hills in a shallow basin, 64 x 64 cells (8192 triangles).
write("terrain.obj", "8 x 8 of hills in a shallow basin, 64 x 64 cells",
  height_field(grid(-4, 4, 64), grid(-4, 4, 64), function(x, z)
    return 0.03 * (x * x + z * z) + 0.12 * math.sin(1.7 * x) * math.cos(1.3 * z) + 0.06 * math.sin(0.9 * x + 2.3 * z)
  end))

-- A flat floor over the terrain's square in 100 triangles (10 x 5 cells), to
-- time the same scene on a small world.
write("floor_100.obj", "a flat 8 x 8 floor at y = 0 in 100 triangles",
  height_field(grid(-4, 4, 10), grid(-4, 4, 5), function() return 0 end))
