-- The reference cloth's 32×32 particles and sticks (its rest lengths) started
-- crumpled: folded flat onto itself like a map, layers of particles
-- coinciding; and balled up at random into a 5 cm clump. No collision keeps
-- the layers apart, so the cloth must simply come undone and hang as the
-- reference cloth hangs, without NaN and without pumping energy.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"

local n = 32
local h = 1 / (n - 1)

-- The reference cloth (scripts/cloth.lua) with particle (i, j) placed by
-- place(i, j) instead of at (i·h, −j·h, 0), its two top corners held there;
-- every rest length is the flat one.
local function crumpled(place)
  local w = tether.world { iterations = 8 }
  local p = {}
  for j = 0, n - 1 do
    for i = 0, n - 1 do
      local corner = j == 0 and (i == 0 or i == n - 1)
      p[j * n + i] = w:particle { pos = place(i, j), mass = corner and 0 or 1 }
    end
  end
  for j = 0, n - 1 do
    for i = 0, n - 1 do
      local a = p[j * n + i]
      if i < n - 1 then w:stick(a, p[j * n + i + 1], { rest = h }) end
      if j < n - 1 then w:stick(a, p[(j + 1) * n + i], { rest = h }) end
      if i < n - 1 and j < n - 1 then w:stick(a, p[(j + 1) * n + i + 1], { rest = h * math.sqrt(2) }) end
    end
  end
  return w
end

-- Folded in 4 across and 4 down, every fold flat: (i, j) goes to where the
-- folds take it in the first eighth by eighth panel, so every stick keeps
-- its length exactly and 16 layers of particles coincide (the held corners
-- included: both end up in the top left panel, a stick's length apart).
local function folded(i, j)
  local function fold(k)
    local panel, at = k // 8, k % 8
    return panel % 2 == 0 and at or 8 - at
  end
  return { fold(i) * h, -fold(j) * h, 0 }
end

local seed = 7
local function random()
  seed = (seed * 16807) % 2147483647
  return seed / 2147483647 - 0.5
end
-- The corners where the reference cloth holds them, the rest in the clump.
local function balled(i, j)
  if j == 0 and (i == 0 or i == n - 1) then return { i * h, 0, 0 } end
  return { 0.5 + 0.05 * random(), -0.5 + 0.05 * random(), 0.05 * random() }
end

-- The reference cloth itself, for what "hangs as the reference cloth" means.
local reference = measure.run(tether.load("scripts/cloth.lua"), 600)

test("a cloth folded flat onto itself comes undone and hangs like the reference", function()
  local f = measure.run(crumpled(folded), 600)
  measure.print("folded in 4 by 4, 16 layers", f)
  measure.print("the reference cloth", reference)
  measure.expect_stable(f, 1e-3)
  expect(f.final.rms_stretch, "rms stretch against the reference's"):lt(2 * reference.final.rms_stretch)
end)

-- Balled up, most sticks start far from their lengths: resolving them in the
-- first steps becomes velocity (Verlet cannot tell it from motion), a
-- one-off gain of a few times the scale; after that the energy only falls.
test("a cloth balled up at random unfolds without exploding", function()
  local f = measure.run(crumpled(balled), 600, { from = 60 })
  measure.print("balled into a 5 cm clump", f)
  measure.expect_stable(f, 1e-3)
  expect(f.injected, "energy the first second's unfolding gave, fraction of the scale"):lt(10)
  expect(f.final.rms_stretch, "rms stretch against the reference's"):lt(2 * reference.final.rms_stretch)
end)
