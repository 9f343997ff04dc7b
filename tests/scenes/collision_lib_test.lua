-- The collision API's promises at the Lua surface: tether.load_obj reads the
-- shipped meshes and names file, line and reason for a bad one; collision.*
-- and hull_vertex refuse bad input with the caller's line, the option and
-- the value; w:stats() reads contacts back.
-- Scratch files go below the working directory: the only place a
-- sandboxed scene test may write (os.tmpname is not available to it).
local scratch_count = 0
local function scratch_path()
  scratch_count = scratch_count + 1
  return string.format(".collision_lib_test_%d_%d.tmp", os.time(), scratch_count)
end
local body = require "body"
local collision = require "collision"

test("tether.load_obj reads the shipped meshes", function()
  local v, t = tether.load_obj("shapes/meshes/bowl.obj")
  expect(#v):eq(241)
  expect(#t):eq(456)
  expect(#t[1]):eq(3)
  expect(t[1][1]):eq(1)
  local _, terrain = tether.load_obj("shapes/meshes/terrain.obj")
  expect(#terrain):eq(8192)
end)

test("tether.load_obj names the file, the line and the reason", function()
  expect_error(function() tether.load_obj("no/such.obj") end, "tether.load_obj: no/such.obj: cannot open")
  local path = scratch_path()
  local f = assert(io.open(path, "w"))
  f:write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
  f:close()
  local message = expect_error(function() tether.load_obj(path) end, path .. ":4: face reference '7': vertex 7 is out of range")
  expect(message:find("collision_lib_test.lua:%d+:") ~= nil, "the caller's line in " .. message):is_true()
  os.remove(path)
end)

test("collision functions refuse bad options at the caller's line", function()
  local w = tether.world {}
  expect_error(function() collision.box(w, {}) end, "collision.box: option 'size' is required")
  expect_error(function() collision.box(w, { size = { 1, 0, 1 } }) end, "extents must be > 0")
  expect_error(function() collision.box(w, { size = { 1, 1, 1 }, axis = { 0, 0, 0 } }) end, "option 'axis' = {0, 0, 0}: must not be zero")
  local message = expect_error(function() collision.sphere(w, { radius = 1, colour = "red" }) end,
    "collision.sphere: option 'colour' is unknown")
  expect(message:find("collision_lib_test.lua:%d+:") ~= nil, "the caller's line in " .. message):is_true()
  expect_error(function() collision.cube(w, {}) end, "collision.cube: expected a body from body.tetra")
  expect_error(function() collision.mesh(w, { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 } }, { { 1, 2, 4 } }) end,
    "collision.mesh: triangle 1 = {1, 2, 4}: expected 3 vertex indices in 1..3")
  expect_error(function() collision.cloth(w, {}) end, "collision.cloth: expected a cloth")
end)

test("hull_vertex refuses what cannot be a blend, naming the reason", function()
  local w = tether.world {}
  local a = w:particle { pos = { 0, 0, 0 } }
  local b = w:particle { pos = { 1, 0, 0 } }
  expect_error(function() w:add("hull_vertex", { a = a, b = b, c = a, d = a, body = 1, at = { 0.5, 0.3, 0 } }) end,
    "w:add('hull_vertex'): hull_vertex: 'at' (0.5, 0.3, 0) is 0.3 m off the line of its 2 different particles")
  expect_error(function() w:add("hull_vertex", { a = a, b = b, c = a, d = a, body = 1, wa = 0.5, wb = 0.4 }) end,
    "weights wa..wd sum to 0.9")
  expect_error(function() w:add("hull_vertex", { a = a, b = a, c = a, d = a, body = 2.5 }) end,
    "body = 2.5: must be a whole number")
  expect_error(function() w:add("hull_vertex", { a = a, b = a, c = a, d = a }) end, "missing parameter 'body'")
end)

test("w:stats() reads contacts back: a body resting on a box", function()
  local w = tether.world {}
  collision.box(w, { size = { 4, 0.2, 4 }, center = { 0, -0.1, 0 } })
  local b = body.tetra(w, { center = { 0, 0.2, 0 }, size = 0.3 })
  local shape = collision.cube(w, b)
  expect(shape.bodies):eq(1)
  expect(#shape.items):eq(8)
  w:step(120)
  local s = w:stats()
  expect(s.contacts, "contacts"):ge(4)
  expect(s.max_penetration, "max_penetration, m"):lt(1e-4)
  expect(s.colliders.hull_vertex, "hull_vertex items"):eq(16)
end)
