-- Two embedded cubes meeting off-centre in zero gravity
-- (scripts/body_collision.lua): contacts push both bodies, weighted by their
-- masses (1 kg and 2 kg), with friction, and total linear momentum across the
-- collision is kept to 1e-5 relative.
local function momentum(w)
  local m = { 0, 0, 0 }
  for i = 1, w:count() do
    local p = w:particle_at(i)
    local vx, vy, vz = w:vel(p)
    local mass = w:mass(p)
    m[1], m[2], m[3] = m[1] + mass * vx, m[2] + mass * vy, m[3] + mass * vz
  end
  return m
end

test("a body-body collision keeps total momentum to 1e-5 relative", function()
  local w = tether.load("scripts/body_collision.lua", { speed = 3 })
  local before, after, steps = nil, nil, 0
  local last = momentum(w)
  while not after and steps < 120 do
    w:step()
    steps = steps + 1
    local touching = w:stats().contacts > 0
    if touching and not before then before = last end
    if before and not touching then after = momentum(w) end
    last = momentum(w)
  end
  expect(before ~= nil, "the bodies met"):is_true()
  expect(after ~= nil, "and parted"):is_true()
  local d = math.sqrt((after[1] - before[1]) ^ 2 + (after[2] - before[2]) ^ 2 + (after[3] - before[3]) ^ 2)
  expect(d / 3, "relative change of total momentum"):lt(1e-5)
  -- Something was exchanged: the 2 kg body, still before, now moves along x.
  local vx = 0
  for i = 5, 8 do
    local v = w:vel(w:particle_at(i))
    vx = vx + v / 4
  end
  expect(vx, "the struck body's velocity along x, m/s"):gt(0.5)
end)
