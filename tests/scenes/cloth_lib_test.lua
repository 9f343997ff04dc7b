-- The cloth library (scripts/lib/cloth.lua) and the flat reference cloth
-- (scripts/drop_cloth.lua). Counts are exact; positions of immovable
-- particles are compared exactly, since nothing may move them at all.
local cloth = require "cloth"

local function stick_count(w) return w:stats().constraints.stick or 0 end

local function distance(w, a, b)
  local ax, ay, az = w:pos(a)
  local bx, by, bz = w:pos(b)
  return math.sqrt((ax - bx) ^ 2 + (ay - by) ^ 2 + (az - bz) ^ 2)
end

test("cloth.grid makes nx·ny particles and the sticks each option asks for", function()
  local nx, ny = 5, 4
  local structural = (nx - 1) * ny + nx * (ny - 1)  -- right and lower neighbours
  local quads = (nx - 1) * (ny - 1)
  local bend = (nx - 2) * ny + nx * (ny - 2)        -- skip-one along rows and columns
  local cases = {
    { {}, structural + quads },
    { { diagonal = false }, structural },
    { { shear = true }, structural + 2 * quads },
    { { diagonal = false, bend = true }, structural + bend },
    { { shear = true, bend = true }, structural + 2 * quads + bend },
  }
  for _, case in ipairs(cases) do
    local w = tether.world {}
    local opts = case[1]
    opts.nx, opts.ny = nx, ny
    local c = cloth.grid(w, opts)
    expect(w:count(), "particles"):eq(nx * ny)
    expect(#c.particles, "rows"):eq(ny)
    expect(#c.particles[1], "columns"):eq(nx)
    expect(#c.sticks, "stick records"):eq(case[2])
    expect(stick_count(w), "sticks in the world"):eq(case[2])
  end
end)

test("cloth.grid spacing, width/height and plane place the particles", function()
  local w = tether.world {}
  local c = cloth.grid(w, { nx = 3, ny = 5, width = 2, height = 1, origin = { 1, 2, 3 }, plane = "xz" })
  local x, y, z = w:pos(c.particles[5][3])          -- the far corner: origin + (width, 0, height)
  expect(x):near(3, 1e-6); expect(y):near(2, 1e-6); expect(z):near(4, 1e-6)
  local h = cloth.grid(w, { nx = 4, spacing = 0.25 })  -- "xy": rows run down −y; ny defaults to nx
  x, y, z = w:pos(h.particles[4][4])
  expect(x):near(0.75, 1e-6); expect(y):near(-0.75, 1e-6); expect(z):eq(0)
end)

test("cloth.grid with the reference settings is scripts/cloth.lua, step for step", function()
  local n = 8
  local reference = tether.load("scripts/cloth.lua", { n = n })
  local w = tether.world { gravity = { 0, -9.81, 0 }, dt = 1 / 60, iterations = 8 }
  cloth.grid(w, { nx = n, spacing = 1 / (n - 1), pinned = { { 1, 1 }, { n, 1 } } })
  reference:step(100)
  w:step(100)
  expect(w:count()):eq(reference:count())
  expect(stick_count(w)):eq(stick_count(reference))
  -- Same particles, same sticks in the same order: the same float operations.
  for i = 1, w:count() do
    local ax, ay, az = w:pos(w:particle_at(i))
    local bx, by, bz = reference:pos(reference:particle_at(i))
    expect(ax):eq(bx); expect(ay):eq(by); expect(az):eq(bz)
  end
end)

test("pinned particles never move: grid (list and function) and from_mesh", function()
  local w = tether.world {}
  local listed = cloth.grid(w, { nx = 6, pinned = { { 1, 1 }, { 6, 1 } } })
  local by_function = cloth.grid(w, { nx = 6, origin = { 2, 0, 0 }, pinned = function(i, j) return j == 1 and i % 2 == 1 end })
  local v, t, at = cloth.hex_mesh { rows = 6, cols = 6, origin = { 4, 0, 0 } }
  local mesh = cloth.from_mesh(w, v, t, { pinned = { at[1][1], at[1][6] } })
  expect(#listed.pinned):eq(2)
  expect(#by_function.pinned):eq(3)
  expect(#mesh.pinned):eq(2)
  local all = {}
  for _, c in ipairs { listed, by_function, mesh } do
    for _, p in ipairs(c.pinned) do
      local x, y, z = w:pos(p)
      all[#all + 1] = { p = p, x = x, y = y, z = z }
      expect(w:mass(p)):eq(0)
    end
  end
  w:step(200)
  for _, r in ipairs(all) do
    local x, y, z = w:pos(r.p)
    expect(x):eq(r.x); expect(y):eq(r.y); expect(z):eq(r.z)
  end
  local _, y = w:pos(listed.particles[6][3])
  expect(y, "a free particle fell"):lt(-0.5)
end)

test("cloth.from_mesh joins a shared edge once: a two-triangle quad has 5 sticks, 6 with bend", function()
  local quad = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }
  local triangles = { { 1, 2, 3 }, { 1, 3, 4 } }
  local w = tether.world {}
  local plain = cloth.from_mesh(w, quad, triangles)
  expect(#plain.particles):eq(4)
  expect(#plain.sticks):eq(5)
  local bent = cloth.from_mesh(w, quad, triangles, { bend = true })
  expect(#bent.sticks):eq(6)
  -- The bend stick joins the vertices opposite the shared edge 1–3: 2 and 4.
  local last = bent.sticks[6]
  expect(last.a.index - bent.particles[1].index + 1):eq(2)
  expect(last.b.index - bent.particles[1].index + 1):eq(4)
  expect(stick_count(w)):eq(11)
end)

test("cloth.hex_mesh: rows·cols vertices, 2(rows−1)(cols−1) equilateral triangles, edge and bend counts", function()
  for _, size in ipairs { { 4, 5 }, { 7, 3 }, { 2, 2 } } do
    local rows, cols, s = size[1], size[2], 0.1
    local v, t, at = cloth.hex_mesh { rows = rows, cols = cols, spacing = s }
    expect(#v):eq(rows * cols)
    expect(#t):eq(2 * (rows - 1) * (cols - 1))
    expect(at[rows][cols]):eq(rows * cols)
    -- Edges: along each row, plus 2·cols − 1 between consecutive rows; the
    -- boundary ones are the first and last rows and the two zig-zag sides.
    local edges = rows * (cols - 1) + (rows - 1) * (2 * cols - 1)
    local interior = edges - 2 * (cols - 1) - 2 * (rows - 1)
    local w = tether.world {}
    local plain = cloth.from_mesh(w, v, t)
    expect(#plain.sticks, "edges"):eq(edges)
    for _, stick in ipairs(plain.sticks) do
      expect(distance(w, stick.a, stick.b), "edge length"):near(s, 1e-6)  -- float positions: ~1e-8
    end
    local bent = cloth.from_mesh(w, v, t, { bend = true })
    expect(#bent.sticks - edges, "bend sticks"):eq(interior)
    for k = edges + 1, #bent.sticks do  -- across two equilateral triangles: √3·s
      expect(distance(w, bent.sticks[k].a, bent.sticks[k].b), "bend length"):near(math.sqrt(3) * s, 1e-6)
    end
  end
end)

test("drop_cloth (flat reference cloth) falls and hangs finite after 600 steps at its defaults", function()
  local w = tether.load("scripts/drop_cloth.lua")
  local n = 32
  expect(w:count()):eq(n * n)
  expect(stick_count(w)):eq((n - 1) * n * 2 + (n - 1) * (n - 1))
  local _, y0 = w:pos(w:particle_at(n * n))
  expect(y0, "starts flat at y = 0"):eq(0)
  w:step(600)
  local s = w:stats()
  print(string.format("      drop_cloth N=32, 600 steps: RMS stretch %.4f, max %.4f", s.rms_stretch, s.max_stretch))
  expect(s.has_nan):is_false()
  for i = 1, w:count() do
    local x, y, z = w:pos(w:particle_at(i))
    expect(x):finite(); expect(y):finite(); expect(z):finite()
  end
  -- The far edge swings below the held one (it hangs, ~1 m down at rest).
  local _, y = w:pos(w:particle_at(n * n))
  expect(y, "far corner y"):lt(-0.5)
  -- Same bound as the hanging reference cloth's test (RMS 0.12 there, 0.13 here).
  expect(s.rms_stretch, "rms stretch"):lt(0.2)
  local x, y1, z = w:pos(w:particle_at(n))
  expect(x):eq(1); expect(y1):eq(0); expect(z):eq(0)
end)

test("group = w:group{iterations = 1} gives a cloth its own pass count", function()
  -- The paper relaxes cloth once per step. Against the world's 8 passes, one
  -- pass leaves a hanging 16×16 cloth clearly more stretched (measured RMS
  -- 0.036 with 8 passes, 0.158 with 1, after 300 steps): a factor 2 is safe.
  local function rms(group_iterations)
    local w = tether.world { iterations = 8 }
    local group = group_iterations and w:group { iterations = group_iterations } or nil
    cloth.grid(w, { nx = 16, pinned = { { 1, 1 }, { 16, 1 } }, group = group })
    w:step(300)
    return w:stats().rms_stretch
  end
  local own, world = rms(1), rms(nil)
  expect(own, "rms stretch with 1 pass"):gt(2 * world)
end)
