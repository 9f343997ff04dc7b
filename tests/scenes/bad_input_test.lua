-- Every documented error of the core API (docs/lua-api.md) and of the scene
-- library: each must be raised, say what was wrong (the text checked), and
-- point at the line of this file that made the bad call.
local cloth = require "cloth"
local rope = require "rope"
local plant = require "plant"

-- Wraps each expect_error(fn, text): checks that the message starts with this
-- file's name and a line number. (Kept outside expect_error so that a wrong
-- text is reported at the check's own line.)
local function here(message)
  expect(message:find("bad_input_test.lua:%d+: ") ~= nil, "file:line in " .. message):is_true()
  return message
end

-- The line it is called from, read off an error's position: scene scripts
-- have no debug library. (Levels: 1 pcall, 2 this function, 3 its caller.)
local function caller_line()
  local _, message = pcall(error, "", 3)
  return tonumber(message:match(":(%d+):"))
end

local function world_and_particles()
  local w = tether.world {}
  return w, w:particle { pos = { 0, 0, 0 } }, w:particle { pos = { 1, 0, 0 } }
end

test("the message names the line of the bad call", function()
  local w = tether.world {}
  local line = caller_line() + 1
  local message = expect_error(function() w:particle { pos = { 0, 0, 0 }, mass = -1 } end)
  expect(message:find("bad_input_test.lua:" .. line .. ":", 1, true) ~= nil, message):is_true()
  line = caller_line() + 1
  message = expect_error(function() cloth.grid(w, { nx = 1 }) end)
  expect(message:find("bad_input_test.lua:" .. line .. ":", 1, true) ~= nil, message):is_true()
end)

test("unknown parameters name the key, the value and the known keys", function()
  local w, a, b = world_and_particles()
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mas = 2 } end,
    "w:particle: parameter 'mas' = 2: unknown parameter"))
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mas = 2 } end, "known: pos, mass"))
  here(expect_error(function() w:stick(a, b, { rset = 1 }) end,
    "w:add('stick'): parameter 'rset' = 1: unknown parameter"))
  here(expect_error(function() tether.world { gravty = { 0, -1, 0 } } end, "tether.world: parameter 'gravty'"))
  here(expect_error(function() tether.world { gravty = 5 } end, "'gravty' = 5: unknown parameter"))
end)

test("wrong types are refused", function()
  local w, a, b = world_and_particles()
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mass = "heavy" } end,
    "parameter 'mass' = \"heavy\": expected a number"))
  here(expect_error(function() w:particle { pos = "here" } end, "parameter 'pos' = \"here\": expected {x, y, z}"))
  here(expect_error(function() w:particle { pos = { 0, 0 } } end, "component z is not a number"))
  here(expect_error(function() w:particle {} end, "missing parameter 'pos'"))
  here(expect_error(function() w:stick(a, b, { approx = 1 }) end, "parameter 'approx' = 1: expected true or false"))
  here(expect_error(function() tether.world { dt = "fast" } end, "parameter 'dt' = \"fast\": expected a number"))
  here(expect_error(function() tether.world { integrator = "stick" } end,
    "that is a constraint kind, not an integrator"))
end)

test("negative mass, NaN and infinite values are refused", function()
  local w = tether.world {}
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mass = -1 } end,
    "parameter 'mass' = -1: must be in [0, 1e+30]"))
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mass = 0 / 0 } end, "parameter 'mass'"))
  here(expect_error(function() w:particle { pos = { 0 / 0, 0, 0 } } end, "parameter 'pos'"))
  here(expect_error(function() w:particle { pos = { 0 / 0, 0, 0 } } end, "component x is not finite"))
  here(expect_error(function() w:particle { pos = { 0, math.huge, 0 } } end, "component y is not finite"))
  here(expect_error(function() w:particle { pos = { 0, 0, -math.huge } } end, "component z is not finite"))
  here(expect_error(function() w:particle { pos = { 0, 0, 0 }, mass = math.huge } end, "must be finite"))
  here(expect_error(function() tether.world { dt = 0 } end, "parameter 'dt' = 0: must be in"))
  here(expect_error(function() tether.world { damping = 2 } end, "parameter 'damping' = 2: must be in [0, 1]"))
end)

test("set_pos and set_vel refuse NaN and infinite coordinates", function()
  local w, a = world_and_particles()
  here(expect_error(function() w:set_pos(a, 0 / 0, 0, 0) end, "w:set_pos: x = "))
  here(expect_error(function() w:set_pos(a, 0 / 0, 0, 0) end, "must be finite"))
  here(expect_error(function() w:set_pos(a, 0, math.huge, 0) end, "w:set_pos: y = "))
  here(expect_error(function() w:set_vel(a, 0, 0, -math.huge) end, "w:set_vel: z = "))
  here(expect_error(function() w:set_pos(a, 0, "up", 0) end, "w:set_pos: y = \"up\": expected a number"))
  -- Finite as a double, infinite as the float it would be stored in.
  here(expect_error(function() w:set_pos(a, 1e300, 0, 0) end, "w:set_pos: x = 1e+300: must be in [-1e+30, 1e+30]"))
  here(expect_error(function() w:set_vel(a, 0, -1e31, 0) end, "w:set_vel: y = -1e+31: must be in [-1e+30, 1e+30]"))
  local x, y, z = w:pos(a)  -- a refused move changes nothing
  expect(x):eq(0); expect(y):eq(0); expect(z):eq(0)
end)

test("handles from another world, past the end, or not particles at all are refused", function()
  local w, a = world_and_particles()
  local other = tether.world {}
  local stranger = other:particle { pos = { 0, 1, 0 } }
  here(expect_error(function() w:pos(stranger) end, "belongs to world"))
  here(expect_error(function() w:stick(a, stranger) end,
    "w:add('stick'): parameter 'b': particle #1 belongs to world"))
  here(expect_error(function() w:particle_at(3) end, "w:particle_at: index 3 out of range 1..2"))
  here(expect_error(function() w:particle_at(0) end, "index 0 out of range"))
  here(expect_error(function() w:stick(a, 3) end, "parameter 'b': expected a particle from w:particle{...}, got 3"))
  here(expect_error(function() w:stick("a", a) end, "parameter 'a': expected a particle"))
  here(expect_error(function() w:stick(a, a) end, "a and b are the same particle"))
  here(expect_error(function() w:mass({}) end, "w:mass: expected a particle"))
  here(expect_error(function() w:stick(a, w:particle_at(2), { group = other:group { iterations = 1 } }) end,
    "the group belongs to another world"))
end)

test("unknown kinds say where they were looked for and what there is", function()
  local w, a = world_and_particles()
  local message = here(expect_error(function() w:add("spring", { a = a }) end, "unknown kind 'spring'"))
  expect(message:find("looked in", 1, true) ~= nil, message):is_true()
  expect(message:find("kinds available", 1, true) ~= nil, message):is_true()
  expect(message:find("stick", 1, true) ~= nil, "lists the stick kind: " .. message):is_true()
  here(expect_error(function() tether.world { integrator = "rk4" } end, "looked in"))
  here(expect_error(function() w:add("verlet", {}) end,
    "'verlet' is an integrator; choose it with tether.world{integrator = 'verlet'}"))
end)

test("iterations and step counts must be whole and in range", function()
  local w = tether.world {}
  here(expect_error(function() tether.world { iterations = 0 } end,
    "parameter 'iterations' = 0: must be in [1, 100000]"))
  here(expect_error(function() w:group { iterations = 0 } end, "w:group: parameter 'iterations' = 0"))
  here(expect_error(function() w:step(-1) end, "w:step: step count = -1: must be"))
  here(expect_error(function() w:step(1.5) end, "number has no integer representation"))
  here(expect_error(function() tether.world { iterations = 2.5 } end,
    "tether.world: parameter 'iterations' = 2.5: must be a whole number"))
  here(expect_error(function() w:group { iterations = 2.5 } end, "w:group: parameter 'iterations' = 2.5: must be a whole number"))
  expect(w:stats().steps, "refused steps ran nothing"):eq(0)
end)

test("library options: unknown names, bad values and bad first arguments", function()
  local w = tether.world {}
  here(expect_error(function() cloth.grid(w, { nn = 3 }) end,
    "cloth.grid: option 'nn' is unknown (value 3; known: approx, bend,"))
  here(expect_error(function() cloth.grid(w, { nx = 1.5 }) end,
    "cloth.grid: option 'nx' = 1.5: expected a whole number >= 2"))
  here(expect_error(function() cloth.grid(w, { plane = "yz" }) end,
    "cloth.grid: option 'plane' = \"yz\": expected \"xy\" or \"xz\""))
  here(expect_error(function() cloth.grid(w, { origin = { 0, 0 / 0, 0 } }) end, "cloth.grid: option 'origin' = {0, "))
  here(expect_error(function() cloth.grid(w, { mass = 0 }) end, "cloth.grid: option 'mass' = 0: must be > 0"))
  here(expect_error(function() cloth.grid(w, { spacing = 0.1, width = 1 }) end, "not both"))
  here(expect_error(function() cloth.grid(w, { nx = 4, pinned = { { 5, 1 } } }) end,
    "cloth.grid: option 'pinned' entry 1 = {5, 1}: expected {i, j} with i in 1..4"))
  here(expect_error(function() cloth.grid(w, { pinned = true }) end,
    "option 'pinned' = true: expected a list or a function"))
  here(expect_error(function() cloth.grid(w, { group = 1 }) end, "option 'group' = 1: expected a group"))
  here(expect_error(function() cloth.grid(w, 16) end, "cloth.grid: expected a table of options, got 16"))
  here(expect_error(function() cloth.grid({}, {}) end, "cloth.grid: expected a world from tether.world{...}"))
  here(expect_error(function() cloth.hex_mesh { rows = 1 } end, "cloth.hex_mesh: option 'rows' = 1"))
  here(expect_error(function() cloth.hex_mesh { spacing = -1 } end, "option 'spacing' = -1: must be > 0"))
  here(expect_error(function() rope.chain(w, { to = { 1, 0, 0 } }) end, "rope.chain: option 'from' is required"))
  here(expect_error(function() rope.chain(w, { from = { 0, 0, 0 }, to = { 0, 0, 0 } }) end,
    "'from' and 'to' are the same point"))
  here(expect_error(function() rope.chain(w, { from = { 0, 0, 0 }, to = { 1, 0, 0 }, links = 0 }) end,
    "option 'links' = 0: expected a whole number >= 1"))
  here(expect_error(function() rope.chain(w, { from = { 0, 0, 0 }, to = { 1, 0, 0 }, pin_start = "yes" }) end,
    "option 'pin_start' = \"yes\": expected true or false"))
  here(expect_error(function() plant.stem(w, { segments = 4, leaves = 4 }) end,
    "plant.stem: option 'leaves' = 4: at most"))
  here(expect_error(function() plant.stem(w, { hieght = 2 }) end, "plant.stem: option 'hieght' is unknown"))
  here(expect_error(function() plant.support_sticks(w, {}, { { 1, 2 } }) end,
    "plant.support_sticks: link 1 = {1, 2}: expected"))
  here(expect_error(function() plant.support_sticks(w, {}, {}, { approx = "no" }) end, "option 'approx' = \"no\""))
end)

test("from_mesh refuses bad vertices, triangles and pinned indices", function()
  local w = tether.world {}
  local quad = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 } }
  here(expect_error(function() cloth.from_mesh(w, quad, { { 1, 2, 5 } }) end,
    "cloth.from_mesh: triangle 1 = {1, 2, 5}: expected 3 different vertex indices in 1..4"))
  here(expect_error(function() cloth.from_mesh(w, quad, { { 1, 2, 3 }, { 1, 1, 4 } }) end, "triangle 2 = {1, 1, 4}"))
  here(expect_error(function() cloth.from_mesh(w, { { 0, 0, 0 }, { 1, 0 / 0, 0 } }, {}) end,
    "cloth.from_mesh: vertex 2 = {1, "))
  here(expect_error(function() cloth.from_mesh(w, quad, { { 1, 2, 3 } }, { pinned = { 7 } }) end,
    "option 'pinned' entry 1 = 7: expected a vertex index in 1..4"))
  here(expect_error(function() cloth.from_mesh(w, quad) end, "cloth.from_mesh: expected (w, vertices, triangles"))
  expect(w:count(), "nothing was built"):eq(0)
end)
