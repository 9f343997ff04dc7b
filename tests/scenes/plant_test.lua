-- plant.support_sticks and plant.stem: the paper's plants, which bend when
-- pushed and spring back because of sticks between particles that share a
-- neighbour.
local plant = require "plant"

local function distance_to(w, p, x0, y0, z0)
  local x, y, z = w:pos(p)
  return math.sqrt((x - x0) ^ 2 + (y - y0) ^ 2 + (z - z0) ^ 2)
end

test("support_sticks joins every two particles that share a neighbour, once", function()
  local w = tether.world {}
  local p = {}
  for k = 1, 4 do p[k] = w:particle { pos = { k, 0, 0 } } end
  -- A path 1–2–3–4 (edges given by index): 1–3 share 2, 2–4 share 3.
  local path = plant.support_sticks(w, p, { { 1, 2 }, { 2, 3 }, { 3, 4 } })
  expect(#path):eq(2)
  -- A closed square given as particles: each corner's two neighbours are the
  -- opposite pair, so the two diagonals — each found twice, added once.
  local q = {}
  for k = 1, 4 do q[k] = w:particle { pos = { k % 2, k > 2 and 1 or 0, 1 } } end
  local ring = plant.support_sticks(w, nil, { { q[1], q[2] }, { q[2], q[4] }, { q[4], q[3] }, { q[3], q[1] } })
  expect(#ring):eq(2)
  -- A full triangle has no pair left to join; a repeated edge counts once.
  expect(#plant.support_sticks(w, p, { { 1, 2 }, { 2, 3 }, { 3, 1 }, { 2, 1 } })):eq(0)
  expect(w:stats().constraints.stick):eq(4)
end)

test("support sticks make a ladder without diagonals stand instead of folding over", function()
  -- A vertical ladder, 5 rungs 0.1 m apart, the lowest held: rails and rungs
  -- alone are a mechanism (a stack of parallelograms), support sticks brace
  -- every cell both ways. Push the top sideways at 1 m/s and watch 5 s.
  local function top_shift(with_support)
    local w = tether.world {}
    local p, edges = {}, {}
    for k = 0, 4 do
      p[#p + 1] = w:particle { pos = { 0, 0.1 * k, 0 }, mass = k == 0 and 0 or 1 }
      p[#p + 1] = w:particle { pos = { 0.1, 0.1 * k, 0 }, mass = k == 0 and 0 or 1 }
      edges[#edges + 1] = { #p - 1, #p }
      if k > 0 then
        edges[#edges + 1] = { #p - 3, #p - 1 }
        edges[#edges + 1] = { #p - 2, #p }
      end
    end
    for _, e in ipairs(edges) do w:stick(p[e[1]], p[e[2]]) end
    if with_support then plant.support_sticks(w, p, edges) end
    w:set_vel(p[#p], 1, 0, 0)
    w:step(300)
    expect(w:stats().has_nan):is_false()
    return distance_to(w, p[#p], 0.1, 0.4, 0)
  end
  local braced, floppy = top_shift(true), top_shift(false)
  -- Folded over, the top ends ~0.8 m off (the ladder falls flat to the side);
  -- braced, it shakes off the push (measured 2e-5 m off after 5 s); 5 cm
  -- separates the two by far.
  expect(floppy, "top shift without support sticks"):gt(0.2)
  expect(braced, "top shift with support sticks"):lt(0.05)
end)

-- Bends plant.stem's tip `offset` m along `axis` (1 = x, 3 = z) by holding it
-- there, at rest, for 30 steps, then lets go: returns the distance of the tip
-- to its rest position when released and the largest over the last 2 s of
-- 10 s. No damping: only the relaxation's own losses settle it.
local function bend_and_release(axis, offset)
  local w = tether.world { iterations = 8 }
  local p = plant.stem(w, { base = { 0, 0, 0 }, height = 1 })
  w:step(300)  -- sags ~2 mm under its own weight, then keeps within ~0.3 mm
  local rx, ry, rz = w:pos(p.tip)
  local held = { rx, ry, rz }
  held[axis] = held[axis] + offset
  for _ = 1, 30 do
    w:set_pos(p.tip, held[1], held[2], held[3])
    w:set_vel(p.tip, 0, 0, 0)
    w:step(1)
  end
  local released = distance_to(w, p.tip, rx, ry, rz)
  local late = 0
  for s = 1, 600 do
    w:step(1)
    if s > 480 then late = math.max(late, distance_to(w, p.tip, rx, ry, rz)) end
  end
  expect(w:stats().has_nan):is_false()
  return released, late
end

test("a stem bent sideways (along x, then z) and released springs back toward upright", function()
  for _, axis in ipairs { 1, 3 } do
    local released, late = bend_and_release(axis, 0.3)
    -- Held 0.3 m over at the top of a 1 m stem (~17°); the tip pulls back a
    -- little each step, so it is 0.27–0.29 m off when let go.
    expect(released, "tip offset when released"):gt(0.2)
    -- 8–10 s later it sways within 4 % of that (measured 0.011 and 0.006 m);
    -- 20 % leaves room for a different phase of the last swing.
    expect(late, "largest tip offset in the last 2 s"):lt(0.2 * released)
  end
end)

test("plant.stem: parts, the immovable root and support sticks", function()
  local w = tether.world {}
  local segments, leaves = 8, 4
  local p = plant.stem(w, { segments = segments, leaves = leaves })
  -- 3 rails × (segments + 1) levels, one tip, one particle per leaf.
  expect(#p.particles):eq(3 * (segments + 1) + 1 + leaves)
  expect(#p.pinned, "two lowest levels"):eq(6)
  -- Rungs 3 per level, rails 3 per segment, 3 to the tip, 2 per leaf.
  expect(#p.sticks):eq(3 * (segments + 1) + 3 * segments + 3 + 2 * leaves)
  expect(#p.support):gt(#p.sticks)
  for _, s in ipairs(p.support) do
    expect(w:mass(s.a) + w:mass(s.b), "a support stick moves something"):gt(0)
  end
  local _, y = w:pos(p.tip)
  expect(y, "the tip stands above the top level"):gt(1)
end)
