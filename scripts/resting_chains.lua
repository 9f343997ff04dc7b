-- Fifty short chains hanging from pins, damped so they come to rest: with
-- --world sleep=true each settles into an island of its own and sleeps.
--   tether run scripts/resting_chains.lua --world sleep=true --json
local rope = require "rope"

local w = tether.world { damping = 0.05, iterations = 8, sleep = tether.args.sleep == true }
local chains = {}
for k = 0, 49 do
  local x = (k % 10) * 0.5
  local z = (k // 10) * 0.5
  chains[#chains + 1] = rope.chain(w, { from = { x, 2, z }, to = { x + 0.6, 2, z }, links = 8 })
end
return w, chains
