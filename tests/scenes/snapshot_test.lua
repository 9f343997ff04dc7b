-- tether.snapshot and tether.camera from scenes: a PNG of the size asked
-- for, the same bytes for the same scene, the scene's camera used until it
-- is reset, and every bad option a clear error at the calling line.
-- Scratch files go below the working directory: the only place a
-- sandboxed scene test may write (os.tmpname is not available to it).
local scratch_count = 0
local function scratch_path()
  scratch_count = scratch_count + 1
  return string.format(".snapshot_test_%d_%d.tmp", os.time(), scratch_count)
end

-- The PNG signature and IHDR's width and height (big-endian, from byte 17).
local function png_size(path)
  local f = assert(io.open(path, "rb"))
  local bytes = f:read("a")
  f:close()
  expect(bytes:sub(1, 8), "PNG signature"):eq("\137PNG\r\n\26\n")
  expect(bytes:sub(13, 16), "first chunk"):eq("IHDR")
  local w, h = string.unpack(">I4I4", bytes, 17)
  return w, h, bytes
end

local function snapshot_bytes(options)
  local path = scratch_path()
  tether.snapshot(path, options)
  local _, _, bytes = png_size(path)
  os.remove(path)
  return bytes
end

local function hanging_cloth(steps)
  local w = tether.load("scripts/cloth.lua", { n = 12 })
  w:step(steps)
  return w
end

-- First, while this file's Lua state has made no world yet.
test("a snapshot needs a world", function()
  expect_error(function() tether.snapshot(scratch_path()) end,
    "tether.snapshot: no world to show (create one with tether.world{...}, or pass world = w)")
end)

test("a snapshot is a PNG of the size asked for, 960x540 by default", function()
  hanging_cloth(10)
  local path = scratch_path()
  tether.snapshot(path)
  local w, h = png_size(path)
  expect(w):eq(960); expect(h):eq(540)
  tether.snapshot(path, { size = "320x200", panel = false })
  w, h = png_size(path)
  expect(w):eq(320); expect(h):eq(200)
  os.remove(path)
end)

test("the same scene gives the same bytes; a step later it does not", function()
  local a = snapshot_bytes { world = hanging_cloth(20), size = "320x180", name = "cloth" }
  local b = snapshot_bytes { world = hanging_cloth(20), size = "320x180", name = "cloth" }
  local c = snapshot_bytes { world = hanging_cloth(21), size = "320x180", name = "cloth" }
  expect(a == b, "identical bytes"):is_true()
  expect(a == c, "a step later"):is_false()
end)

test("the scene's camera is used until tether.camera() resets it", function()
  local w = hanging_cloth(5)
  local function picture(camera) return snapshot_bytes { world = w, size = "320x180", camera = camera } end
  local front = { eye = { 0.5, -0.5, 3 }, target = { 0.5, -0.5, 0 }, fov = 30 }
  local fitted = picture()
  tether.camera(front)
  local chosen, again = picture(), picture()
  tether.camera()
  local refitted, per_call = picture(), picture(front)
  expect(chosen == fitted, "the chosen camera changes the picture"):is_false()
  expect(chosen == again, "and keeps it"):is_true()
  expect(refitted == fitted, "reset: fitted again"):is_true()
  expect(per_call == chosen, "a camera option is the same camera"):is_true()
end)

test("a measured ms_per_step is shown; without one the picture does not vary", function()
  local w = hanging_cloth(1)
  local plain = snapshot_bytes { world = w, size = "480x270" }
  local timed = snapshot_bytes { world = w, size = "480x270", ms_per_step = 0.25 }
  expect(plain == timed, "the timing row differs"):is_false()
end)

test("bad options are errors that say what and where", function()
  local w = hanging_cloth(0)
  local path = scratch_path()
  -- The message starts at this file and a line (the call's, inside fails).
  local function fails(options, text)
    local message = expect_error(function() tether.snapshot(path, options) end, text)
    expect(message:find("snapshot_test.lua:%d+:") ~= nil, message):is_true()
  end
  fails({ size = "12x" }, "tether.snapshot: parameter 'size' = \"12x\": expected WIDTHxHEIGHT, e.g. 960x540")
  fails({ size = "10x10" }, "parameter 'size' = \"10x10\": each side must be 16 to 8192 pixels")
  fails({ size = 640 }, "tether.snapshot: parameter 'size' = 640: expected a string")
  fails({ sise = "640x480" }, "tether.snapshot: parameter 'sise' = \"640x480\": unknown parameter (known: panel, ms_per_step, world, size, camera, name)")
  fails({ world = 5 }, "tether.snapshot: parameter 'world' = 5: expected a world from tether.world{...}")
  fails({ panel = "yes" }, "tether.snapshot: parameter 'panel' = \"yes\": expected true or false")
  fails({ ms_per_step = -1 }, "parameter 'ms_per_step' = -1: must be in [0, 1e+09]")
  fails({ camera = { eye = { 0, 0, 1 } } }, "tether.snapshot: camera: missing parameter 'target'")
  fails({ camera = { eye = { 0, 0, 1 }, target = { 0, 0, 1 } } }, "tether.snapshot: camera: the eye is at the target")
  expect_error(function() tether.snapshot("/no/such/dir/x.png", { world = w }) end,
    "tether.snapshot: cannot write '/no/such/dir/x.png': No such file or directory")
  expect_error(function() tether.snapshot() end, "bad argument #1 to 'snapshot'")
  expect_error(function() tether.camera { eye = { 0, 0, 1 }, target = { 0, 0, 0 }, up = { 0, 0, 1 } } end,
    "tether.camera: up is along the view direction")
  expect_error(function() tether.camera { eye = { 0, 0, 1 }, target = { 0, 0, 0 }, fov = 180 } end,
    "tether.camera: parameter 'fov' = 180: must be in [1, 179]")
  os.remove(path)
end)
