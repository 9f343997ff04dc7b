-- options: checks the options table of a library function, so a typo or a bad
-- value stops the scene at the caller's line instead of building something
-- quietly wrong. Errors read like the core's:
--   scene.lua:7: cloth.grid: option 'nn' is unknown (value 3; known: approx, ...)
--   scene.lua:7: cloth.grid: option 'nx' = 1.5: expected a whole number >= 2
--
--   local o = options.check("cloth.grid", spec, opts)
--
-- A spec maps each option name to a rule made by one of the constructors below;
-- each takes {default = v} (used when the option is absent) or
-- {required = true}. options.check returns a new table holding every option of
-- the spec, defaults filled in; vectors come back as {x, y, z} arrays.
local options = {}

-- Values in messages: strings quoted, short lists spelled out ({0, 1}).
local function show(v)
  if type(v) == "string" then return string.format("%q", v) end
  if type(v) == "table" and #v > 0 and #v <= 4 then
    local parts = {}
    for k = 1, #v do parts[k] = type(v[k]) == "table" and "{...}" or tostring(v[k]) end
    return "{" .. table.concat(parts, ", ") .. "}"
  end
  return tostring(v)
end
options.show = show

local function finite(v) return type(v) == "number" and v == v and v ~= math.huge and v ~= -math.huge end
options.finite = finite

-- A rule is {default =, required =, check = function(v) -> value | nil, why}.
local function rule(t, check)
  return { default = t.default, required = t.required, check = check }
end

-- A finite number; t.min (inclusive) and t.above (exclusive) bound it below.
function options.number(t)
  return rule(t, function(v)
    if not finite(v) then return nil, "expected a finite number" end
    if t.min and v < t.min then return nil, "must be >= " .. t.min end
    if t.above and v <= t.above then return nil, "must be > " .. t.above end
    return v
  end)
end

-- A whole number >= t.min (1 unless given).
function options.whole(t)
  local min = t.min or 1
  return rule(t, function(v)
    local n = finite(v) and v >= min and math.tointeger(v)
    if not n then return nil, "expected a whole number >= " .. min end
    return n
  end)
end

function options.boolean(t)
  return rule(t, function(v)
    if type(v) ~= "boolean" then return nil, "expected true or false" end
    return v
  end)
end

-- {x, y, z} or {x = , y = , z = } (as the core accepts), returned as {x, y, z}.
local function vec3(v)
  if type(v) ~= "table" then return nil end
  local x, y, z = v[1], v[2], v[3]
  if v.x ~= nil then x, y, z = v.x, v.y, v.z end
  if finite(x) and finite(y) and finite(z) then return { x, y, z } end
end
options.vec3_value = vec3

function options.vec3(t)
  return rule(t, function(v)
    local r = vec3(v)
    if not r then return nil, "expected {x, y, z} of finite numbers" end
    return r
  end)
end

-- One of the strings t.values.
function options.one_of(t)
  local text = '"' .. table.concat(t.values, '" or "') .. '"'
  return rule(t, function(v)
    for _, allowed in ipairs(t.values) do
      if v == allowed then return v end
    end
    return nil, "expected " .. text
  end)
end

-- A w:group{...} handle, passed on to the core, which checks it further.
function options.group(t)
  return rule(t, function(v)
    if type(v) ~= "userdata" or not tostring(v):find("^tether%.group") then
      return nil, "expected a group from w:group{...}"
    end
    return v
  end)
end

-- Anything the caller checks itself, given as a check function.
function options.custom(t)
  return rule(t, t.check)
end

-- Checks opts (nil means {}) against spec; errors point at the caller of the
-- function that calls options.check (level 3).
function options.check(what, spec, opts)
  if opts == nil then opts = {} end
  if type(opts) ~= "table" then
    error(string.format("%s: expected a table of options, got %s", what, show(opts)), 3)
  end
  for key, value in pairs(opts) do
    if spec[key] == nil then
      local known = {}
      for k in pairs(spec) do known[#known + 1] = k end
      table.sort(known)
      error(string.format("%s: option '%s' is unknown (value %s; known: %s)", what, tostring(key), show(value),
        table.concat(known, ", ")), 3)
    end
  end
  local out = {}
  for key, r in pairs(spec) do
    local value = opts[key]
    if value == nil then
      if r.required then error(string.format("%s: option '%s' is required", what, key), 3) end
      out[key] = r.default
    else
      local checked, why = r.check(value)
      if checked == nil then error(string.format("%s: option '%s' = %s: %s", what, key, show(value), why), 3) end
      out[key] = checked
    end
  end
  return out
end

-- Checks that w is a world (errors at the caller of the caller, like check).
function options.world(what, w)
  if type(w) ~= "userdata" or not tostring(w):find("^tether%.world") then
    error(string.format("%s: expected a world from tether.world{...} as the first argument, got %s", what, show(w)), 3)
  end
end

return options
