-- mat3: 3-vectors {x, y, z} and 3×3 matrices (three rows {{...}, {...}, {...}})
-- in Lua's doubles, for body frames and the diagnostics of scenes and tests.
--
--   local mat3 = require "mat3"
--   local R = mat3.polar(A)            -- the rotation nearest A
--   local v = mat3.apply(R, { 1, 0, 0 })
local mat3 = {}

function mat3.add(a, b) return { a[1] + b[1], a[2] + b[2], a[3] + b[3] } end
function mat3.sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
function mat3.scale(s, a) return { s * a[1], s * a[2], s * a[3] } end
function mat3.dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
function mat3.cross(a, b)
  return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] }
end
function mat3.norm(a) return math.sqrt(mat3.dot(a, a)) end

-- The angle between a and b in [0, π], accurate near 0 and π (atan2, not acos).
function mat3.angle(a, b)
  return math.atan(mat3.norm(mat3.cross(a, b)), mat3.dot(a, b))
end

-- The angle from a to b about the unit axis n, in (−π, π], both taken in the
-- plane normal to n (as the hinge_limit kind measures a bend).
function mat3.signed_angle(a, b, n)
  local pa = mat3.sub(a, mat3.scale(mat3.dot(a, n), n))
  local pb = mat3.sub(b, mat3.scale(mat3.dot(b, n), n))
  return math.atan(mat3.dot(n, mat3.cross(pa, pb)), mat3.dot(pa, pb))
end

function mat3.identity() return { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } end

function mat3.transpose(A)
  return { { A[1][1], A[2][1], A[3][1] }, { A[1][2], A[2][2], A[3][2] }, { A[1][3], A[2][3], A[3][3] } }
end

function mat3.apply(A, v)
  return { mat3.dot(A[1], v), mat3.dot(A[2], v), mat3.dot(A[3], v) }
end

function mat3.mul(A, B)
  local T = mat3.transpose(B)
  return { mat3.apply(T, A[1]), mat3.apply(T, A[2]), mat3.apply(T, A[3]) }
end

-- The outer product a bᵀ.
function mat3.outer(a, b)
  return { mat3.scale(a[1], b), mat3.scale(a[2], b), mat3.scale(a[3], b) }
end

function mat3.plus(A, B) return { mat3.add(A[1], B[1]), mat3.add(A[2], B[2]), mat3.add(A[3], B[3]) } end
function mat3.times(s, A) return { mat3.scale(s, A[1]), mat3.scale(s, A[2]), mat3.scale(s, A[3]) } end

function mat3.det(A) return mat3.dot(A[1], mat3.cross(A[2], A[3])) end

-- The Frobenius norm, √Σ Aᵢⱼ².
function mat3.size(A) return math.sqrt(mat3.dot(A[1], A[1]) + mat3.dot(A[2], A[2]) + mat3.dot(A[3], A[3])) end

-- v if it is a rotation matrix (rows of three finite numbers, RᵀR = I to
-- 1e-3, det > 0), else nil and why — for checking options.
function mat3.rotation_value(v)
  if type(v) ~= "table" or #v ~= 3 then return nil, "expected a 3×3 rotation {{...}, {...}, {...}}" end
  for k = 1, 3 do
    local row = v[k]
    local ok = type(row) == "table" and #row == 3
    for c = 1, 3 do ok = ok and type(row[c]) == "number" and row[c] == row[c] and math.abs(row[c]) < math.huge end
    if not ok then return nil, "row " .. k .. " is not {x, y, z} of finite numbers" end
  end
  local err = mat3.size(mat3.plus(mat3.mul(mat3.transpose(v), v), mat3.times(-1, mat3.identity())))
  if err > 1e-3 or mat3.det(v) < 0 then return nil, "not a rotation (|RᵀR − I| > 1e-3 or det < 0)" end
  return v
end

-- A⁻ᵀ: its rows are the cross products of A's rows over det A.
local function inverse_transpose(A, det)
  return { mat3.scale(1 / det, mat3.cross(A[2], A[3])), mat3.scale(1 / det, mat3.cross(A[3], A[1])),
    mat3.scale(1 / det, mat3.cross(A[1], A[2])) }
end

-- The orthogonal factor R of the polar decomposition A = R·S (S symmetric
-- positive): the rotation nearest A in the least-squares sense, which is
-- what a body's orientation is when its particles are not exactly rigid.
-- Higham's Newton iteration X ← (ζX + X⁻ᵀ/ζ)/2 with ζ = |det X|^(−1/3)
-- converges quadratically from any invertible A; det R has the sign of
-- det A, so a mirrored (inside-out) shape gives det R = −1. Returns nil for
-- an A too close to singular (a flat or collapsed shape) to have a rotation.
function mat3.polar(A)
  local scale = mat3.size(A)
  local X = mat3.times(1 / scale, A)
  for _ = 1, 50 do
    local det = mat3.det(X)
    if not (math.abs(det) > 1e-12) then return nil end
    local zeta = math.abs(det) ^ (-1 / 3)
    local next = mat3.times(0.5, mat3.plus(mat3.times(zeta, X), mat3.times(1 / zeta, inverse_transpose(X, det))))
    local change = mat3.size(mat3.plus(next, mat3.times(-1, X)))
    X = next
    if change < 1e-14 then return X end
  end
  return X
end

return mat3
