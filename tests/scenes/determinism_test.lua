-- The same scene and settings give bit-identical states: run after run, and
-- for any thread count of the coloured solver (its domains and colours are
-- visited in a fixed order, and the sticks of a colour, or of two domains,
-- share no particle).
local cloth = require "cloth"

local function final_hash(solver, threads)
  local w = tether.world { iterations = 4, solver = solver, threads = threads }
  -- 128² particles: cut into domains (3 threads share 8 unevenly, 8 take one
  -- each), and each colour holds about 8,000 sticks, enough to be split over threads.
  cloth.grid(w, { nx = 128, pinned = { { 1, 1 }, { 128, 1 } } })
  w:step(60)
  expect(w:stats().has_nan):is_false()
  return w:state_hash()
end

test("Gauss-Seidel repeats bit for bit", function()
  expect(final_hash("gauss_seidel", 1)):eq(final_hash("gauss_seidel", 1))
end)

test("the coloured solver gives the same bits on 1, 2, 3 and 8 threads", function()
  local one = final_hash("coloured", 1)
  expect(final_hash("coloured", 2)):eq(one)
  expect(final_hash("coloured", 3)):eq(one)
  expect(final_hash("coloured", 8)):eq(one)
  expect(final_hash("coloured", 1)):eq(one)
end)

test("the two solvers are different orders, so different states", function()
  expect(final_hash("coloured", 1) ~= final_hash("gauss_seidel", 1)):is_true()
end)
