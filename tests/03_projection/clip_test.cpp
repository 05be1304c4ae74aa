// Chapter 03: clipping against the near and far planes, before the perspective divide.

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "motor/projection.hpp"
#include "test_support.hpp"

namespace {

using Tri = std::array<glm::vec3, 3>;  // camera space

constexpr float kNear = 0.1f, kFar = 100.0f;

motor::Projection projection() { return motor::perspective_fov(60, 1, kNear, kFar); }

std::array<glm::vec4, 3> to_clip(const Tri& t) {
    const glm::mat4 m = motor::projection_matrix(projection());
    return {m * glm::vec4(t[0], 1), m * glm::vec4(t[1], 1), m * glm::vec4(t[2], 1)};
}

bool finite(const glm::vec4& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

/// A clipped polygon for a message: "4 corners: clip (x, y, z, w) weights (a, b, c); ...".
std::string polygon_text(const motor::ClippedPolygon& p) {
    std::string text = std::to_string(p.count) + " corners";
    for (int i = 0; i < p.count && i < 5; ++i)
        text += (i ? "; " : ": ") + std::string("clip ") + motor::test::fixed(p.corners[i].clip, 4) + " weights " +
                motor::test::fixed(p.corners[i].bary, 4);
    return text;
}

/// What every clipped polygon must satisfy, whatever went in: 0 or 3…5 corners, each
/// finite, inside both planes exactly, with w > 0; weights that sum to one, are never
/// negative, and rebuild the corner from the original triangle's corners.
void expect_invariants(const motor::ClippedPolygon& p, const std::array<glm::vec4, 3>& original) {
    ASSERT_TRUE(p.count == 0 || (p.count >= 3 && p.count <= 5))
        << "clip_triangle gave " << p.count
        << " corners: a triangle cut by two planes has 0 (nothing left) or 3 to 5 corners";
    double scale = 1.0;
    for (const glm::vec4& c : original)
        for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(double(c[k])));
    for (int i = 0; i < p.count; ++i) {
        const motor::ClipVertex& v = p.corners[i];
        const std::string corner = "corner " + std::to_string(i) + " of " + polygon_text(p);
        ASSERT_TRUE(finite(v.clip)) << corner << ": a coordinate is not a number";
        EXPECT_GE(v.clip.z, -v.clip.w) << corner << ": in front of the near plane (z < -w)";
        EXPECT_LE(v.clip.z, v.clip.w) << corner << ": beyond the far plane (z > w)";
        EXPECT_GE(v.clip.w, motor::min_clip_w) << corner << ": w " << v.clip.w << " is below min_clip_w "
                                               << motor::min_clip_w << ", where the divide is safe";
        EXPECT_NEAR(v.bary.x + v.bary.y + v.bary.z, 1.0f, 1e-6f)
            << corner << ": the weights sum to " << v.bary.x + v.bary.y + v.bary.z << ", expected 1";
        for (int k = 0; k < 3; ++k)
            EXPECT_GE(v.bary[k], 0.0f) << corner << ": weight " << k << " is " << v.bary[k]
                                       << ", expected >= 0 (a cut corner lies on an edge, between its two ends)";
        const glm::dvec4 rebuilt = double(v.bary.x) * glm::dvec4(original[0]) +
                                   double(v.bary.y) * glm::dvec4(original[1]) +
                                   double(v.bary.z) * glm::dvec4(original[2]);
        for (int k = 0; k < 4; ++k)
            EXPECT_NEAR(rebuilt[k], v.clip[k], 1e-6 * scale)
                << corner << ": the weights rebuild " << motor::test::fixed(rebuilt, 4)
                << " from the triangle's corners, not the corner itself: weights and position must be cut alike";
        // No corner twice.
        for (int j = 0; j < i; ++j)
            EXPECT_NE(p.corners[j].clip, v.clip) << corner << ": repeats corner " << j
                                                 << " (a corner on the plane is kept once, not kept and cut)";
    }
}

/// The camera-space point the weights of a clipped corner describe.
glm::dvec3 camera_point(const motor::ClipVertex& v, const Tri& t) {
    return double(v.bary.x) * glm::dvec3(t[0]) + double(v.bary.y) * glm::dvec3(t[1]) +
           double(v.bary.z) * glm::dvec3(t[2]);
}

/// Corners of the result that were made by a cut (not corners of the input).
int cut_corners(const motor::ClippedPolygon& p) {
    int n = 0;
    for (int i = 0; i < p.count; ++i) {
        const glm::vec3 b = p.corners[i].bary;
        n += !(b == glm::vec3(1, 0, 0) || b == glm::vec3(0, 1, 0) || b == glm::vec3(0, 0, 1));
    }
    return n;
}

}  // namespace

TEST(Clip, TriangleInsideIsUnchanged) {
    motor::test::points(1);
    const auto clip = to_clip({{{-1, -1, -2}, {1, -1, -3}, {0, 1, -50}}});
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 3) << "a triangle wholly between the near and far planes: clip_triangle gave "
                          << polygon_text(p) << ", expected its 3 corners unchanged";
    for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(p.corners[k].clip, clip[k]) << "corner " << k << " became " << p.corners[k].clip << ", expected "
                                              << clip[k] << " unchanged, in the same order";
        glm::vec3 unit(0);
        unit[k] = 1;
        EXPECT_EQ(p.corners[k].bary, unit) << "corner " << k << " has weights " << p.corners[k].bary
                                           << ", expected " << unit << " (the corner itself)";
    }
}

TEST(Clip, OneVertexBehindTheEyeGivesAQuadrilateral) {
    motor::test::points(4);
    const Tri t{{{-1, -1, -2}, {1, -1, -2}, {0, 1, 1}}};  // the third is behind the eye
    const auto clip = to_clip(t);
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 4)  // cut, not dropped
        << "one corner behind the eye: clip_triangle gave " << polygon_text(p)
        << ", expected 4 (the two corners in front and one cut on each edge to the corner behind)";
    expect_invariants(p, clip);
    EXPECT_EQ(cut_corners(p), 2) << cut_corners(p) << " corners made by a cut in " << polygon_text(p)
                                 << ", expected 2";
    for (int i = 0; i < p.count; ++i) {
        const motor::ClipVertex& v = p.corners[i];
        if (v.bary.z == 0.0f) continue;  // an original corner
        EXPECT_EQ(v.clip.z, -v.clip.w)  // exactly on the near plane
            << "cut corner " << motor::test::fixed(v.clip, 6) << ": z must be exactly -w (on the near plane); "
            << "set it so after interpolating";
        EXPECT_NEAR(camera_point(v, t).z, -kNear, 1e-6)
            << "cut corner " << i << ": its weights describe camera z = " << camera_point(v, t).z
            << ", expected the near plane, z = -0.1";
        // A cut corner lies on an edge from the vertex behind: one weight is exactly 0.
        EXPECT_TRUE(v.bary.x == 0.0f || v.bary.y == 0.0f)
            << "cut corner " << i << " has weights " << v.bary
            << ": it lies on an edge from the corner behind, so the other corner's weight must be exactly 0";
    }
}

TEST(Clip, TwoVerticesBehindTheEyeGiveATriangle) {
    motor::test::points(3);
    const Tri t{{{-1, -1, 0.5f}, {1, -1, 3}, {0, 1, -4}}};
    const auto clip = to_clip(t);
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 3) << "two corners behind the eye: clip_triangle gave " << polygon_text(p)
                          << ", expected 3 (the corner in front and the two cuts)";
    expect_invariants(p, clip);
    EXPECT_EQ(cut_corners(p), 2) << cut_corners(p) << " corners made by a cut in " << polygon_text(p)
                                 << ", expected 2";
    for (int i = 0; i < p.count; ++i)
        if (p.corners[i].bary.z != 1.0f) {
            EXPECT_NEAR(camera_point(p.corners[i], t).z, -kNear, 1e-6)
                << "cut corner " << i << ": its weights describe camera z = " << camera_point(p.corners[i], t).z
                << ", expected the near plane, z = -0.1";
        }
}

TEST(Clip, NothingSurvivesBehindTheEyeOrBetweenEyeAndNearPlane) {
    motor::test::points(1);
    const int behind = motor::clip_triangle(to_clip({{{-1, -1, 2}, {1, -1, 2}, {0, 1, 3}}})).count;
    EXPECT_EQ(behind, 0) << "a triangle wholly behind the eye (z = 2, 3) keeps " << behind << " corners, expected 0";
    const int too_near = motor::clip_triangle(to_clip({{{-1, -1, -0.05f}, {1, -1, -0.05f}, {0, 1, -0.09f}}})).count;
    EXPECT_EQ(too_near, 0) << "a triangle between the eye and the near plane (z = -0.05, -0.09; near 0.1) keeps "
                           << too_near << " corners, expected 0";
    const int too_far = motor::clip_triangle(to_clip({{{-1, -1, -101}, {1, -1, -200}, {0, 1, -150}}})).count;
    EXPECT_EQ(too_far, 0) << "a triangle beyond the far plane (z = -101 .. -200; far 100) keeps " << too_far
                          << " corners, expected 0";
}

TEST(Clip, VertexOnTheEyePlaneWhereWIsZero) {
    motor::test::points(2);
    // z = 0 is the eye's own plane: w = 0 there, and dividing by it is the classic crash.
    const Tri t{{{-1, -1, -2}, {1, -1, -2}, {0.3f, 0.7f, 0}}};
    const auto clip = to_clip(t);
    ASSERT_EQ(clip[2].w, 0.0f) << "the test's corner at camera z = 0 has w = " << clip[2].w << ", expected 0";
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 4) << "a corner on the eye's plane (w = 0): clip_triangle gave " << polygon_text(p)
                          << ", expected 4 (that corner cut off on both its edges)";
    expect_invariants(p, clip);
    for (int i = 0; i < p.count; ++i) {
        const motor::ScreenVertex s = motor::to_screen(p.corners[i].clip, {400, 400}, motor::ProjectionKind::perspective);
        EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.depth))
            << "corner " << i << " lands at (" << s.x << ", " << s.y << ") depth " << s.depth
            << " on the device: not a number, a divide by w = 0 that clipping should have prevented";
    }
}

TEST(Clip, VerticesWithTinyW) {
    motor::test::points(2);
    for (float z : {-1e-7f, 1e-7f, -1e-30f, 1e-30f, -std::numeric_limits<float>::denorm_min()}) {
        const Tri t{{{-1, -1, -2}, {1, -1, -2}, {0, 1, z}}};
        const auto clip = to_clip(t);
        const motor::ClippedPolygon p = motor::clip_triangle(clip);
        const std::string which = "a corner at camera z = " + motor::test::number_text(z) + " (w nearly 0)";
        ASSERT_EQ(p.count, 4) << which << ": clip_triangle gave " << polygon_text(p) << ", expected 4";
        expect_invariants(p, clip);
        for (int i = 0; i < p.count; ++i) {
            const motor::ScreenVertex s = motor::to_screen(p.corners[i].clip, {400, 400}, motor::ProjectionKind::perspective);
            EXPECT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.depth))
                << which << ": corner " << i << " lands at (" << s.x << ", " << s.y << ") depth " << s.depth
                << ": not a number";
            EXPECT_LE(s.depth, 1.0f / kNear * (1 + 1e-6f))  // never nearer than the near plane
                << which << ": corner " << i << " has depth key " << s.depth
                << ", nearer than the near plane's 1/0.1 = 10";
        }
    }
}

TEST(Clip, VertexExactlyOnTheNearPlaneIsKeptOnce) {
    motor::test::points(2);
    // Projected points; the one on the plane is then put on it exactly, z = −w.
    const glm::mat4 m = motor::projection_matrix(projection());
    auto on_plane = [&](glm::vec3 c) {
        glm::vec4 v = m * glm::vec4(c, 1);
        v.z = -v.w;
        return v;
    };
    const glm::vec4 on = on_plane({0.02f, 0.01f, -kNear}), on_too = on_plane({-0.03f, 0.04f, -kNear});
    const glm::vec4 inside_a = m * glm::vec4(-1, -1, -2, 1), inside_b = m * glm::vec4(1, -1, -3, 1);
    const glm::vec4 behind_a = m * glm::vec4(-1, 1, 1, 1), behind_b = m * glm::vec4(1, 1, 2, 1);
    {
        const motor::ClippedPolygon p = motor::clip_triangle({on, inside_a, inside_b});
        ASSERT_EQ(p.count, 3) << "a corner exactly on the near plane, two inside: clip_triangle gave "
                              << polygon_text(p) << ", expected the 3 corners (on the plane counts as inside)";
        EXPECT_EQ(p.corners[0].clip, on) << "the corner on the plane became " << p.corners[0].clip
                                         << ", expected it unchanged, " << on;
        EXPECT_EQ(cut_corners(p), 0) << cut_corners(p) << " corners made by a cut in " << polygon_text(p)
                                     << ", expected none";
    }
    {
        // One corner on the plane, one inside, one behind: a triangle, one new corner.
        const std::array<glm::vec4, 3> in{on, inside_a, behind_a};
        const motor::ClippedPolygon p = motor::clip_triangle(in);
        ASSERT_EQ(p.count, 3) << "one corner on the near plane, one inside, one behind: clip_triangle gave "
                              << polygon_text(p) << ", expected 3 (one new corner; the one on the plane kept once)";
        expect_invariants(p, in);
        EXPECT_EQ(cut_corners(p), 1) << cut_corners(p) << " corners made by a cut in " << polygon_text(p)
                                     << ", expected 1";
    }
    // Touching the plane at a corner or along an edge, the rest behind: nothing to draw.
    const int touching = motor::clip_triangle({on, behind_a, behind_b}).count;
    EXPECT_EQ(touching, 0) << "one corner on the near plane, two behind: " << touching
                           << " corners kept, expected 0 (nothing of area is in front)";
    const int edge_on = motor::clip_triangle({on, on_too, behind_a}).count;
    EXPECT_EQ(edge_on, 0) << "an edge on the near plane, the third corner behind: " << edge_on
                          << " corners kept, expected 0";
    const int edge_in = motor::clip_triangle({on, on_too, inside_b}).count;
    EXPECT_EQ(edge_in, 3) << "an edge on the near plane, the third corner inside: " << edge_in
                          << " corners kept, expected 3 (nothing to cut)";
}

TEST(Clip, CornersThatAreNotNumbersGiveNothing) {
    motor::test::points(1);
    const float bad[] = {std::numeric_limits<float>::quiet_NaN(), INFINITY, -INFINITY};
    for (float b : bad)
        for (int corner = 0; corner < 3; ++corner)
            for (int k = 0; k < 4; ++k) {
                std::array<glm::vec4, 3> clip = to_clip({{{-1, -1, -2}, {1, -1, -2}, {0, 1, 1}}});
                clip[corner][k] = b;
                EXPECT_EQ(motor::clip_triangle(clip).count, 0)
                    << "a clip-space corner with " << b << " in corner " << corner << ", coordinate "
                    << "xyzw"[k] << ": " << motor::clip_triangle(clip).count
                    << " corners kept, expected 0 (a corner that is not a number drops the triangle)";
            }
}

TEST(Clip, FarPlaneCutsToo) {
    motor::test::points(2);
    const Tri t{{{-1, -1, -50}, {1, -1, -50}, {0, 10, -300}}};
    const auto clip = to_clip(t);
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 4) << "one corner beyond the far plane: clip_triangle gave " << polygon_text(p)
                          << ", expected 4: the far plane z = w cuts too";
    expect_invariants(p, clip);
    for (int i = 0; i < p.count; ++i)
        if (p.corners[i].bary.z != 0.0f) {
            EXPECT_EQ(p.corners[i].clip.z, p.corners[i].clip.w)  // exactly on the far plane
                << "cut corner " << motor::test::fixed(p.corners[i].clip, 6)
                << ": z must be exactly w (on the far plane)";
            EXPECT_NEAR(camera_point(p.corners[i], t).z, -kFar, 1e-3)
                << "cut corner " << i << ": its weights describe camera z = " << camera_point(p.corners[i], t).z
                << ", expected the far plane, z = -100";
        }
}

TEST(Clip, BothPlanesAtOnceGiveAPentagon) {
    motor::test::points(2);
    const Tri t{{{0, 0, 1}, {0, 10, -200}, {5, 0, -50}}};  // behind, beyond far, between
    const auto clip = to_clip(t);
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    ASSERT_EQ(p.count, 5) << "one corner behind the eye, one beyond far, one between: clip_triangle gave "
                          << polygon_text(p) << ", expected 5 (cut by the near plane, then by the far one)";
    expect_invariants(p, clip);
    EXPECT_EQ(cut_corners(p), 4) << cut_corners(p) << " corners made by a cut in " << polygon_text(p)
                                 << ", expected 4";
}

TEST(Clip, TheLineWhereZAndWAreBothZeroNeverReachesTheDivide) {
    motor::test::points(1);
    // No projection matrix makes z = w = 0, but clip coordinates can come from anywhere.
    const std::array<glm::vec4, 3> clip{glm::vec4{0, 0, 0, 0}, glm::vec4{1, 0, 0.5f, 1}, glm::vec4{0, 1, 0.5f, 1}};
    const motor::ClippedPolygon p = motor::clip_triangle(clip);
    expect_invariants(p, clip);
    const std::array<glm::vec4, 3> around{glm::vec4{0, 0, -1, 0.5f}, glm::vec4{1, 0, 1, 0.5f}, glm::vec4{0, 1, 0, -1}};
    expect_invariants(motor::clip_triangle(around), around);
}

namespace {

/// An independent clipper, in double precision: Sutherland–Hodgman on the triangle's
/// clip coordinates (the float values the matrix produced, exact in double), carrying the
/// camera-space corners along with the same weights. Returns the camera-space area left.
double clipped_area(const Tri& t, const std::array<glm::vec4, 3>& clip) {
    struct Corner {
        glm::dvec4 c;
        glm::dvec3 p;
    };
    std::vector<Corner> poly;
    for (int k = 0; k < 3; ++k) poly.push_back({glm::dvec4(clip[k]), glm::dvec3(t[k])});
    auto cut = [&](auto inside) {  // inside(c) ≥ 0 keeps c
        std::vector<Corner> out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const Corner a = poly[i], b = poly[(i + 1) % poly.size()];
            const double da = inside(a.c), db = inside(b.c);
            if (da >= 0) out.push_back(a);
            if ((da > 0 && db < 0) || (da < 0 && db > 0)) {
                const double s = da / (da - db);
                out.push_back({a.c + (b.c - a.c) * s, a.p + (b.p - a.p) * s});
            }
        }
        poly = out;
    };
    cut([](const glm::dvec4& c) { return c.z + c.w; });
    cut([](const glm::dvec4& c) { return c.w - c.z; });
    glm::dvec3 sum(0);
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
        sum += glm::cross(poly[i].p - poly[0].p, poly[i + 1].p - poly[0].p);
    return 0.5 * glm::length(sum);
}

double area_of(const motor::ClippedPolygon& p, const Tri& t) {
    glm::dvec3 sum(0);
    for (int i = 1; i + 1 < p.count; ++i)
        sum += glm::cross(camera_point(p.corners[i], t) - camera_point(p.corners[0], t),
                          camera_point(p.corners[i + 1], t) - camera_point(p.corners[0], t));
    return 0.5 * glm::length(sum);
}

}  // namespace

TEST(Clip, RandomTrianglesKeepTheInvariantsAndTheArea) {
    motor::test::points(3);
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> coord(-4.0f, 4.0f), depth(-150.0f, 6.0f);
    int cut = 0, empty = 0;
    for (int n = 0; n < 20000; ++n) {
        Tri t;
        for (glm::vec3& v : t) v = {coord(rng), coord(rng), n % 2 ? coord(rng) : depth(rng)};
        if (n % 97 == 0) t[n % 3].z = 0.0f;  // now and then a corner at w = 0
        const auto clip = to_clip(t);
        const motor::ClippedPolygon p = motor::clip_triangle(clip);
        expect_invariants(p, clip);
        if (::testing::Test::HasFailure())
            FAIL() << "random triangle " << n << ", camera corners " << motor::test::fixed(t[0], 3) << ", "
                   << motor::test::fixed(t[1], 3) << ", " << motor::test::fixed(t[2], 3) << " (see above)";
        // The area left equals the area an independent double-precision clipper leaves.
        const double expected = clipped_area(t, clip);
        EXPECT_NEAR(area_of(p, t), expected, 1e-5 * std::max(1.0, expected))
            << "random triangle " << n << ", camera corners " << motor::test::fixed(t[0], 3) << ", "
            << motor::test::fixed(t[1], 3) << ", " << motor::test::fixed(t[2], 3) << ": the clipped polygon has area "
            << area_of(p, t) << " in camera space, a double-precision clipper leaves " << expected;
        cut += cut_corners(p) > 0;
        empty += p.count == 0;
    }
    EXPECT_GT(cut, 4000)  // the random set does exercise the cuts
        << "only " << cut << " of 20000 random triangles were cut, expected over 4000";
    EXPECT_GT(empty, 1000) << "only " << empty << " of 20000 random triangles left nothing, expected over 1000";
}

TEST(Clip, ASharedEdgeIsCutTheSameWayFromBothSides) {
    motor::test::points(2);
    // Two triangles share the edge a–b, which crosses the near plane; each walks it in the
    // opposite direction. The corner where it is cut must be the same bit for bit, or a
    // crack opens between them.
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> coord(-3.0f, 3.0f);
    for (int n = 0; n < 500; ++n) {
        const glm::vec3 a(coord(rng), coord(rng), -2.0f - std::abs(coord(rng)));
        const glm::vec3 b(coord(rng), coord(rng), 0.5f + std::abs(coord(rng)));
        const glm::vec3 c(coord(rng), coord(rng), -3.0f), d(coord(rng), coord(rng), -1.0f);
        const motor::ClippedPolygon p = motor::clip_triangle(to_clip({{a, b, c}}));
        const motor::ClippedPolygon q = motor::clip_triangle(to_clip({{b, a, d}}));
        std::set<std::array<float, 4>> from_p, from_q;
        auto on_ab = [](const motor::ClipVertex& v, int ia, int ib) {
            return v.bary[3 - ia - ib] == 0.0f && v.bary[ia] > 0.0f && v.bary[ib] > 0.0f;
        };
        for (int i = 0; i < p.count; ++i)
            if (on_ab(p.corners[i], 0, 1)) from_p.insert({p.corners[i].clip.x, p.corners[i].clip.y, p.corners[i].clip.z, p.corners[i].clip.w});
        for (int i = 0; i < q.count; ++i)
            if (on_ab(q.corners[i], 0, 1)) from_q.insert({q.corners[i].clip.x, q.corners[i].clip.y, q.corners[i].clip.z, q.corners[i].clip.w});
        ASSERT_EQ(from_p.size(), 1u) << "pair " << n << ": the edge a-b crosses the near plane once, but "
                                     << from_p.size() << " corners on it were made";
        EXPECT_EQ(from_p, from_q)
            << "pair " << n << ": the edge a-b is cut at another point when walked b to a: a crack opens between "
            << "the two triangles (cut an edge always from its inside end, whichever way it is walked)";
    }
}

namespace {

/// Möller–Trumbore in double: where the ray from the eye through direction d meets the
/// camera-space triangle, as (distance along d, u, v); nothing when parallel.
bool ray_hit(const glm::dvec3& d, const Tri& t, double& s, double& u, double& v) {
    const glm::dvec3 a(t[0]), e1 = glm::dvec3(t[1]) - a, e2 = glm::dvec3(t[2]) - a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return false;
    const glm::dvec3 o = -a;
    u = glm::dot(o, p) / det;
    const glm::dvec3 q = glm::cross(o, e1);
    v = glm::dot(d, q) / det;
    s = glm::dot(e2, q) / det;
    return true;
}

struct Coverage {
    std::set<std::pair<int, int>> drawn, expected;
    int ambiguous = 0;
};

/// True when (x, y) is inside the convex polygon `p` (either winding), in double.
bool inside_convex(const std::vector<glm::dvec2>& p, double x, double y) {
    bool positive = false, negative = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
        const double e = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        positive |= e > 0;
        negative |= e < 0;
    }
    return !(positive && negative);
}

/// Clips a camera-space triangle with clip_triangle, checks that every corner left is in
/// front of the near plane, and takes as drawn the pixel centres inside what is left,
/// projected by to_screen (a point-in-polygon test in double: chapter 03's code only, no
/// scan conversion). It then ray-casts every pixel centre in double for the coverage the
/// triangle should have. Pixels within a hair of an edge are left out of the comparison
/// (either answer is right there) and counted.
Coverage render_and_cast(const Tri& t) {
    const motor::Viewport viewport{400, 400};
    const motor::Projection proj = projection();
    Coverage c;
    const motor::ClippedPolygon polygon = motor::clip_triangle(to_clip(t));
    std::vector<glm::dvec2> screen;
    for (int k = 0; k < polygon.count; ++k) {
        const motor::ClipVertex& v = polygon.corners[k];
        const glm::dvec3 at = double(v.bary.x) * glm::dvec3(t[0]) + double(v.bary.y) * glm::dvec3(t[1]) +
                              double(v.bary.z) * glm::dvec3(t[2]);
        EXPECT_LE(at.z, -kNear * (1 - 1e-4)) << "corner " << k << " of the clipped polygon is behind the near plane";
        const motor::ScreenVertex s = motor::to_screen(v.clip, viewport, motor::ProjectionKind::perspective);
        EXPECT_TRUE(std::isfinite(s.depth)) << "corner " << k << " of the clipped polygon has depth key " << s.depth;
        EXPECT_LE(s.depth, 1.0f / kNear * (1 + 1e-5f))
            << "corner " << k << " of the clipped polygon has depth key " << s.depth
            << ", nearer than the near plane's 1/0.1 = 10";
        screen.emplace_back(s.x, s.y);
    }
    if (screen.size() >= 3)
        for (int y = 0; y < viewport.height; ++y)
            for (int x = 0; x < viewport.width; ++x)
                if (inside_convex(screen, x + 0.5, y + 0.5)) c.drawn.insert({x, y});
    for (int y = 0; y < viewport.height; ++y)
        for (int x = 0; x < viewport.width; ++x) {
            const double nx = 2.0 * (x + 0.5) / viewport.width - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / viewport.height;
            const glm::dvec3 d(nx * proj.aspect / proj.focal, ny / proj.focal, -1.0);
            double s, u, v;
            if (!ray_hit(d, t, s, u, v)) continue;
            const double w = 1 - u - v, z = -s;  // the hit's camera z (d.z = −1)
            const double margin = std::min({u, v, w});
            if (std::abs(margin) < 1e-4 || std::abs(z + kNear) < 1e-5) {
                ++c.ambiguous;
                c.drawn.erase({x, y});
                continue;
            }
            if (margin > 0 && s > 0 && z <= -kNear && z >= -kFar) c.expected.insert({x, y});
        }
    return c;
}

}  // namespace

TEST(Clip, NothingIsDrawnFromBehindTheEye) {
    motor::test::points(5);
    const Tri cases[] = {
        {{{-1, -1, -2}, {1, -1, -2}, {0, 1, 1}}},          // one corner behind
        {{{-3, -0.5f, 2}, {3, -0.5f, 2}, {0, -0.5f, -6}}},  // a floor running behind the eye
        {{{-1, -1, -2}, {1, -1, -2}, {0.3f, 0.7f, 0}}},    // a corner at w = 0
        {{{-0.2f, -0.1f, -0.5f}, {0.3f, -0.2f, 0.5f}, {0, 0.3f, 0.02f}}},  // mostly behind
    };
    for (std::size_t n = 0; n < std::size(cases); ++n) {
        const Tri& t = cases[n];
        const Coverage c = render_and_cast(t);
        const std::string which = "case " + std::to_string(n) + ", camera corners " + motor::test::fixed(t[0]) +
                                  ", " + motor::test::fixed(t[1]) + ", " + motor::test::fixed(t[2]);
        EXPECT_FALSE(c.expected.empty()) << which << ": the ray cast finds no pixel of it in view";
        int extra = 0, missing = 0;
        for (const auto& pixel : c.drawn) extra += !c.expected.count(pixel);
        for (const auto& pixel : c.expected) missing += !c.drawn.count(pixel);
        EXPECT_EQ(c.drawn, c.expected)
            << which << ": the clipped polygon covers " << c.drawn.size() << " pixel centres, the ray cast "
            << c.expected.size() << " (" << extra << " extra, " << missing
            << " missing): extra pixels come from a part behind the eye, divided by a negative w";
        EXPECT_LT(c.ambiguous, static_cast<int>(c.expected.size()) / 50 + 10)
            << which << ": " << c.ambiguous << " pixel centres within a hair of an edge, too many to compare";
    }
}

TEST(Clip, DividingBeforeClippingDrawsWhatIsBehindTheEye) {
    motor::test::points(3);
    // The classic mistake: a triangle wholly behind the eye, divided by its negative w,
    // lands on the device mirrored through the centre, and a naive renderer draws it.
    const Tri behind{{{-1, -1, 2}, {1, -1, 2}, {0, 1, 2}}};
    const auto clip = to_clip(behind);
    for (const glm::vec4& c : clip) {
        const motor::ScreenVertex s = motor::to_screen(c, {400, 400}, motor::ProjectionKind::perspective);
        const std::string seen = "a corner behind the eye, divided by its negative w, lands at (" +
                                 motor::test::fixed(s.x) + ", " + motor::test::fixed(s.y) +
                                 "), expected inside the 400 x 400 device (mirrored through the centre)";
        EXPECT_GT(s.x, 0.0f) << seen;
        EXPECT_LT(s.x, 400.0f) << seen;
        EXPECT_GT(s.y, 0.0f) << seen;
        EXPECT_LT(s.y, 400.0f) << seen;
    }
    // Mirrored: camera y = −1 (below the eye) lands above the centre.
    EXPECT_LT(motor::to_screen(clip[0], {400, 400}, motor::ProjectionKind::perspective).y, 200.0f)
        << "camera y = -1 behind the eye lands at device y = "
        << motor::to_screen(clip[0], {400, 400}, motor::ProjectionKind::perspective).y
        << ", expected above the centre row 200 (mirrored)";
    // Clipped first, nothing is left to draw (chapter 04's draw_triangle draws nothing of
    // an empty polygon; its suite tests that).
    EXPECT_EQ(motor::clip_triangle(clip).count, 0)
        << "a triangle wholly behind the eye (z = 2): clip_triangle gave " << polygon_text(motor::clip_triangle(clip))
        << ", expected nothing: clip before the divide";
}

TEST(InViewVolume, IsTheClipCube) {
    motor::test::points(1);
    const char* cube = ": the view volume is -w <= x, y, z <= w";
    EXPECT_TRUE(motor::in_view_volume({0, 0, 0, 1})) << "clip (0, 0, 0, 1), the centre, must be in" << cube;
    EXPECT_TRUE(motor::in_view_volume({1, -1, 1, 1})) << "clip (1, -1, 1, 1), a corner of the cube, must be in" << cube;
    EXPECT_TRUE(motor::in_view_volume({-2, 2, -2, 2})) << "clip (-2, 2, -2, 2), a corner at w = 2, must be in" << cube;
    EXPECT_FALSE(motor::in_view_volume({1.01f, 0, 0, 1})) << "clip (1.01, 0, 0, 1) must be out" << cube;
    EXPECT_FALSE(motor::in_view_volume({0, 0, -1.01f, 1})) << "clip (0, 0, -1.01, 1) must be out" << cube;
    EXPECT_FALSE(motor::in_view_volume({0, 0, 0, -1}))  // behind the eye: −w ≤ x ≤ w fails anyway
        << "clip (0, 0, 0, -1), behind the eye, must be out" << cube;
    EXPECT_FALSE(motor::in_view_volume({0, 0, 0, 0})) << "clip (0, 0, 0, 0), the eye itself, must be out";
    EXPECT_FALSE(motor::in_view_volume({NAN, 0, 0, 1})) << "clip (NaN, 0, 0, 1) must be out";
}
