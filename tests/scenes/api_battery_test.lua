-- Every function of the Lua API, and every argument of each, fed every kind
-- of wrong value: other types, NaN and infinities, negative, zero and
-- fractional numbers, strings, tables (empty, short, containing themselves),
-- functions, coroutines, foreign userdata, handles of another world and of a
-- closed one. Each call must either accept the value (where it is valid) or
-- raise an error that names the function and points at this file's line;
-- none may crash the host. bad_input_test.lua checks the exact messages.
local other = tether.world {}
local foreign = other:particle { pos = { 0, 0, 0 } }
local closed = tether.world {}
local stale = closed:particle { pos = { 0, 0, 0 } }
getmetatable(closed).__gc(closed)  -- closed by hand: its handles are stale

local selfish = {}
selfish[1], selfish.x = selfish, selfish

-- name → value; nil is kept by name, as tables cannot hold it.
local values = {
  { "nil", nil }, { "false", false }, { "true", true }, { "0", 0 }, { "-1", -1 }, { "1.5", 1.5 },
  { "nan", 0 / 0 }, { "inf", math.huge }, { "-inf", -math.huge }, { "mininteger", math.mininteger },
  { "1e300", 1e300 }, { "string", "text" }, { "empty string", "" }, { "{}", {} }, { "{1, 2}", { 1, 2 } },
  { "{nan, 0, 0}", { 0 / 0, 0, 0 } }, { "self-containing table", selfish }, { "function", print },
  { "coroutine", coroutine.create(print) }, { "io.stdout", io.stdout }, { "foreign particle", foreign },
  { "stale particle", stale }, { "other world", other }, { "closed world", closed },
}

local function site(name, call, accepts)
  local set = {}
  for _, v in ipairs(accepts or {}) do set[v] = true end
  return { name = name, call = call, accepts = set }
end

-- Each site makes its own fresh world, so accepted calls cannot disturb the next.
local function fresh()
  local w = tether.world {}
  local a, b = w:particle { pos = { 0, 0, 0 } }, w:particle { pos = { 1, 0, 0 } }
  return w, a, b, w:stick(a, b)
end

local sites = {
  site("tether.world", function(v) return tether.world(v) end, { "nil", "{}" }),
  site("tether.world", function(v) return tether.world { gravity = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { dt = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { iterations = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { threads = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { integrator = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { solver = v } end, { "nil" }),
  site("tether.world", function(v) return tether.world { watchdog = v } end, { "nil", "false", "true" }),
  site("tether.world", function(v) return tether.world { damping = v } end, { "nil", "0" }),
  site("load", function(v) return tether.load(v) end),
  site("load", function(v) return tether.load("scripts/cloth.lua", v) end, { "nil", "{}", "{1, 2}",
    "{nan, 0, 0}", "self-containing table" }),  -- any table: what args mean is the scene's business
  site("w:particle", function(v) local w = fresh() return w:particle(v) end),
  site("w:particle", function(v) local w = fresh() return w:particle { pos = v } end),
  site("w:particle", function(v) local w = fresh() return w:particle { pos = { 0, 0, 0 }, mass = v } end,
    { "nil", "0", "1.5" }),
  site("w:group", function(v) local w = fresh() return w:group(v) end),
  site("w:group", function(v) local w = fresh() return w:group { iterations = v } end),
  site("add", function(v) local w = fresh() return w:add(v, {}) end),
  site("w:add", function(v) local w, a = fresh() return w:add("pin", v) end),
  site("w:add('pin')", function(v) local w = fresh() return w:add("pin", { p = v }) end),
  site("w:add('box_world')", function(v) local w = fresh() return w:add("box_world", { min = v }) end, { "nil" }),
  site("w:add('plane')", function(v) local w = fresh() return w:add("plane", { offset = v }) end, { "nil", "0", "-1",
    "1.5", "mininteger" }),
  site("w:add('stick')", function(v) local w, _, b = fresh() return w:stick(v, b) end),
  site("w:add('stick')", function(v) local w, a = fresh() return w:stick(a, v) end),
  site("stick", function(v) local w, a, b = fresh() return w:stick(a, b, v) end, { "nil", "{}" }),
  site("w:add('stick')", function(v) local w, a, b = fresh() return w:stick(a, b, { rest = v }) end,
    { "nil", "0", "1.5" }),
  site("w:add('stick')", function(v) local w, a, b = fresh() return w:stick(a, b, { approx = v }) end,
    { "nil", "false", "true" }),
  site("w:add('stick')", function(v) local w, a, b = fresh() return w:stick(a, b, { compliance = v }) end,
    { "nil", "0", "1.5" }),
  site("w:add('stick')", function(v) local w, a, b = fresh() return w:stick(a, b, { group = v }) end, { "nil" }),
  site("set", function(v) local w = fresh() return w:set(v, {}) end),
  site("set", function(v) local w, _, _, s = fresh() return w:set(s, v) end, { "{}" }),
  site("w:set('stick')", function(v) local w, _, _, s = fresh() return w:set(s, { rest = v }) end,
    { "nil", "0", "1.5" }),
  site("step", function(v) local w = fresh() return w:step(v) end, { "nil", "0" }),
  site("w:pos", function(v) local w = fresh() return w:pos(v) end),
  site("w:vel", function(v) local w = fresh() return w:vel(v) end),
  site("w:mass", function(v) local w = fresh() return w:mass(v) end),
  site("w:set_pos", function(v) local w, a = fresh() return w:set_pos(v, 0, 0, 0) end),
  site("w:set_pos", function(v) local w, a = fresh() return w:set_pos(a, v, 0, 0) end, { "0", "-1", "1.5",
    "mininteger" }),
  site("w:set_vel", function(v) local w, a = fresh() return w:set_vel(a, 0, 0, v) end, { "0", "-1", "1.5",
    "mininteger" }),
  site("particle_at", function(v) local w = fresh() return w:particle_at(v) end),
  -- Any method called on something that is not an open world.
  site("'count'", function(v) local w = fresh() return w.count(v) end, { "other world" }),
  site("'stats'", function(v) local w = fresh() return w.stats(v) end, { "other world" }),
  site("'state_hash'", function(v) local w = fresh() return w.state_hash(v) end, { "other world" }),
  site("step", function(v) local w = fresh() return w.step(v) end, { "other world" }),
}

test("every API function refuses every wrong value with its name and this line, and accepts the right ones", function()
  local calls, refused = 0, 0
  for _, s in ipairs(sites) do
    for _, entry in ipairs(values) do
      local label, value = entry[1], entry[2]
      local ok, message = pcall(s.call, value)
      calls = calls + 1
      if s.accepts[label] then
        expect(ok, s.name .. " accepts " .. label .. ": " .. tostring(message)):is_true()
      else
        refused = refused + 1
        expect(ok, s.name .. " refuses " .. label):is_false()
        message = tostring(message)
        expect(message:find("api_battery_test.lua:%d+: ") ~= nil, "file:line in: " .. message):is_true()
        expect(message:find(s.name, 1, true) ~= nil, s.name .. " named in: " .. message):is_true()
      end
    end
  end
  print(string.format("  %d calls at %d sites: %d refused, %d accepted", calls, #sites, refused, calls - refused))
end)

test("handles: a stale or foreign one is refused by every method that takes one", function()
  local w = fresh()
  for _, method in ipairs { "pos", "vel", "mass" } do
    expect_error(function() w[method](w, foreign) end, "belongs to world")
    expect_error(function() w[method](w, stale) end, "belongs to world")
  end
  expect_error(function() return closed:count() end, "the world is closed: its __gc has run")
  expect(tostring(closed):match("^tether%.world#%d+ %(closed%)$") ~= nil, "a closed world still describes itself"):is_true()
  expect(stale.index, "a stale handle still knows its index"):eq(1)
  expect(foreign == stale, "handles of different worlds differ"):is_false()
  getmetatable(closed).__gc(closed)  -- closing twice is harmless
end)

test("missing files are errors that name the file", function()
  expect_error(function() tether.load("no/such/scene.lua") end, "cannot open no/such/scene.lua")
  expect_error(function() require "no_such_scene_module" end, "module 'no_such_scene_module' not found")
  expect_error(function() dofile("no/such/file.lua") end, "cannot open no/such/file.lua")
  local f, why = io.open("no/such/file.txt")
  expect(f):eq(nil)
  expect(why:find("no/such/file.txt", 1, true) ~= nil, why):is_true()
end)
