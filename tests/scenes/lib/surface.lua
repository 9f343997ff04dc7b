-- surface: the height of a mesh seen from above, for scene tests that check
-- nothing went through it: surface.of(vertices, triangles) returns
-- height(x, z), the highest triangle over (x, z) (or -inf off the mesh). A
-- coarse grid of the triangles' xz-bounds keeps it fast on a terrain.
local surface = {}

function surface.of(vertices, triangles)
  local cell, cells = 0.25, {}
  local function key(i, j) return i * 100003 + j end
  for n, t in ipairs(triangles) do
    local lo_x, hi_x, lo_z, hi_z = math.huge, -math.huge, math.huge, -math.huge
    for c = 1, 3 do
      local v = vertices[t[c]]
      lo_x, hi_x = math.min(lo_x, v[1]), math.max(hi_x, v[1])
      lo_z, hi_z = math.min(lo_z, v[3]), math.max(hi_z, v[3])
    end
    for i = math.floor(lo_x / cell), math.floor(hi_x / cell) do
      for j = math.floor(lo_z / cell), math.floor(hi_z / cell) do
        local k = key(i, j)
        cells[k] = cells[k] or {}
        table.insert(cells[k], n)
      end
    end
  end
  return function(x, z)
    local best = -math.huge
    for _, n in ipairs(cells[key(math.floor(x / cell), math.floor(z / cell))] or {}) do
      local t = triangles[n]
      local a, b, c = vertices[t[1]], vertices[t[2]], vertices[t[3]]
      local d = (b[3] - c[3]) * (a[1] - c[1]) + (c[1] - b[1]) * (a[3] - c[3])
      if d ~= 0 then
        local u = ((b[3] - c[3]) * (x - c[1]) + (c[1] - b[1]) * (z - c[3])) / d
        local v = ((c[3] - a[3]) * (x - c[1]) + (a[1] - c[1]) * (z - c[3])) / d
        if u >= -1e-9 and v >= -1e-9 and u + v <= 1 + 1e-9 then
          best = math.max(best, u * a[2] + v * b[2] + (1 - u - v) * c[2])
        end
      end
    end
    return best
  end
end

return surface
