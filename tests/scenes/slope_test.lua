-- A body on a 20° slope (scripts/slope.lua), tan 20° = 0.36: with μ = 0.5 it
-- stays (moves under 1 mm in 5 s), with μ = 0.1 it slides, accelerating at
-- g (sin 20° − 0.1 cos 20°) = 2.43 m/s².
local function centre(w)
  local c = { 0, 0, 0 }
  for i = w:count() - 3, w:count() do
    local x, y, z = w:pos(w:particle_at(i))
    c[1], c[2], c[3] = c[1] + x / 4, c[2] + y / 4, c[3] + z / 4
  end
  return c
end

local function moved(shape, friction, steps)
  local w = tether.load("scripts/slope.lua", { shape = shape, friction = friction })
  local start = centre(w)
  w:step(steps)
  local c = centre(w)
  expect(w:stats().has_nan):is_false()
  return math.sqrt((c[1] - start[1]) ^ 2 + (c[2] - start[2]) ^ 2 + (c[3] - start[3]) ^ 2)
end

for _, shape in ipairs { "cube", "tetra" } do
  test(shape .. " with mu = 0.5 stays on the 20 degree slope: under 1 mm in 5 s", function()
    expect(moved(shape, 0.5, 300), "distance moved, m"):lt(0.001)
  end)
  test(shape .. " with mu = 0.1 slides down the 20 degree slope: 1.2 m in 1 s", function()
    expect(moved(shape, 0.1, 60), "distance moved, m"):near(0.5 * 9.81 * (math.sin(math.rad(20)) - 0.1 * math.cos(math.rad(20))), 0.1)
  end)
end
