-- Run by lua_module_test.py in the stock lua5.4 interpreter, with LUA_CPATH
-- naming the built tether.so:  lua5.4 tests/sdk/module_check.lua
-- Each check raises on failure; at the end it prints what the Python side
-- compares with `tether run --json` and the layout.
local tether = require "tether"

local function check(ok, what) if not ok then error("check failed: " .. what, 2) end end

check(type(tether) == "table" and _G.tether == tether, "require returns the module and sets the global")
for _, name in ipairs { "world", "load" } do check(type(tether[name]) == "function", "tether." .. name) end
check(type(tether.args) == "table" and next(tether.args) == nil, "tether.args is an empty table")

-- The scene library is found relative to the module, like `cloth`.
local cloth_file = package.searchpath("cloth", package.path)
check(cloth_file ~= nil, "the scene library is on package.path")

-- Errors are Lua errors naming this file and line, never a crash.
local ok, message = pcall(function() tether.world {}:particle { pos = { 0, 0 } } end)
check(not ok and message:find("module_check.lua:%d+: w:particle: parameter 'pos'") ~= nil, message)
ok, message = pcall(function() tether.world {}:add("no_such_kind", {}) end)
check(not ok and message:find("unknown kind 'no_such_kind'", 1, true) ~= nil, message)
local looked_in = message:match("looked in: (.-); kinds available")

-- TETHER_PLUGIN_PATH is honoured: the test plugins' good_kind loads.
local w = tether.world {}
local p = w:particle { pos = { 0, 0, 0 } }
local item = w:add("good_kind", { a = p, k = 2 })
check(tostring(item):find("good_kind", 1, true) ~= nil, "good_kind item")

-- Worlds are collected (and plugins' kinds outlive them) without a crash.
for _ = 1, 50 do tether.world {}:add("plane", {}) end
collectgarbage()

-- A scene through tether.load, with arguments, as in `tether run`.
local rope = tether.load("scripts/rope.lua", { links = 30, damping = 0.01 })
rope:step(400)
local s = rope:stats()
print(string.format("stats %.9g %.9g %.9g %.9g %d", s.kinetic_energy, s.potential_energy, s.max_stretch,
  s.rms_stretch, s.particles))
print("cloth " .. cloth_file)
print("looked_in " .. looked_in)
print("version " .. tether.version)
