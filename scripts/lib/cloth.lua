-- cloth: Jakobsen's cloth — one particle per vertex, one stick per edge, each
-- stick's rest length the initial distance — built from a rectangular grid
-- (cloth.grid) or from any triangle mesh (cloth.from_mesh), plus the
-- hexagonal mesh of equilateral triangles the paper starts from (cloth.hex_mesh).
--
--   local cloth = require "cloth"
--   local c = cloth.grid(w, { nx = 32, spacing = 1 / 31, pinned = { { 1, 1 }, { 32, 1 } } })
--   local v, t, at = cloth.hex_mesh { rows = 12, cols = 12, spacing = 0.1 }
--   local h = cloth.from_mesh(w, v, t, { pinned = { at[1][1], at[1][12] } })
--
-- Pinned particles get mass 0 (immovable), as in scripts/cloth.lua. Every
-- stick uses the square-root approximation unless approx = false: the paper's
-- cloth trick, and what the reference cloth does.
-- Both builders return { particles = ..., sticks = { {a = , b = , item = }, ... },
-- pinned = { particle, ... } } (stick records: see sticks.lua).
local options = require "options"
local sticks = require "sticks"

local cloth = {}

-- Lattice coordinates (u across, v down the cloth) to world space: "xy" hangs
-- in the x–y plane with v running down −y, as scripts/cloth.lua does; "xz"
-- lies flat with v along +z.
local function place(origin, plane, u, v)
  if plane == "xy" then return { origin[1] + u, origin[2] - v, origin[3] } end
  return { origin[1] + u, origin[2], origin[3] + v }
end

-- `pinned` is a list or a predicate; the builders check the list's entries,
-- which need the cloth's size.
local pinned_rule = options.custom {
  check = function(v)
    if type(v) == "table" or type(v) == "function" then return v end
    return nil, "expected a list or a function"
  end,
}

-- cloth.grid(w, opts): an nx × ny grid; particle (i, j), 1-based, sits at
-- origin + (i−1)·hx across and (j−1)·hy down (see place()).
--   nx, ny      particles across and down (whole, >= 2; ny defaults to nx)   16
--   spacing     distance between neighbours, m (> 0) — or give width/height  1/(nx−1)
--   width       total size across, m (> 0); hx = width/(nx−1)               1
--   height      total size down, m (> 0); hy = height/(ny−1)                 hy = hx
--   origin      {x, y, z} of particle (1, 1)                                 {0, 0, 0}
--   plane       "xy" (hanging, j runs down −y) or "xz" (flat, j along +z)    "xy"
--   mass        mass of each movable particle, kg (> 0)                      1
--   diagonal    one diagonal per quad, (i, j)–(i+1, j+1)                     true
--   shear       the other diagonal too, (i+1, j)–(i, j+1)                    false
--   bend        sticks skipping one particle, (i, j)–(i+2, j) and (i, j)–(i, j+2),
--               which resist folding                                         false
--   approx      square-root approximation                                    true
--   group       a w:group{...} for the sticks' pass count                    none
--   pinned      { {i, j}, ... } or function(i, j) -> bool: immovable particles  none
-- Returns { particles = [j][i], sticks = list, pinned = list, nx = , ny = }.
-- Particles and sticks are created in scripts/cloth.lua's order (rows, then
-- right, down and diagonal per particle), so the same options make the same
-- world, step for step.
local grid_spec = {
  nx = options.whole { min = 2, default = 16 },
  ny = options.whole { min = 2 },
  spacing = options.number { above = 0 },
  width = options.number { above = 0 },
  height = options.number { above = 0 },
  origin = options.vec3 { default = { 0, 0, 0 } },
  plane = options.one_of { values = { "xy", "xz" }, default = "xy" },
  mass = options.number { above = 0, default = 1 },
  diagonal = options.boolean { default = true },
  shear = options.boolean { default = false },
  bend = options.boolean { default = false },
  approx = options.boolean { default = true },
  group = options.group {},
  pinned = pinned_rule,
}

-- Turns o.pinned into is_pinned(key, ...): a user function gets the `...`
-- (its documented arguments); a list is checked entry by entry, `key_of(entry)`
-- giving the builder's key for it or nil when it is out of range.
local function pin_test(what, pinned, key_of, expected)
  if pinned == nil then return function() return false end end
  if type(pinned) == "function" then return function(_, ...) return pinned(...) and true or false end end
  local set = {}
  for n, entry in ipairs(pinned) do
    local key = key_of(entry)
    if key == nil then
      error(string.format("%s: option 'pinned' entry %d = %s: expected %s", what, n, options.show(entry), expected), 3)
    end
    set[key] = true
  end
  return function(key) return set[key] == true end
end

local function whole_in(v, n) return type(v) == "number" and v == math.floor(v) and v >= 1 and v <= n end

function cloth.grid(w, opts)
  options.world("cloth.grid", w)
  local o = options.check("cloth.grid", grid_spec, opts)
  if o.spacing and (o.width or o.height) then
    error("cloth.grid: give option 'spacing' or options 'width'/'height', not both", 2)
  end
  local nx, ny = o.nx, o.ny or o.nx
  local hx = o.spacing or (o.width or 1) / (nx - 1)
  local hy = o.spacing or (o.height and o.height / (ny - 1)) or hx
  local is_pinned = pin_test("cloth.grid", o.pinned, function(e)
    if type(e) == "table" and whole_in(e[1], nx) and whole_in(e[2], ny) then return (e[2] - 1) * nx + e[1] end
  end, string.format("{i, j} with i in 1..%d, j in 1..%d", nx, ny))

  local p, pinned = {}, {}
  for j = 1, ny do
    p[j] = {}
    for i = 1, nx do
      local fixed = is_pinned((j - 1) * nx + i, i, j)
      p[j][i] = w:particle { pos = place(o.origin, o.plane, (i - 1) * hx, (j - 1) * hy), mass = fixed and 0 or o.mass }
      if fixed then pinned[#pinned + 1] = p[j][i] end
    end
  end

  local list, so = {}, sticks.options(o)
  for j = 1, ny do
    for i = 1, nx do
      local a = p[j][i]
      if i < nx then sticks.add(w, list, a, p[j][i + 1], so) end
      if j < ny then sticks.add(w, list, a, p[j + 1][i], so) end
      if i < nx and j < ny then
        if o.diagonal then sticks.add(w, list, a, p[j + 1][i + 1], so) end
        if o.shear then sticks.add(w, list, p[j][i + 1], p[j + 1][i], so) end
      end
      if o.bend and i + 2 <= nx then sticks.add(w, list, a, p[j][i + 2], so) end
      if o.bend and j + 2 <= ny then sticks.add(w, list, a, p[j + 2][i], so) end
    end
  end
  return { particles = p, sticks = list, pinned = pinned, nx = nx, ny = ny }
end

-- cloth.from_mesh(w, vertices, triangles, opts): vertices = { {x, y, z}, ... },
-- triangles = { {a, b, c}, ... } (1-based vertex indices). One particle per
-- vertex, one stick per edge however many triangles share it.
--   mass      mass of each movable particle, kg (> 0)                         1
--   bend      for every interior edge (shared by two triangles), a stick between
--             the two vertices opposite it, which resists folding along it   false
--   approx    square-root approximation                                      true
--   group     a w:group{...} for the sticks' pass count                      none
--   pinned    { vertex index, ... } or function(k, x, y, z) -> bool           none
-- Returns { particles = list (vertex order), sticks = list (edges in order of
-- first appearance, then bend sticks), pinned = list }.
local mesh_spec = {
  mass = options.number { above = 0, default = 1 },
  bend = options.boolean { default = false },
  approx = options.boolean { default = true },
  group = options.group {},
  pinned = pinned_rule,
}

function cloth.from_mesh(w, vertices, triangles, opts)
  options.world("cloth.from_mesh", w)
  local o = options.check("cloth.from_mesh", mesh_spec, opts)
  if type(vertices) ~= "table" or type(triangles) ~= "table" then
    error("cloth.from_mesh: expected (w, vertices, triangles [, options]) with vertices and triangles lists", 2)
  end
  local n = #vertices
  local pos = {}
  for k = 1, n do
    pos[k] = options.vec3_value(vertices[k])
    if not pos[k] then
      error(string.format("cloth.from_mesh: vertex %d = %s: expected {x, y, z} of finite numbers", k,
        options.show(vertices[k])), 2)
    end
  end
  for t, tri in ipairs(triangles) do
    local ok = type(tri) == "table" and #tri == 3
    for c = 1, 3 do ok = ok and whole_in(tri[c], n) end
    ok = ok and tri[1] ~= tri[2] and tri[2] ~= tri[3] and tri[3] ~= tri[1]
    if not ok then
      error(string.format("cloth.from_mesh: triangle %d = %s: expected 3 different vertex indices in 1..%d", t,
        options.show(tri), n), 2)
    end
  end
  local is_pinned = pin_test("cloth.from_mesh", o.pinned, function(e)
    if whole_in(e, n) then return e end
  end, string.format("a vertex index in 1..%d", n))

  local p, pinned = {}, {}
  for k = 1, n do
    local fixed = is_pinned(k, k, pos[k][1], pos[k][2], pos[k][3])
    p[k] = w:particle { pos = pos[k], mass = fixed and 0 or o.mass }
    if fixed then pinned[#pinned + 1] = p[k] end
  end

  -- Each edge is joined once; the vertex opposite its first triangle is kept,
  -- so its second triangle yields the bend pair.
  local list, so = {}, sticks.options(o)
  local joined, opposite, bend_pairs = {}, {}, {}
  for _, tri in ipairs(triangles) do
    for c = 1, 3 do
      local a, b, across = tri[c], tri[c % 3 + 1], tri[(c + 1) % 3 + 1]
      local key = sticks.key(a, b)
      if not joined[key] then
        joined[key] = true
        opposite[key] = across
        sticks.add(w, list, p[a], p[b], so)
      elseif opposite[key] then
        bend_pairs[#bend_pairs + 1] = { opposite[key], across }
        opposite[key] = false  -- a third triangle on one edge adds no more
      end
    end
  end
  if o.bend then
    for _, pair in ipairs(bend_pairs) do
      local key = sticks.key(pair[1], pair[2])
      if not joined[key] then
        joined[key] = true
        sticks.add(w, list, p[pair[1]], p[pair[2]], so)
      end
    end
  end
  return { particles = p, sticks = list, pinned = pinned }
end

-- cloth.hex_mesh(opts): the paper's "hexagonal mesh of triangles": rows of
-- vertices `spacing` apart, every other row shifted by half a spacing and the
-- rows spacing·√3/2 apart, so every triangle is equilateral and every inner
-- vertex has six neighbours.
--   rows, cols  vertex rows and vertices per row (whole, >= 2)              10, 10
--   spacing     edge length, m (> 0)                                        0.1
--   origin      {x, y, z} of the first vertex                               {0, 0, 0}
--   plane       "xy" (rows run down −y) or "xz" (rows along +z), as cloth.grid  "xy"
-- Returns vertices, triangles (for cloth.from_mesh) and at, where at[r][c] is
-- the index of the vertex in row r, column c (for pinned lists):
-- rows·cols vertices and 2·(rows−1)·(cols−1) triangles.
local hex_spec = {
  rows = options.whole { min = 2, default = 10 },
  cols = options.whole { min = 2, default = 10 },
  spacing = options.number { above = 0, default = 0.1 },
  origin = options.vec3 { default = { 0, 0, 0 } },
  plane = options.one_of { values = { "xy", "xz" }, default = "xy" },
}

function cloth.hex_mesh(opts)
  local o = options.check("cloth.hex_mesh", hex_spec, opts)
  local s, rise = o.spacing, o.spacing * math.sqrt(3) / 2
  local vertices, at = {}, {}
  for r = 1, o.rows do
    at[r] = {}
    local shift = r % 2 == 0 and s / 2 or 0
    for c = 1, o.cols do
      vertices[#vertices + 1] = place(o.origin, o.plane, (c - 1) * s + shift, (r - 1) * rise)
      at[r][c] = #vertices
    end
  end
  -- Between rows r and r+1 each column step makes two triangles; which vertex
  -- of the next row is "below" depends on which of the two rows is shifted.
  local triangles = {}
  for r = 1, o.rows - 1 do
    local up, down = at[r], at[r + 1]
    for c = 1, o.cols - 1 do
      if r % 2 == 1 then  -- row r unshifted, row r+1 shifted right
        triangles[#triangles + 1] = { up[c], up[c + 1], down[c] }
        triangles[#triangles + 1] = { up[c + 1], down[c + 1], down[c] }
      else                -- row r shifted right, row r+1 unshifted
        triangles[#triangles + 1] = { up[c], down[c + 1], down[c] }
        triangles[#triangles + 1] = { up[c], up[c + 1], down[c + 1] }
      end
    end
  end
  return vertices, triangles, at
end

return cloth
