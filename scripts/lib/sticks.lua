-- sticks: the stick records every builder returns. The core's stick handle
-- cannot tell which particles it joins, so each builder keeps, per stick,
--   { a = particle, b = particle, item = <handle from w:stick> }
-- and plant.support_sticks reads those records (or plain {a, b} edges) to find
-- which particles are already connected.
local sticks = {}

-- An order-free key for the pair (a, b) of particles (or particle indices), for
-- "is this pair already joined?" sets.
function sticks.key(a, b)
  local i = type(a) == "number" and a or a.index
  local j = type(b) == "number" and b or b.index
  if i > j then i, j = j, i end
  return i << 32 | j
end

-- The options table every w:stick call of one builder shares: approx, group.
function sticks.options(o)
  return { approx = o.approx, group = o.group }
end

-- Adds a stick between particles a and b to world w and appends its record to
-- list; stick_options comes from sticks.options. Returns the record.
function sticks.add(w, list, a, b, stick_options)
  local record = { a = a, b = b, item = w:stick(a, b, stick_options) }
  list[#list + 1] = record
  return record
end

return sticks
