-- Scene scripts run sandboxed (docs/lua-api.md, "Sandbox and limits"): what
-- could run programs, load native code, reach into the interpreter or write
-- outside the allowed directories is refused with a message saying so;
-- reading files and requiring the scene library work as ever. (Writing
-- where it is allowed, --allow-write, --unsafe and the limits are checked
-- from outside, by tests/cli/sandbox_test.py.)
local refusal = "is not available to scene scripts (the tether command sandboxes scene scripts; --unsafe lifts this)"

test("running programs, native code and the debug library are refused", function()
  expect_error(function() os.execute("true") end, "os.execute " .. refusal)
  expect_error(function() io.popen("true") end, "io.popen " .. refusal)
  expect_error(function() package.loadlib("libc.so.6", "puts") end, "package.loadlib " .. refusal)
  expect_error(function() return debug.getinfo(1) end, "debug.getinfo " .. refusal)
  expect_error(function() return debug.sethook end, "debug.sethook " .. refusal)
  expect_error(function() return require("debug").getregistry() end, "debug.getregistry " .. refusal)
  expect_error(function() os.exit(0) end, "os.exit " .. refusal)
  expect_error(function() os.tmpname() end, "os.tmpname " .. refusal)
  expect_error(function() io.tmpfile() end, "io.tmpfile " .. refusal)
end)

test("C modules are not searched for", function()
  expect(package.cpath):eq("")
  local message = expect_error(function() require "tether_no_such_module" end, "module 'tether_no_such_module' not found")
  expect(message:find(".so", 1, true), "no C library tried: " .. message):eq(nil)
end)

test("chunks load as source text only", function()
  local bytecode = string.dump(function() return 42 end)
  local f, why = load(bytecode)
  expect(f):eq(nil)
  expect(why:find("attempt to load a binary chunk", 1, true) ~= nil, why):is_true()
  f, why = load(bytecode, "chunk", "b")  -- asking for binary mode does not help
  expect(f):eq(nil)
  expect(load("return 6 * 7")()):eq(42)
  expect(select("#", load("return 1, 2, 3")())):eq(3)
end)

test("writing outside the current directory is refused, reading is not", function()
  expect_error(function() io.open("/tmp/tether_sandbox_test_refused.txt", "w") end,
    "io.open: writing '/tmp/tether_sandbox_test_refused.txt' is refused: scripts may write only below ")
  expect_error(function() io.open("../tether_sandbox_test.txt", "a") end, "is refused")
  expect_error(function() io.open("/etc/hostname", "r+") end, "is refused")
  expect_error(function() io.output("/tmp/tether_sandbox_test_refused.txt") end, "io.output: writing")
  expect_error(function() os.remove("/tmp/tether_sandbox_test_refused.txt") end, "os.remove: writing")
  expect_error(function() os.rename("scripts/cloth.lua", "/tmp/cloth.lua") end, "os.rename: writing '/tmp/cloth.lua'")
  local f = assert(io.open("scripts/cloth.lua", "r"))
  expect(f:read("l")):eq("-- The reference cloth: N×N particles spaced 1/(N−1) m hanging in the x–y")
  f:close()
  local lines = 0
  for _ in io.lines("scripts/cloth.lua") do lines = lines + 1 end
  expect(lines):gt(10)
end)

test("the scene library and tether.load still work", function()
  local cloth = require "cloth"
  local w = tether.world {}
  cloth.grid(w, { nx = 3 })
  expect(w:count()):eq(9)
  expect(tether.load("scripts/cloth.lua", { n = 4 }):count()):eq(16)
  expect(dofile("scripts/lib/sticks.lua").key(2, 1)):eq(1 << 32 | 2)
end)
