-- The reference cloth (scripts/cloth.lua) at its defaults: N = 32, 8 iterations.
test("reference cloth hangs below its corners with RMS stretch under 0.2 after 600 steps", function()
  local w = tether.load("scripts/cloth.lua")
  w:step(600)
  local s = w:stats()
  expect(s.has_nan):is_false()
  expect(s.particles):eq(32 * 32)
  expect(s.constraints.stick):eq(31 * 32 * 2 + 31 * 31)
  expect(s.rms_stretch, "rms stretch"):lt(0.2)
  local highest = -math.huge
  for i = 1, w:count() do
    local p = w:particle_at(i)
    if w:mass(p) > 0 then
      local _, y = w:pos(p)
      highest = math.max(highest, y)
    end
  end
  expect(highest, "highest movable particle y"):lt(0)
end)

test("the held corners never move", function()
  local w = tether.load("scripts/cloth.lua", { n = 8 })
  w:step(100)
  local x, y, z = w:pos(w:particle_at(8))
  expect(x):eq(1); expect(y):eq(0); expect(z):eq(0)
end)
