-- 50 bodies dropped on the terrain (scripts/pile.lua, 8192 triangles): after
-- they settle none has gone into the terrain by 1% of its size, none is below
-- it, and the same scene run twice ends bit for bit the same.
package.path = "tests/scenes/lib/?.lua;" .. package.path
local surface = require "surface"
local size = 0.3

test("a pile of 50 bodies on the terrain settles without sinking into it", function()
  local w = tether.load("scripts/pile.lua", { count = 50, size = size })
  w:step(540)
  local deepest = 0
  for _ = 1, 60 do
    w:step()
    deepest = math.max(deepest, w:stats().max_penetration)
  end
  local s = w:stats()
  expect(s.has_nan):is_false()
  expect(deepest, "deepest contact over the last second, m"):lt(0.01 * size)
  expect(s.kinetic_energy / 50, "kinetic energy per body after 10 s, J"):lt(2e-3)
  local height = surface.of(tether.load_obj("shapes/meshes/terrain.obj"))
  local first = w:count() - 50 * 4
  for b = 0, 49 do
    local c = { 0, 0, 0 }
    for k = 1, 4 do
      local x, y, z = w:pos(w:particle_at(first + 4 * b + k))
      c[1], c[2], c[3] = c[1] + x / 4, c[2] + y / 4, c[3] + z / 4
    end
    expect(c[2] - height(c[1], c[3]), "body " .. b .. "'s centre above the terrain, m"):gt(0.05)
  end
end)

test("the pile is deterministic: two runs end in the same positions", function()
  local function run()
    local w = tether.load("scripts/pile.lua", { count = 12 })
    w:step(120)
    local out = {}
    for i = 1, w:count() do out[i] = { w:pos(w:particle_at(i)) } end
    return out
  end
  local a, b = run(), run()
  for i = 1, #a do
    for c = 1, 3 do
      if a[i][c] ~= b[i][c] then expect(b[i][c], "particle " .. i):eq(a[i][c]) end
    end
  end
end)
