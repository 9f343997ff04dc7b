-- Long-range attachments (scripts/cloth.lua --set lra=true): a bound on each
-- particle's distance from the held corners keeps the cloth from stretching
-- down, and from diverging where the classic method does.
test("with attachments the 64x64 cloth at 1 iteration stays bounded where it otherwise diverges", function()
  local plain = tether.load("scripts/cloth.lua", { n = 64, iterations = 1 })
  expect_error(function() plain:step(600) end, "diverged")
  local w = tether.load("scripts/cloth.lua", { n = 64, iterations = 1, lra = true })
  w:step(600)
  local s = w:stats()
  expect(s.diverged):eq(nil)
  expect(s.rms_stretch, "rms stretch"):lt(0.1)
end)

test("with attachments the reference cloth at its defaults stretches a tenth as much", function()
  local plain = tether.load("scripts/cloth.lua", { n = 64 })
  local w = tether.load("scripts/cloth.lua", { n = 64, lra = true })
  plain:step(600)
  w:step(600)
  print(string.format("      64x64, 8 iterations: rms stretch %.4f plain, %.4f with attachments",
    plain:stats().rms_stretch, w:stats().rms_stretch))
  expect(w:stats().rms_stretch):lt(plain:stats().rms_stretch / 10)
end)
