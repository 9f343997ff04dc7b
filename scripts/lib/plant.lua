-- plant: the paper's plants — "support sticks between strategically chosen
-- couples of vertices sharing a neighbor" turn a floppy mesh of sticks into
-- something that bends and springs back. plant.support_sticks adds them to
-- any structure; plant.stem builds a small plant with them.
--
--   local plant = require "plant"
--   local p = plant.stem(w, { base = { 0, 0, 0 }, height = 1, leaves = 4 })
--   -- p.tip: the top particle; p.support: the support sticks added
local options = require "options"
local sticks = require "sticks"

local plant = {}

-- plant.support_sticks(w, particles, links, opts): for every particle, joins
-- every two of its neighbours not already joined. `links` lists the existing
-- connections, each a stick record {a = particle, b = particle} (what the
-- library's builders return in `sticks`) or an edge {i, j} whose entries are
-- particles or indices into `particles` (a list; may be nil if no indices are
-- used). A pair of immovable particles is skipped: nothing could move.
--   approx   square-root approximation (as everywhere in the library)        true
--   group    a w:group{...} for the sticks' pass count                       none
-- Returns the list of support stick records added, in a fixed order.
local support_spec = {
  approx = options.boolean { default = true },
  group = options.group {},
}

function plant.support_sticks(w, particles, links, opts)
  options.world("plant.support_sticks", w)
  local o = options.check("plant.support_sticks", support_spec, opts)
  if type(links) ~= "table" then
    error("plant.support_sticks: expected (w, particles, links [, options]) with links a list", 2)
  end
  local function resolve(v)
    if type(v) == "userdata" then return v end
    if type(particles) == "table" and math.type(v) == "integer" then return particles[v] end
  end

  -- Neighbour lists in order of first appearance, so the result is the same
  -- on every run (pairs() order is not).
  local joined, neighbours, order = {}, {}, {}
  local function connect(a, b)
    for _, p in ipairs { a, b } do
      if not neighbours[p.index] then
        neighbours[p.index] = {}
        order[#order + 1] = p.index
      end
    end
    local na, nb = neighbours[a.index], neighbours[b.index]
    na[#na + 1], nb[#nb + 1] = b, a
  end
  for n, link in ipairs(links) do
    local a, b
    if type(link) == "table" then a, b = resolve(link.a or link[1]), resolve(link.b or link[2]) end
    if not a or not b then
      error(string.format("plant.support_sticks: link %d = %s: expected a stick record {a = , b = } or an edge {i, j}"
        .. " of particles or indices into particles", n, options.show(link)), 2)
    end
    local key = sticks.key(a, b)
    if not joined[key] and a.index ~= b.index then
      joined[key] = true
      connect(a, b)
    end
  end

  local added, so = {}, sticks.options(o)
  for _, centre in ipairs(order) do
    local nb = neighbours[centre]
    for x = 1, #nb - 1 do
      for y = x + 1, #nb do
        local a, b = nb[x], nb[y]
        local key = sticks.key(a, b)
        if not joined[key] and (w:mass(a) > 0 or w:mass(b) > 0) then
          joined[key] = true
          sticks.add(w, added, a, b, so)
        end
      end
    end
  end
  return added
end

-- plant.stem(w, opts): a stem standing up +y — three rails around the base
-- point (a triangle `width` on a side, level by level), joined at each level
-- by a triangle rung, a tip particle on top — with leaves (a triangle on a
-- rail segment, pointing out and 40° up, going round the stem) and support
-- sticks over all of it. Rails and rungs alone fold like a paper lantern; the
-- support sticks brace each face both ways and join every rail node to the
-- next but one, and it is they that make the stem stand and spring back.
-- Why three rails: a flat two-rail strip is stiff only in its own plane; all
-- its support sticks lie in that plane and resist a small sideways bend not at
-- all, to first order, so a push out of the plane topples it.
-- Why the two lowest levels are immovable (the root): with a few relaxation
-- passes per step, a stem held at one level only is too soft at its foot to
-- carry its own weight and falls over.
--   base         {x, y, z} of the foot (the middle of the lowest level)         {0, 0, 0}
--   height       from the foot to the top level, m (> 0)                        1
--   segments     levels − 1 (whole, >= 2)                                       8
--   width        side of the stem's triangular section, m (> 0)                 height/8
--   leaves       number of leaves (whole, 0 … segments − 1)                     4
--   leaf_length  m (> 0)                                                        height/4
--   mass         mass of each movable particle, kg (> 0)                        1
--   approx, group  as for support_sticks, for all the plant's sticks           true, none
-- Returns { particles = list, sticks = list (rails, rungs, tip, leaves),
-- support = list (the support sticks), tip = particle, pinned = list }.
local stem_spec = {
  base = options.vec3 { default = { 0, 0, 0 } },
  height = options.number { above = 0, default = 1 },
  segments = options.whole { min = 2, default = 8 },
  width = options.number { above = 0 },
  leaves = options.whole { min = 0, default = 4 },
  leaf_length = options.number { above = 0 },
  mass = options.number { above = 0, default = 1 },
  approx = options.boolean { default = true },
  group = options.group {},
}

function plant.stem(w, opts)
  options.world("plant.stem", w)
  local o = options.check("plant.stem", stem_spec, opts)
  local n = o.segments
  if o.leaves > n - 1 then
    error(string.format("plant.stem: option 'leaves' = %d: at most segments − 1 = %d", o.leaves, n - 1), 2)
  end
  local width, leaf = o.width or o.height / 8, o.leaf_length or o.height / 4
  local bx, by, bz = o.base[1], o.base[2], o.base[3]
  local particles, pinned, list, so = {}, {}, {}, sticks.options(o)
  local function particle(x, y, z, fixed)
    local p = w:particle { pos = { x, y, z }, mass = fixed and 0 or o.mass }
    particles[#particles + 1] = p
    if fixed then pinned[#pinned + 1] = p end
    return p
  end

  -- Rail r sits at angle[r] around the axis, width/√3 from it.
  local radius, angle = width / math.sqrt(3), {}
  for r = 1, 3 do angle[r] = math.rad(90 + 120 * (r - 1)) end
  local rails = { {}, {}, {} }  -- rails[r][k + 1]: rail r at level k
  for k = 0, n do
    local y = by + k * o.height / n
    for r = 1, 3 do
      rails[r][k + 1] = particle(bx + radius * math.cos(angle[r]), y, bz + radius * math.sin(angle[r]), k <= 1)
    end
    for r = 1, 3 do
      sticks.add(w, list, rails[r][k + 1], rails[r % 3 + 1][k + 1], so)
      if k > 0 then sticks.add(w, list, rails[r][k], rails[r][k + 1], so) end
    end
  end
  local tip = particle(bx, by + o.height + width, bz, false)
  for r = 1, 3 do sticks.add(w, list, rails[r][n + 1], tip, so) end

  -- Leaves spread over the upper 70 % of the stem.
  local up, out = leaf * math.sin(math.rad(40)), leaf * math.cos(math.rad(40))
  for i = 1, o.leaves do
    local r = (i - 1) % 3 + 1
    local k = math.max(1, math.min(n - 1, math.floor(n * (0.3 + 0.6 * (i - 1) / math.max(o.leaves - 1, 1)))))
    local root, next_up = rails[r][k + 1], rails[r][k + 2]
    local x, y, z = w:pos(root)
    local leaf_tip = particle(x + out * math.cos(angle[r]), y + up, z + out * math.sin(angle[r]), false)
    sticks.add(w, list, root, leaf_tip, so)
    sticks.add(w, list, next_up, leaf_tip, so)
  end

  local support = plant.support_sticks(w, particles, list, so)
  return { particles = particles, sticks = list, support = support, tip = tip, pinned = pinned }
end

return plant
