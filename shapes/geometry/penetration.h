#pragma once
// How two hulls touch: the normal and the signed separation along it, from
// GJK's distance between their cores while those are apart and from libccd's
// penetration depth once they overlap, radii added exactly in both cases.
//
// libccd's outputs are read as measured (Debian's 2.1, double precision):
// `dir` points from object 1 to object 2 (moving 2 by depth·dir separates
// them); `pos` is no witness point on either object (MPR gives a point inside
// the overlap, EPA an average that can lie outside it), so it is not used;
// touching shapes give MPR "no contact" and EPA depth 0 with a NaN direction;
// on no contact nothing is written. On polytopes both methods find the depth
// (EPA to its tolerance, MPR closely when shallow, loosely when deep); on
// curved shapes EPA is off by up to 1% of the depth and slow (20–70 µs), and
// both fail for a sphere centred in a triangle's plane — hence libccd sees
// cores, and the curved part is added here.
#include "geometry/distance.h"
#include "geometry/hull.h"

#include <optional>

namespace tether::shapes {

enum class Method { mpr, gjk_epa };

struct Penetration {
    Vec3 normal;   // unit: the direction that moves a out of b (libccd's −dir)
    double depth;  // libccd's depth along it
};

// libccd's answer for the hulls as given (radii in the supports). Nothing when
// they do not overlap, or when libccd leaves the direction undefined
// (touching shapes), so never NaN.
std::optional<Penetration> penetrate(const Hull &a, const Hull &b, Method method);

// The seed's penetration points along a normal n that moves a out of b:
// p = a's deepest point into b (its support along −n), depth = how far a must
// move along n to touch b (b's support along n minus p, along n), and
// q = p + depth·n, where p lands. D = q − p.
struct Witness {
    Vec3 p, q;
    double depth;
};
Witness witness(const Hull &a, const Hull &b, const Vec3 &n);

struct Separation {
    Vec3 normal;        // unit: moves a away from b
    double separation;  // gap between the hulls along it, radii included; negative when they overlap
};

// The separation of hulls whose cores GJK found apart (d.overlap false):
// exact, the normal along the closest points.
Separation separation_apart(const Distance &d, const Hull &a, const Hull &b);

// Nothing when the hulls are more than `margin` apart. While the cores are
// apart this is exact (GJK); when they overlap, the depth is libccd's (by
// `method`) and the separation the witness's along its normal; cores that
// merely touch, or are flat and overlap in a plane, are grown by the margin
// until libccd sees a volume. Where two ways out are as shallow (a flat body
// lying in a triangle's plane), the one most along `prefer` wins: the side a
// came from.
std::optional<Separation> separation(const Hull &a, const Hull &b, double margin, Method method,
                                     const Vec3 &prefer = Vec3::Zero());

}  // namespace tether::shapes
