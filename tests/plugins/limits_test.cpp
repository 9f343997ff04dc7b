// What the limits plugin promises: each kind moves nothing while it holds
// and, when violated, moves its particles mass-weighted back onto the bound
// in one projection (a distance exactly, an angle to 1e-5 rad), keeping
// linear momentum and never moving an immovable particle.
#include "plugin_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using tether_test::distance;
using tether_test::Items;
using tether_test::Particles;
using tether_test::Plugin;
using Vec3 = std::array<float, 3>;
using D3 = std::array<double, 3>;

const Plugin &plugin() {
    static const Plugin p(LIMITS_PLUGIN_PATH);
    return p;
}
const tether_constraint_kind &kind(const char *name) {
    for (const tether_constraint_kind *k : plugin().constraints)
        if (std::string(k->name) == name) return *k;
    throw std::runtime_error(std::string("no kind ") + name);
}

constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180; }

TEST(Limits, RegistersFiveConstraintKindsEachWithAResidual) {
    EXPECT_EQ(plugin().abi_version, TETHER_ABI_VERSION);
    ASSERT_EQ(plugin().register_result, 0);
    EXPECT_EQ(plugin().kinds(),
              (std::vector<std::string>{"constraint min_distance", "constraint max_distance",
                                        "constraint distance_range", "constraint angle_limit",
                                        "constraint hinge_limit"}));
    for (const tether_constraint_kind *k : plugin().constraints) {
        SCOPED_TRACE(k->name);
        EXPECT_NE(k->residual, nullptr);
        const auto problems = tether_test::schema_problems(k->params, k->param_count, k->item_size);
        EXPECT_TRUE(problems.empty()) << tether_test::joined(problems);
    }
}

// ---- distances ------------------------------------------------------------

// Two particles at distance l along (2, 3, 6)/7, with masses 1 and 3.
struct Pair {
    Pair(const char *name, float l) : k(kind(name)), items(k) {
        p.place(0, {0.1f, 0.2f, 0.3f});
        p.place(1, {0.1f + 2 * l / 7, 0.2f + 3 * l / 7, 0.3f + 6 * l / 7}, 1.0f / 3);
        items.set("a", 0).set("b", 1);
    }
    std::string init() { return items.init(k.init, p.view()); }
    void project() { tether_test::project(k, p, items); }
    double momentum(int axis) const {
        const std::vector<float> &x = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
        return x[0] + 3.0 * x[1];
    }

    const tether_constraint_kind &k;
    Particles p{2};
    Items items;
};

TEST(DistanceLimits, AViolatedBoundIsReachedInOneProjectionMassWeighted) {
    struct Case {
        const char *kind;
        float from, min, max, to;
    };
    for (const Case &c : {Case{"min_distance", 0.5f, 0.8f, NAN, 0.8f}, Case{"max_distance", 1.5f, NAN, 1.2f, 1.2f},
                          Case{"distance_range", 0.5f, 0.8f, 1.2f, 0.8f},
                          Case{"distance_range", 1.5f, 0.8f, 1.2f, 1.2f}}) {
        SCOPED_TRACE(testing::Message() << c.kind << " from " << c.from);
        Pair pair(c.kind, c.from);
        if (!std::isnan(c.min)) pair.items.set("min", c.min);
        if (!std::isnan(c.max)) pair.items.set("max", c.max);
        ASSERT_EQ(pair.init(), "");
        const Vec3 a = pair.p.pos(0), b = pair.p.pos(1);
        const double before[3] = {pair.momentum(0), pair.momentum(1), pair.momentum(2)};
        pair.project();
        EXPECT_NEAR(distance(pair.p, 0, 1), c.to, 1e-6f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(pair.momentum(k), before[k], 1e-6);
        // m_a = 1 moves three times as far as m_b = 3.
        const double moved_a = std::hypot(pair.p.x[0] - a[0], pair.p.y[0] - a[1], pair.p.z[0] - a[2]);
        const double moved_b = std::hypot(pair.p.x[1] - b[0], pair.p.y[1] - b[1], pair.p.z[1] - b[2]);
        EXPECT_NEAR(moved_a / moved_b, 3.0, 1e-3);
    }
}

TEST(DistanceLimits, ABoundThatHoldsMovesNothing) {
    for (const char *name : {"min_distance", "max_distance", "distance_range"}) {
        SCOPED_TRACE(name);
        Pair pair(name, 1.0f);
        if (std::string(name) != "max_distance") pair.items.set("min", 0.9);
        if (std::string(name) != "min_distance") pair.items.set("max", 1.1);
        ASSERT_EQ(pair.init(), "");
        const Vec3 a = pair.p.pos(0), b = pair.p.pos(1);
        pair.project();
        EXPECT_EQ(pair.p.pos(0), a);
        EXPECT_EQ(pair.p.pos(1), b);
    }
}

TEST(DistanceLimits, DefaultBoundIsTheDistanceWhenAdded) {
    for (const char *name : {"min_distance", "max_distance"}) {
        SCOPED_TRACE(name);
        Pair pair(name, 0.7f);
        ASSERT_EQ(pair.init(), "");
        const char *bound = std::string(name) == "min_distance" ? "min" : "max";
        EXPECT_NEAR(pair.items.number(bound), 0.7, 1e-6);
    }
}

// A rope: pulled when taut, slack when its ends come closer; a strut: the
// opposite.
TEST(DistanceLimits, MinPushesOnlyAndMaxPullsOnly) {
    Pair rope("max_distance", 1.0f), strut("min_distance", 1.0f);
    ASSERT_EQ(rope.init(), "");
    ASSERT_EQ(strut.init(), "");
    for (Pair *pair : {&rope, &strut}) pair->p.x[1] += 0.05f;  // farther than 1
    rope.project();
    strut.project();
    EXPECT_NEAR(distance(rope.p, 0, 1), 1.0f, 1e-6f);  // pulled back to 1
    EXPECT_GT(distance(strut.p, 0, 1), 1.0f);          // farther is allowed
    for (Pair *pair : {&rope, &strut}) pair->p.x[1] -= 0.2f;  // now closer than 1
    const float rope_closer = distance(rope.p, 0, 1);
    rope.project();
    strut.project();
    EXPECT_EQ(distance(rope.p, 0, 1), rope_closer);    // slack
    EXPECT_NEAR(distance(strut.p, 0, 1), 1.0f, 1e-6f); // pushed out to 1
}

// Not even stored to with its own value: items sharing an immovable particle
// (long-range attachments to a held corner) run on several threads at once.
// A store of x + 0 would turn the corner's −0 into +0.
TEST(DistanceLimits, AnImmovableEndIsNeverStoredTo) {
    for (const char *name : {"max_distance", "min_distance"}) {
        SCOPED_TRACE(name);
        Pair held(name, name == std::string("max_distance") ? 2.0f : 0.5f);
        held.p.inv_mass[0] = 0;
        held.p.x[0] = held.p.y[0] = held.p.z[0] = -0.0f;
        held.items.set(name == std::string("max_distance") ? "max" : "min", 1.0);
        ASSERT_EQ(held.init(), "");
        held.project();
        EXPECT_NEAR(distance(held.p, 0, 1), 1.0f, 1e-6f);
        EXPECT_TRUE(std::signbit(held.p.x[0]) && std::signbit(held.p.y[0]) && std::signbit(held.p.z[0]));
    }
}

TEST(DistanceLimits, ImmovableEndStaysAndCoincidentEndsStayFinite) {
    Pair fixed("min_distance", 0.5f);
    fixed.p.inv_mass[0] = 0;
    fixed.items.set("min", 1.0);
    ASSERT_EQ(fixed.init(), "");
    const Vec3 a = fixed.p.pos(0);
    fixed.project();
    EXPECT_EQ(fixed.p.pos(0), a);
    EXPECT_NEAR(distance(fixed.p, 0, 1), 1.0f, 1e-6f);

    Pair same("min_distance", 0.0f);
    same.items.set("min", 1.0);
    ASSERT_EQ(same.init(), "");
    same.project();
    EXPECT_EQ(same.p.pos(0), same.p.pos(1));  // no direction to push along: left alone
}

// One call over independent items (SIMD lanes where the ends are runs, or
// attachments to one held particle) and the same items one call each give
// the same bits, for every layout: some bounds hold, some are violated.
TEST(DistanceLimits, EveryLayoutOfIndependentItemsAgreesWithOneByOneBitForBit) {
    constexpr uint32_t kItems = 40, kParticles = 128;
    using Ends = std::pair<uint32_t, uint32_t>;
    const std::pair<const char *, Ends (*)(uint32_t)> layouts[] = {
        {"attachments to a held particle", [](uint32_t k) { return Ends{0, 10 + k}; }},
        {"runs", [](uint32_t k) { return Ends{1 + k, 60 + k}; }},
        {"broken runs", [](uint32_t k) { return Ends{1 + k, 60 + k + (k >= 5 ? 2 : 0)}; }},
        {"scattered", [](uint32_t k) { return Ends{1 + (k * 7) % kItems, 127 - k}; }},
    };
    for (const char *name : {"max_distance", "min_distance", "distance_range"})
        for (const auto &[layout, ends] : layouts) {
            SCOPED_TRACE(std::string(name) + ", " + layout);
            Particles a(kParticles), b(kParticles);
            for (uint32_t q = 0; q < kParticles; ++q)
                for (Particles *p : {&a, &b})
                    p->place(q, {float(q % 7) * 0.3f, float(q % 5) * 0.2f, float(q) * 0.01f}, q == 0 ? 0.0f : 1.0f);
            const tether_constraint_kind &k = kind(name);
            Items ia(k, kItems), ib(k, kItems);
            for (uint32_t i = 0; i < kItems; ++i)
                for (Items *items : {&ia, &ib}) {
                    items->set("a", ends(i).first, i).set("b", ends(i).second, i);
                    // Bounds around the distances here (0.1 to 2.1 m): some hold, some do not.
                    if (k.param_count > 3) items->set("min", 0.4 + 0.02 * i, i).set("max", 0.9 + 0.02 * i, i);
                    else items->set(name == std::string("max_distance") ? "max" : "min", 0.4 + 0.03 * i, i);
                }
            ASSERT_EQ(ia.init(k.init, a.view()), "");
            ASSERT_EQ(ib.init(k.init, b.view()), "");
            const tether_particles before = a.view();
            uint32_t violated = 0;
            for (uint32_t i = 0; i < kItems; ++i) {
                double sum_sq = 0, error = 0;
                k.residual(&before, static_cast<unsigned char *>(ia.data()) + i * k.item_size, 1, &sum_sq, &error);
                violated += error > 0;
            }
            EXPECT_GT(violated, 4u);
            EXPECT_LT(violated, kItems - 4);
            tether_step together{}, alone{};
            together.independent = 1;
            tether_particles va = a.view(), vb = b.view();
            k.project(&va, ia.data(), kItems, &together);
            for (uint32_t i = 0; i < kItems; ++i)
                k.project(&vb, static_cast<unsigned char *>(ib.data()) + i * k.item_size, 1, &alone);
            for (uint32_t q = 0; q < kParticles; ++q) EXPECT_EQ(a.pos(q), b.pos(q)) << q;
        }
}

TEST(DistanceLimits, ResidualIsTheRelativeViolation) {
    Pair pair("distance_range", 1.5f);
    pair.items.set("min", 0.5).set("max", 1.2);
    ASSERT_EQ(pair.init(), "");
    double sum_sq = 0, max = 0;
    const tether_particles view = pair.p.view();
    pair.k.residual(&view, pair.items.data(), 1, &sum_sq, &max);
    EXPECT_NEAR(max, 0.3 / 1.2, 1e-6);
    EXPECT_NEAR(sum_sq, 0.25 * 0.25, 1e-6);
}

TEST(DistanceLimits, InitRefusesBadItems) {
    Pair range("distance_range", 1.0f);
    range.items.set("min", 2.0).set("max", 1.0);
    EXPECT_NE(range.init().find("min 2 is greater than max 1"), std::string::npos);
    Pair same("max_distance", 1.0f);
    same.items.set("b", 0);
    EXPECT_NE(same.init().find("same particle"), std::string::npos);
    Pair outside("min_distance", 1.0f);
    outside.items.set("b", 7);
    EXPECT_NE(outside.init().find("out of range"), std::string::npos);
}

// ---- angles ---------------------------------------------------------------

D3 sub(const Particles &p, uint32_t to, uint32_t from) {
    return {double(p.x[to]) - p.x[from], double(p.y[to]) - p.y[from], double(p.z[to]) - p.z[from]};
}
double dot(D3 a, D3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
D3 cross(D3 a, D3 b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double norm(D3 a) { return std::sqrt(dot(a, a)); }

// Bones a→b and b→c are particles 0→1→2; the hinge axis particles are 3, 4.
double bend(const Particles &p) {
    const D3 u = sub(p, 1, 0), v = sub(p, 2, 1);
    return std::atan2(norm(cross(u, v)), dot(u, v));
}
// The hinge axis as hinge_limit takes it: the axis particles' line made
// normal to the first bone.
D3 hinge_axis(const Particles &p) {
    D3 n = sub(p, 4, 3);
    const D3 u = sub(p, 1, 0);
    const double nu = dot(n, u) / dot(u, u);
    for (int k = 0; k < 3; ++k) n[k] -= nu * u[k];
    const double l = norm(n);
    for (double &c : n) c /= l;
    return n;
}
double signed_bend(const Particles &p) {
    const D3 n = hinge_axis(p), u = sub(p, 1, 0);
    D3 v = sub(p, 2, 1);
    const double vn = dot(v, n);
    for (int k = 0; k < 3; ++k) v[k] -= vn * n[k];
    return std::atan2(dot(n, cross(u, v)), dot(u, v));
}

// An elbow in the x–y plane: upper bone along x, the second bone turned by
// `angle` about +z; axis particles on the z axis (for hinge_limit).
struct Elbow {
    Elbow(const char *name, double angle, std::array<float, 3> w = {1, 1, 1}) : k(kind(name)), items(k) {
        p.place(0, {-1, 0, 0}, w[0]);
        p.place(1, {0, 0, 0}, w[1]);
        p.place(2, {float(0.8 * std::cos(angle)), float(0.8 * std::sin(angle)), 0.1f}, w[2]);
        p.place(3, {0, 0, -1});
        p.place(4, {0, 0, 1});
        items.set("a", 0).set("b", 1).set("c", 2);
        if (std::string(name) == "hinge_limit") items.set("axis_a", 3).set("axis_b", 4);
    }
    std::string init() { return items.init(k.init, p.view()); }
    void project() { tether_test::project(k, p, items); }
    // Projects and says whether a, b and c stayed bitwise where they were.
    bool projection_moves_nothing() {
        const Vec3 a = p.pos(0), b = p.pos(1), c = p.pos(2);
        project();
        return p.pos(0) == a && p.pos(1) == b && p.pos(2) == c;
    }
    double momentum(int axis) const {
        const std::vector<float> &x = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
        double sum = 0;
        for (uint32_t i = 0; i < 3; ++i) sum += p.inv_mass[i] > 0 ? x[i] / p.inv_mass[i] : 0;
        return sum;
    }

    const tether_constraint_kind &k;
    Particles p{5};
    Items items;
};

TEST(AngleLimit, ABendPastEitherBoundLandsBackOnItInOneProjection) {
    for (double start : {deg(130), deg(10)}) {
        SCOPED_TRACE(start);
        Elbow e("angle_limit", start, {1, 0.5f, 2});
        e.items.set("min", deg(30)).set("max", deg(90));
        ASSERT_EQ(e.init(), "");
        const double before[3] = {e.momentum(0), e.momentum(1), e.momentum(2)};
        e.project();
        const double target = start > deg(90) ? deg(90) : deg(30);
        EXPECT_NEAR(bend(e.p), target, 1e-5);  // lands on the bound, not past it
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.momentum(k), before[k], 1e-5);
    }
}

TEST(AngleLimit, ABendWithinItsBoundsMovesNothing) {
    Elbow e("angle_limit", deg(60));
    e.items.set("min", deg(30)).set("max", deg(90));
    ASSERT_EQ(e.init(), "");
    EXPECT_TRUE(e.projection_moves_nothing());
}

// Unsigned, the bend belongs to the three particles alone: turning them all
// first and projecting gives the turned result (the reason the projection
// keeps angular momentum to first order in each of its Newton steps).
TEST(AngleLimit, TurningTheJointFirstTurnsTheResult) {
    Elbow plain("angle_limit", deg(150), {1, 0.5f, 2}), turned("angle_limit", deg(150), {1, 0.5f, 2});
    // A rotation by 90° about (1, 1, 1)/√3 permutes the axes: (x, y, z) → (z, x, y).
    for (uint32_t i = 0; i < 3; ++i) turned.p.place(i, {plain.p.z[i], plain.p.x[i], plain.p.y[i]}, plain.p.inv_mass[i]);
    for (Elbow *e : {&plain, &turned}) {
        e->items.set("max", deg(90));
        ASSERT_EQ(e->init(), "");
        e->project();
    }
    EXPECT_NEAR(bend(plain.p), deg(90), 1e-5);
    for (uint32_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(turned.p.x[i], plain.p.z[i], 1e-6f) << i;
        EXPECT_NEAR(turned.p.y[i], plain.p.x[i], 1e-6f) << i;
        EXPECT_NEAR(turned.p.z[i], plain.p.y[i], 1e-6f) << i;
    }
}

TEST(AngleLimit, ImmovableJointStays) {
    Elbow e("angle_limit", deg(150), {1, 0, 1});
    e.items.set("max", deg(90));
    ASSERT_EQ(e.init(), "");
    e.project();
    EXPECT_EQ(e.p.pos(1), (Vec3{0, 0, 0}));
    EXPECT_NEAR(bend(e.p), deg(90), 1e-5);
}

// Straight bones have no plane to bend in: a minimum bend cannot be
// enforced, so the item is skipped, counted, and nothing becomes NaN.
TEST(AngleLimit, StraightBonesWithAMinimumBendAreSkippedAndCounted) {
    Elbow e("angle_limit", 0.0);
    e.p.z[2] = 0, e.p.pz[2] = 0;
    e.items.set("min", deg(20));
    ASSERT_EQ(e.init(), "");
    e.project();
    EXPECT_EQ(e.p.pos(2), (Vec3{0.8f, 0, 0}));
    EXPECT_EQ(tether_test::counters(e.k, e.items), std::vector<uint64_t>{1});
}

TEST(HingeLimit, TheSignedBendAboutTheAxisIsHeldOnOneSide) {
    // A knee that bends one way only: [0°, 140°] about +z. Bent the wrong way
    // by 30°, it is straightened; bent 60° the right way, it stays.
    Elbow wrong("hinge_limit", deg(-30));
    wrong.items.set("min", 0.0).set("max", deg(140));
    ASSERT_EQ(wrong.init(), "");
    EXPECT_NEAR(signed_bend(wrong.p), deg(-30), 1e-6);
    wrong.project();
    EXPECT_NEAR(signed_bend(wrong.p), 0.0, 1e-5);

    Elbow right("hinge_limit", deg(60));
    right.items.set("min", 0.0).set("max", deg(140));
    ASSERT_EQ(right.init(), "");
    EXPECT_TRUE(right.projection_moves_nothing());
}

TEST(HingeLimit, ReversingTheAxisReversesTheSign) {
    Elbow e("hinge_limit", deg(60));
    e.items.set("axis_a", 4).set("axis_b", 3).set("min", 0.0).set("max", deg(140));
    ASSERT_EQ(e.init(), "");
    e.project();
    EXPECT_NEAR(signed_bend(e.p), 0.0, 1e-5);  // −60° about −z was below 0: straightened
}

// Past ±180° the shorter way round is taken: at −170° with [0°, 140°] the
// upper bound is 50° away and the lower one 170°.
TEST(HingeLimit, ABendPastHalfATurnGoesBackTheShorterWay) {
    Elbow e("hinge_limit", deg(-170));
    e.items.set("min", 0.0).set("max", deg(140));
    ASSERT_EQ(e.init(), "");
    e.project();
    EXPECT_NEAR(signed_bend(e.p), deg(140), 1e-5);
}

// The lean ψ of the second bone toward the hinge axis n (the axis made
// normal to the first bone), as the kind defines it.
double lean(const Particles &p) {
    const D3 n = hinge_axis(p), v = sub(p, 2, 1);
    const double vn = dot(v, n);
    D3 plane = v;
    for (int k = 0; k < 3; ++k) plane[k] -= vn * n[k];
    return std::atan2(vn, norm(plane));
}

// A knee's shin swung 40° sideways (toward the axis): it is brought back to
// the allowed 10° in one projection; its bend about the axis, inside its
// range, moves only a little with it (the mass-weighted move also turns the
// thigh, which carries the axis).
TEST(HingeLimit, TheSecondBoneLeansOutOfTheHingesPlaneNoFurtherThanLean) {
    Elbow e("hinge_limit", deg(60));
    e.p.place(2, {float(0.8 * std::cos(deg(60)) * std::cos(deg(40))), float(0.8 * std::sin(deg(60)) * std::cos(deg(40))),
                  float(0.8 * std::sin(deg(40)))});
    e.items.set("min", 0.0).set("max", deg(140)).set("lean", deg(10));
    ASSERT_EQ(e.init(), "");
    EXPECT_NEAR(lean(e.p), deg(40), 1e-6);
    e.project();
    EXPECT_NEAR(lean(e.p), deg(10), 1e-5);
    EXPECT_NEAR(signed_bend(e.p), deg(60), deg(2));
}

// A leg spread sideways: thigh and shin in line but not normal to the hip
// line. The axis is made normal to the thigh, so this straight leg has bend
// 0 and lean 0, and a limit of [0°, 140°] with lean 5° moves nothing.
TEST(HingeLimit, TheAxisIsTakenNormalToTheFirstBone) {
    Elbow e("hinge_limit", 0.0);
    e.p.place(0, {-0.5f, 0.6f, 0});  // the thigh a→b = (0.5, −0.6, 0)
    e.p.place(2, {0.5f, -0.6f, 0});
    e.p.place(3, {-1, 0, 0});  // the axis along x, 40° from the thigh
    e.p.place(4, {1, 0, 0});
    e.items.set("min", 0.0).set("max", deg(140)).set("lean", deg(5));
    ASSERT_EQ(e.init(), "");
    EXPECT_TRUE(e.projection_moves_nothing());
    EXPECT_EQ(tether_test::counters(e.k, e.items), std::vector<uint64_t>{0});
}

TEST(HingeLimit, ABoneAlongTheAxisIsSkippedAndCounted) {
    Elbow e("hinge_limit", deg(-30));
    e.p.place(2, {0, 0, 0.8f});  // along the axis: no bend about it to speak of
    e.items.set("min", deg(10)).set("max", deg(140));
    ASSERT_EQ(e.init(), "");
    e.project();
    EXPECT_EQ(e.p.pos(2), (Vec3{0, 0, 0.8f}));
    EXPECT_EQ(tether_test::counters(e.k, e.items), std::vector<uint64_t>{1});
}

TEST(AngleLimits, ResidualIsTheViolationInRadians) {
    Elbow e("angle_limit", deg(120));
    e.p.z[2] = 0;
    e.items.set("max", deg(90));
    ASSERT_EQ(e.init(), "");
    double sum_sq = 0, max = 0;
    const tether_particles view = e.p.view();
    e.k.residual(&view, e.items.data(), 1, &sum_sq, &max);
    EXPECT_NEAR(max, deg(30), 1e-6);
}

TEST(AngleLimits, InitRefusesBadItems) {
    Elbow bounds("angle_limit", deg(60));
    bounds.items.set("min", 1.0).set("max", 0.5);
    EXPECT_NE(bounds.init().find("min 1 is greater than max 0.5"), std::string::npos);
    Elbow joint("angle_limit", deg(60));
    joint.items.set("c", 1);
    EXPECT_NE(joint.init().find("three different particles"), std::string::npos);
    Elbow axis("hinge_limit", deg(60));
    axis.items.set("axis_b", 3);
    EXPECT_NE(axis.init().find("axis_a and axis_b are the same particle"), std::string::npos);
    Elbow outside("hinge_limit", deg(60));
    outside.items.set("axis_b", 9);
    EXPECT_NE(outside.init().find("out of range"), std::string::npos);
}

}  // namespace
