-- The vocabulary of scene tests (`tether test`): test(name, fn) declares a
-- case; expect(value) checks it and, on failure, reports the values and the
-- line of the check; expect_error(fn, text) checks that fn raises an error
-- whose message contains text. Returns the runner the host calls.
local cases = {}

function test(name, fn)
  assert(type(name) == "string" and type(fn) == "function", "test(name, function() ... end)")
  cases[#cases + 1] = { name = name, fn = fn }
end

local function fail(fmt, ...)
  error(string.format(fmt, ...), 3)
end

local function show(v)
  if type(v) == "number" then return string.format("%.9g", v) end
  if type(v) == "string" then return string.format("%q", v) end
  return tostring(v)
end

local Expect = {}
Expect.__index = Expect

function expect(value, label)
  return setmetatable({ value = value, label = label and (label .. ": ") or "" }, Expect)
end

local function number(self, what)
  if type(self.value) ~= "number" then fail("%sexpected a number for %s, got %s", self.label, what, show(self.value)) end
  return self.value
end

function Expect:near(expected, tolerance)
  local v = number(self, "near")
  if not (math.abs(v - expected) <= tolerance) then
    fail("%sexpected %s within %s of %s (off by %s)", self.label, show(v), show(tolerance), show(expected),
      show(math.abs(v - expected)))
  end
  return self
end

local comparisons = {
  lt = { "<", function(a, b) return a < b end }, le = { "<=", function(a, b) return a <= b end },
  gt = { ">", function(a, b) return a > b end }, ge = { ">=", function(a, b) return a >= b end },
}
for name, c in pairs(comparisons) do
  Expect[name] = function(self, bound)
    local v = number(self, name)
    if not c[2](v, bound) then fail("%sexpected %s %s %s", self.label, show(v), c[1], show(bound)) end
    return self
  end
end

function Expect:eq(expected)
  if self.value ~= expected then fail("%sexpected %s == %s", self.label, show(self.value), show(expected)) end
  return self
end

function Expect:is_true()
  if self.value ~= true then fail("%sexpected true, got %s", self.label, show(self.value)) end
  return self
end

function Expect:is_false()
  if self.value ~= false then fail("%sexpected false, got %s", self.label, show(self.value)) end
  return self
end

function Expect:finite()
  local v = number(self, "finite")
  if v ~= v or v == math.huge or v == -math.huge then fail("%sexpected a finite number, got %s", self.label, show(v)) end
  return self
end

function expect_error(fn, text)
  local ok, message = pcall(fn)
  if ok then fail("expected an error containing %s, but none was raised", show(text)) end
  message = tostring(message)
  if text and not message:find(text, 1, true) then
    fail("expected an error containing %s, got %s", show(text), show(message))
  end
  return message
end

-- Runs the cases, printing a line for each as it ends; returns their
-- results { name =, ok =, message =, ms = } in order (a result without a
-- name is about the file itself). explain(message) is the host's: it names
-- the memory limit in a memory error (which Lua raises without calling a
-- message handler).
return function(file, explain)
  local results = {}
  for _, case in ipairs(cases) do
    local start = os.clock()
    local ok, message = xpcall(case.fn, function(m) return tostring(m) end)
    if not ok then message = explain(tostring(message)) end
    local ms = (os.clock() - start) * 1000
    if ok then
      print(string.format("ok    %s: %s (%.0f ms)", file, case.name, ms))
    else
      print(string.format("FAIL  %s: %s\n      %s", file, case.name, message))
    end
    results[#results + 1] = { name = case.name, ok = ok, message = not ok and message or nil, ms = ms }
  end
  if #cases == 0 then
    results[1] = { ok = false, message = "no test(...) cases in this file", ms = 0 }
    print(string.format("FAIL  %s: %s", file, results[1].message))
  end
  return results
end
