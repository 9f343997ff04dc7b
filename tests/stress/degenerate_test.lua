-- Degenerate sticks: ends that coincide, rest length zero, and a stick
-- longer than the box_world it lives in.
package.path = "tests/stress/?.lua;" .. package.path
local measure = require "measure"

-- The distance between two particles.
local function distance(w, a, b)
  local ax, ay, az = w:pos(a)
  local bx, by, bz = w:pos(b)
  return math.sqrt((bx - ax) ^ 2 + (by - ay) ^ 2 + (bz - az) ^ 2)
end

-- A stick of r > 0 between coincident ends has no direction to push along;
-- the stick plugin separates them (along x* or +x), so the stick is
-- satisfied from the first step on instead of staying violated for good.
test("coincident particles joined by sticks separate to their rest lengths", function()
  for _, approx in ipairs { false, true } do
    local w = tether.world { gravity = { 0, 0, 0 } }
    local pairs_ = {}
    for k = 1, 8 do
      local at = { k, 0, 0 }
      local a, b = w:particle { pos = at }, w:particle { pos = at }
      w:stick(a, b, { rest = 0.25, approx = approx })
      pairs_[k] = { a, b }
    end
    local f = measure.run(w, 120, { from = 1 })
    measure.print("8 coincident pairs, rest 0.25, approx " .. tostring(approx), f)
    measure.expect_stable(f, 1e-6)
    for k, p in ipairs(pairs_) do expect(distance(w, p[1], p[2]), "pair " .. k .. " length"):near(0.25, 1e-5) end
  end
end)

-- Ten particles born at one point, joined into a chain below a held one.
-- Gravity gives the first stick a direction (down) and each next one the
-- opposite (the ends meet from above and below), so born exactly at a point
-- the chain folds into a vertical zig-zag: an exact equilibrium, every link
-- at its length. Born 1 mm apart at random, it unfolds and hangs.
local function chain_from_a_point(scatter)
  local w = tether.world {}
  local top = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local seed, previous = 1, top
  local function jitter()
    seed = (seed * 16807) % 2147483647
    return scatter * (seed / 2147483647 - 0.5)
  end
  for _ = 1, 10 do
    local p = w:particle { pos = { jitter(), jitter(), jitter() } }
    w:stick(previous, p, { rest = 0.1, approx = false })
    previous = p
  end
  return w, top, previous
end

test("a chain born at a single point ends with every link at its length", function()
  for _, scatter in ipairs { 0, 1e-3 } do
    local w, top, free_end = chain_from_a_point(scatter)
    local f = measure.run(w, 1200, { from = 30 })
    measure.print(string.format("chain of 10 born within %g m of a point", scatter), f)
    print(string.format("    free end %.3g m from the held one", distance(w, top, free_end)))
    -- Links snapping taut move the energy estimate by up to ~0.6% of the scale.
    measure.expect_stable(f, 0.01)
    -- A 10-link chain built hanging straight keeps 2-3% at 8 passes, dt 1/60.
    expect(f.final.max_stretch, "stretch at the end"):lt(0.05)
    if scatter > 0 then expect(distance(w, top, free_end), "unfolded: end 1 m below the top"):near(1, 0.05) end
  end
end)

-- Rest length zero pulls a chain spread out along x into its held end; with
-- its ends together a zero-length stick is satisfied and left alone.
test("a chain of zero rest length collapses into its held end", function()
  local w = tether.world {}
  local top = w:particle { pos = { 0, 0, 0 }, mass = 0 }
  local previous = top
  for k = 1, 10 do
    local p = w:particle { pos = { 0.1 * k, 0, 0 } }
    w:stick(previous, p, { rest = 0 })
    previous = p
  end
  local f = measure.run(w, 600, { from = 60 })  -- the collapse rings for about a second
  measure.print("chain of 10 sticks of rest length 0", f)
  measure.expect_stable(f, 1e-3)
  -- The residual of a zero-length stick is its length, m: gravity's pull
  -- against 8 passes leaves a millimetre or two.
  expect(f.final.max_stretch, "longest stick, m"):lt(0.005)
  expect(distance(w, top, previous), "free end from the held one, m"):lt(0.05)
end)

-- A 100 m stick in a 2 m box: each pass the stick pushes its ends out and
-- the box clamps them back. The fight must settle, not pump energy.
test("a stick longer than the world settles against the walls", function()
  for _, approx in ipairs { false, true } do
    local w = tether.world {}
    w:add("box_world", { min = { -1, -1, -1 }, max = { 1, 1, 1 } })
    local a = w:particle { pos = { -0.5, 0, 0 } }
    local b = w:particle { pos = { 0.5, 0, 0 } }
    w:stick(a, b, { rest = 100, approx = approx })
    local f = measure.run(w, 600, { from = 30 })
    measure.print("100 m stick in a 2 m box, approx " .. tostring(approx), f)
    measure.expect_stable(f, 1e-6)
    expect(distance(w, a, b), "ends as far apart as the box allows"):ge(2 - 1e-6)
    expect(f.final.max_stretch, "stretch: what the box leaves, 1 - 2/100 at least"):le(1 - 2 / 100 + 1e-6)
    for _, p in ipairs { a, b } do
      local x, y, z = w:pos(p)
      expect(math.max(math.abs(x), math.abs(y), math.abs(z)), "inside the box"):le(1)
    end
  end
end)

-- A 50 m chain of 500 links laid out straight through the same 2 m box: all
-- but its first two metres start outside. The box takes them in without the
-- move becoming velocity (box_world clamps x* as well), and the chain folds up.
test("a chain longer than the world, started mostly outside it, folds up inside", function()
  local rope = require "rope"
  local w = tether.world {}
  w:add("box_world", { min = { -1, -1, -1 }, max = { 1, 1, 1 } })
  rope.chain(w, { from = { -1, 0.5, 0 }, to = { 49, 0.5, 0 }, links = 500, pin_start = false })
  -- Piled up at the wall, its sticks start violated: they spread it in the first second.
  local f = measure.run(w, 600, { from = 60 })
  measure.print("50 m chain through a 2 m box", f)
  measure.expect_stable(f, 0.01)
  local outside = 0
  for i = 1, w:count() do
    local x, y, z = w:pos(w:particle_at(i))
    if math.max(math.abs(x), math.abs(y), math.abs(z)) > 1 then outside = outside + 1 end
  end
  expect(outside, "particles outside the box"):eq(0)
end)
