-- sweep: the configurations a benchmark problem is run with.
--
--   local sweep = require "sweep"
--   sweep.product { integrator = { "verlet" }, iterations = { 1, 2, 4 } }
--   --> { {integrator = "verlet", iterations = 1}, ... } in a fixed order
--   sweep.join(list1, list2, ...) concatenates lists.
local sweep = {}

-- Every combination of the listed values; keys are taken in sorted order and
-- the last key varies fastest, so the order never depends on table hashing.
function sweep.product(axes)
  local keys = {}
  for k in pairs(axes) do keys[#keys + 1] = k end
  table.sort(keys)
  local out = { {} }
  for _, key in ipairs(keys) do
    local next = {}
    for _, partial in ipairs(out) do
      for _, value in ipairs(axes[key]) do
        local c = {}
        for k, v in pairs(partial) do c[k] = v end
        c[key] = value
        next[#next + 1] = c
      end
    end
    out = next
  end
  return out
end

function sweep.join(...)
  local out = {}
  for _, list in ipairs { ... } do
    for _, c in ipairs(list) do out[#out + 1] = c end
  end
  return out
end

return sweep
