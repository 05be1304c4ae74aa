// Chapter 04: what is interpolated across a triangle (the 1/z depth key, barycentric
// weights), the depth test of report section 6.4, and back-face culling.

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "test_support.hpp"

#include "motor/camera.hpp"
#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/pipeline.hpp"
#include "raster_helpers.hpp"

using namespace motor;
using namespace ch04;

namespace {

/// The report's projection; a function, not a global, so that nothing runs before main()
/// (in a starter copy projection_matrix() throws, and a throw there would end the program).
glm::mat4 projection() { return projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)); }

std::array<glm::vec4, 3> to_clip(const std::array<glm::vec3, 3>& camera_space) {
    std::array<glm::vec4, 3> c;
    for (int k = 0; k < 3; ++k) c[k] = projection() * glm::vec4(camera_space[k], 1.0f);
    return c;
}

/// The analytic depth key 1/(−z) of a camera-space triangle's plane seen through the centre
/// of pixel (x, y) of a w × h device, in double: where the eye ray meets the plane.
double analytic_key(const std::array<glm::vec3, 3>& p, int x, int y, int w, int h) {
    const double f = 1.0 / std::tan(glm::radians(30.0));
    const glm::dvec3 dir((2.0 * (x + 0.5) / w - 1.0) / f, (1.0 - 2.0 * (y + 0.5) / h) / f, -1.0);
    const glm::dvec3 a(p[0]), n = glm::cross(glm::dvec3(p[1]) - a, glm::dvec3(p[2]) - a);
    const double t = glm::dot(n, a) / glm::dot(n, dir);  // point t·dir, at z = −t
    return 1.0 / t;
}

/// Draws triangles in order with the depth test; colour i + 1 in red marks triangle i.
Framebuffer draw_in_order(const std::vector<std::array<glm::vec3, 3>>& tris, const std::vector<int>& order, int w,
                          int h) {
    Framebuffer fb(w, h);
    EdgeBuffer edges;
    for (int i : order)
        draw_triangle(to_clip(tris[i]), ProjectionKind::perspective, Viewport{w, h}, RasterOptions{}, edges,
                      [&](const Fragment& f) {
                          if (fb.depth_test(f.x, f.y, f.depth))
                              fb.color[fb.index(f.x, f.y)] = glm::vec3(static_cast<float>(i + 1), 0, 0);
                      });
    return fb;
}

/// How many pixels of `fb` were drawn.
int covered_count(const Framebuffer& fb) {
    int n = 0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) n += fb.covered(x, y);
    return n;
}

}  // namespace

// Two copies of one triangle at the same depth, drawn one after the other: every key ties.
// framebuffer.hpp promises that a tie keeps what was drawn first (the test is "nearer",
// strictly), so each covered pixel shows the first copy, in both orders; with >= the second
// copy would win every pixel, and the picture would depend on the mesh's triangle order.
TEST(Depth, EqualKeysKeepTheFirstDrawn) {
    test::points(2);
    const std::array<glm::vec3, 3> tri{glm::vec3(-1, -1, -3), glm::vec3(1, -1, -3), glm::vec3(0, 1, -3)};
    const int alone = covered_count(draw_in_order({tri}, {0}, 16, 16));
    ASSERT_GT(alone, 20) << test::needs("spans from build_edge_buffer() and walk_edge()", "EdgeBuffer.KnownTriangleMatchesHandComputedRows") << ": the triangle alone covers " << alone
                         << " pixels of the 16 x 16 device, expected over 20";
    for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}}) {
        const Framebuffer fb = draw_in_order({tri, tri}, order, 16, 16);
        int covered = 0;
        for (int y = 0; y < fb.height; ++y)
            for (int x = 0; x < fb.width; ++x) {
                if (!fb.covered(x, y)) continue;
                ++covered;
                ASSERT_EQ(fb.color[fb.index(x, y)].r, static_cast<float>(order[0] + 1))
                    << "pixel (" << x << ", " << y << "): both copies have key " << fb.depth[fb.index(x, y)]
                    << "; the one drawn first (triangle " << order[0] << ") must stay, but triangle " << order[1]
                    << ", drawn second, replaced it: a tie is not nearer";
            }
        EXPECT_GT(covered, 20) << "the two copies cover " << covered
                               << " pixels of the 16 x 16 device, expected over 20 (as one copy alone does)";
    }
}

// Two pairs of overlapping triangles: one pair crossing each other (they meet along a line)
// and one where one lies wholly in front. Either draw order gives the same colour and depth
// in every pixel, and where both cover a pixel the one kept is the one whose analytic 1/z
// (double, the eye ray against each plane) is larger.
TEST(Depth, OverlapDoesNotDependOnDrawOrder) {
    test::points(4);
    const int w = 96, h = 96;
    const std::vector<std::vector<std::array<glm::vec3, 3>>> pairs{
        {{glm::vec3(-1.0f, -1.0f, -3.0f), glm::vec3(1.2f, -0.8f, -2.0f), glm::vec3(0.0f, 1.1f, -4.0f)},
         {glm::vec3(-1.1f, 0.9f, -2.2f), glm::vec3(0.2f, -1.2f, -2.9f), glm::vec3(1.0f, 1.0f, -3.8f)}},
        {{glm::vec3(-1.0f, -1.0f, -3.0f), glm::vec3(1.0f, -1.0f, -3.0f), glm::vec3(0.0f, 1.0f, -3.0f)},
         {glm::vec3(-0.6f, 0.7f, -2.5f), glm::vec3(0.1f, -0.9f, -2.4f), glm::vec3(0.8f, 0.6f, -2.6f)}}};
    for (std::size_t pair = 0; pair < pairs.size(); ++pair) {
        const auto& tris = pairs[pair];
        const Framebuffer only_a = draw_in_order(tris, {0}, w, h), only_b = draw_in_order(tris, {1}, w, h);
        ASSERT_GT(covered_count(only_a), 300) << test::needs("spans from build_edge_buffer() and walk_edge()", "EdgeBuffer.KnownTriangleMatchesHandComputedRows") << ": pair " << pair
                                              << "'s first triangle alone covers " << covered_count(only_a)
                                              << " pixels of 96 x 96, expected over 300";
        const Framebuffer ab = draw_in_order(tris, {0, 1}, w, h);
        const Framebuffer ba = draw_in_order(tris, {1, 0}, w, h);
        int depth_differ = 0, colour_differ = 0;
        for (std::size_t i = 0; i < ab.depth.size(); ++i) {
            depth_differ += !(ab.depth[i] == ba.depth[i]);
            colour_differ += !(ab.color[i] == ba.color[i]);
        }
        EXPECT_EQ(ab.depth, ba.depth) << "pair " << pair << ": " << depth_differ
                                      << " pixels keep a different depth key drawn in the order 0, 1 than 1, 0: "
                                         "the depth test keeps the nearer key whatever the order";
        EXPECT_TRUE(ab.color == ba.color) << "pair " << pair << ": " << colour_differ
                                          << " pixels show another triangle drawn in the order 0, 1 than 1, 0";
        int both = 0, decided = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (!only_a.covered(x, y) || !only_b.covered(x, y)) continue;
                ++both;
                const double ka = analytic_key(tris[0], x, y, w, h), kb = analytic_key(tris[1], x, y, w, h);
                if (std::abs(ka - kb) < 1e-5 * std::max(ka, kb)) continue;  // the crossing line itself
                ++decided;
                EXPECT_EQ(ab.color[ab.index(x, y)].r, ka > kb ? 1.0f : 2.0f)
                    << "pair " << pair << ", pixel (" << x << ", " << y << "): triangle "
                    << ab.color[ab.index(x, y)].r - 1 << " is shown, but triangle " << (ka > kb ? 0 : 1)
                    << " is nearer (1/z " << test::fixed(std::max(ka, kb), 5) << " against "
                    << test::fixed(std::min(ka, kb), 5) << "): the larger key 1/z is the nearer";
            }
        EXPECT_GT(both, 300) << "pair " << pair << ": the two triangles overlap on " << both
                             << " pixels of 96 x 96, expected over 300";
        EXPECT_GT(decided, both - 10) << "pair " << pair << ": " << both - decided << " of the " << both
                                      << " shared pixels are within 1e-5 of a tie, expected under 10";
    }
}

// The depth key interpolated at each pixel centre equals the plane through the three
// (snapped) corners and their keys, evaluated in double there, to 1e-6 relative.
TEST(Depth, InterpolatedKeyIsThePlaneAtPixelCentres) {
    test::points(3);
    const int w = 200, h = 200;
    std::mt19937 rng(64);
    double worst = 0;
    long long checked = 0;
    for (int i = 0; i < 200; ++i) {
        std::array<ScreenVertex, 3> v;
        for (ScreenVertex& s : v)
            s = {static_cast<float>(uniform(rng, -20, 220)), static_cast<float>(uniform(rng, -20, 220)),
                 static_cast<float>(uniform(rng, 0.2, 1.0)), 1.0f};
        glm::dvec3 q[3];
        for (int k = 0; k < 3; ++k) q[k] = {snap_d(v[k].x, 8), snap_d(v[k].y, 8), v[k].depth};
        const glm::dvec3 n = glm::cross(q[1] - q[0], q[2] - q[0]);  // plane n·(p − q0) = 0
        EdgeBuffer edges;
        scan_triangle(v, unit_bary, Viewport{w, h}, RasterOptions{}, edges, [&](const Fragment& f) {
            const double x = f.x + 0.5, y = f.y + 0.5;
            const double z = q[0].z - (n.x * (x - q[0].x) + n.y * (y - q[0].y)) / n.z;
            const double rel = std::abs(f.depth - z) / std::abs(z);
            worst = std::max(worst, rel);
            ++checked;
        });
    }
    ASSERT_GT(checked, 0) << ch04::spans_needed() << ": 200 random triangles on 200 x 200 give no fragment";
    EXPECT_LE(worst, 1e-6) << "the interpolated depth is off the plane through the three snapped corners by up to "
                           << worst << " (relative), expected within 1e-6: is depth interpolated at the pixel "
                              "centre (x + 1/2, y + 1/2), from the snapped corners?";
    EXPECT_GT(checked, 200000) << "only " << checked
                               << " fragments from 200 random triangles on 200 x 200, expected over 200000";
    std::cout << "largest relative depth error: " << worst << " over " << checked << " fragments\n";
}

namespace {

/// The smallest altitude, in pixels, of the screen triangles the scan converter receives for
/// a clip-space triangle (the fan of its clipped polygon), and the largest |coordinate|.
std::pair<double, double> screen_conditioning(const std::array<glm::vec4, 3>& clip, const Viewport& viewport) {
    const ClippedPolygon polygon = clip_triangle(clip);
    double altitude = 1e300, extent = 0;
    std::array<glm::dvec2, 5> s;
    for (int k = 0; k < polygon.count; ++k) {
        const ScreenVertex v = to_screen(polygon.corners[k].clip, viewport, ProjectionKind::perspective);
        s[k] = {v.x, v.y};
        extent = std::max({extent, std::abs(s[k].x), std::abs(s[k].y)});
    }
    for (int k = 1; k + 1 < polygon.count; ++k) {
        const glm::dvec2 e1 = s[k] - s[0], e2 = s[k + 1] - s[0], e3 = s[k + 1] - s[k];
        const double longest = std::max({glm::length(e1), glm::length(e2), glm::length(e3)});
        altitude = std::min(altitude, std::abs(e1.x * e2.y - e2.x * e1.y) / longest);
    }
    return {altitude, extent};
}

}  // namespace

// Perspective-correct weights against a double-precision solution: for the pixel centre
// (X, Y) in NDC, the weights b with Σ b_k (x_k − X·w_k) = 0, Σ b_k (y_k − Y·w_k) = 0,
// Σ b_k = 1 in clip space (the point of the triangle seen through that centre). Triangles
// include ones cut by the near plane, whose weights must still refer to the whole triangle.
// Unsnapped corners (the snapped triangle is a slightly different one). Bound 1e-5: a few
// float roundings of values up to 1/w ≤ 10, renormalised. The bound holds where the
// weights are well defined in float at all: a corner computed in float at |x| ≤ 2048 px is
// off by up to ~1e-4 px, which moves the weights of a triangle of altitude a by ~1e-4/a, so
// the exact comparison takes triangles of altitude ≥ 16 px; slivers and far corners are
// checked instead against the same formula in double on the float corners the scan
// converter was given (affine weights for all uncut triangles, the interpolation alone).
TEST(Depth, PerspectiveCorrectWeightsMatchDoublePrecision) {
    test::points(4);
    const int w = 160, h = 160;
    const Viewport viewport{w, h};
    std::mt19937 rng(77);
    RasterOptions options;
    options.subpixel_bits = -1;
    RasterOptions affine = options;
    affine.interpolation = Interpolation::affine;
    double worst = 0, worst_cut = 0, worst_sliver = 0, worst_affine = 0;
    long long checked = 0, checked_cut = 0, checked_sliver = 0;
    for (int i = 0; i < 300; ++i) {
        std::array<glm::vec3, 3> p;
        for (glm::vec3& c : p) {
            const double z = i % 3 == 0 ? uniform(rng, -3.0, 0.5) : uniform(rng, -6.0, -0.5);
            c = glm::vec3(static_cast<float>(uniform(rng, -0.7, 0.7) * -z), static_cast<float>(uniform(rng, -0.7, 0.7) * -z),
                          static_cast<float>(z));
            if (i % 3 == 0) c.x = static_cast<float>(uniform(rng, -1.5, 1.5)), c.y = static_cast<float>(uniform(rng, -1.5, 1.5));
        }
        const std::array<glm::vec4, 3> clip = to_clip(p);
        bool cut = false;
        for (const glm::vec4& c : clip) cut = cut || c.z < -c.w;
        const auto [altitude, extent] = screen_conditioning(clip, viewport);
        const bool well_defined = altitude >= 16.0 && extent <= 2048.0;
        const auto solve = [&](int x, int y) {
            const double X = 2.0 * (x + 0.5) / w - 1.0, Y = 1.0 - 2.0 * (y + 0.5) / h;
            glm::dmat3 m;  // columns = corners, rows = the three equations
            for (int k = 0; k < 3; ++k)
                m[k] = glm::dvec3(double(clip[k].x) - X * clip[k].w, double(clip[k].y) - Y * clip[k].w, 1.0);
            return glm::inverse(m) * glm::dvec3(0, 0, 1);
        };
        // The same weights from the float screen corners (uncut triangles): 2-D barycentrics
        // λ in double, then λ_k/w_k renormalised.
        std::array<ScreenVertex, 3> s;
        for (int k = 0; k < 3; ++k) s[k] = to_screen(clip[k], viewport, ProjectionKind::perspective);
        const glm::dvec2 s0(s[0].x, s[0].y), e1 = glm::dvec2(s[1].x, s[1].y) - s0, e2 = glm::dvec2(s[2].x, s[2].y) - s0;
        const double det = e1.x * e2.y - e2.x * e1.y;
        const auto screen_weights = [&](int x, int y, bool perspective) {
            const glm::dvec2 r = glm::dvec2(x + 0.5, y + 0.5) - s0;
            const double b1 = (r.x * e2.y - e2.x * r.y) / det, b2 = (e1.x * r.y - r.x * e1.y) / det;
            glm::dvec3 b(1 - b1 - b2, b1, b2);
            if (perspective) {
                b = b * glm::dvec3(s[0].inv_w, s[1].inv_w, s[2].inv_w);
                b /= b.x + b.y + b.z;
            }
            return b;
        };
        EdgeBuffer edges;
        draw_triangle(clip, ProjectionKind::perspective, viewport, options, edges, [&](const Fragment& f) {
            const glm::dvec3 f_bary(f.bary);
            if (well_defined) {
                const double e = glm::length(solve(f.x, f.y) - f_bary);
                (cut ? worst_cut : worst) = std::max(cut ? worst_cut : worst, e);
                ++(cut ? checked_cut : checked);
            }
            if (!cut) {
                worst_sliver = std::max(worst_sliver, glm::length(screen_weights(f.x, f.y, true) - f_bary));
                ++checked_sliver;
            }
        });
        if (cut) continue;
        draw_triangle(clip, ProjectionKind::perspective, viewport, affine, edges, [&](const Fragment& f) {
            worst_affine = std::max(worst_affine, glm::length(screen_weights(f.x, f.y, false) - glm::dvec3(f.bary)));
        });
    }
    ASSERT_GT(checked + checked_cut + checked_sliver, 0)
        << ch04::spans_needed() << ": 300 random triangles on 160 x 160 give no fragment";
    EXPECT_LE(worst, 1e-5) << "the perspective-correct weights are off the double-precision solution by up to "
                           << worst << ", expected within 1e-5: weights lambda_k / w_k, renormalised to sum 1";
    EXPECT_LE(worst_cut, 1e-5) << "on triangles cut by the near plane the weights are off by up to " << worst_cut
                               << ", expected within 1e-5: the weights must refer to the whole triangle's corners, "
                                  "not the clipped polygon's";
    EXPECT_LE(worst_sliver, 1e-5) << "against the same formula in double on the float screen corners the weights are "
                                     "off by up to "
                                  << worst_sliver << ", expected within 1e-5";
    EXPECT_LE(worst_affine, 1e-5) << "with Interpolation::affine the weights are off the screen-space barycentrics by "
                                     "up to "
                                  << worst_affine << ", expected within 1e-5: affine weights are not divided by w";
    EXPECT_GT(checked, 50000) << "only " << checked << " fragments of uncut triangles checked, expected over 50000";
    EXPECT_GT(checked_cut, 20000) << "only " << checked_cut
                                  << " fragments of triangles cut by the near plane checked, expected over 20000";
    std::cout << "largest weight error (length of the difference): exact reference " << worst << " (uncut, "
              << checked << " fragments), " << worst_cut << " (cut by the near plane, " << checked_cut
              << "); same float corners " << worst_sliver << " (" << checked_sliver << "); affine " << worst_affine
              << "\n";
}

// Culling on the screen: of 400 random triangles, with CullMode::back exactly those that
// run clockwise on the (y-down) screen are dropped, the others keep all their pixels.
TEST(Culling, DropsExactlyTheClockwiseTriangles) {
    test::points(3);
    std::mt19937 rng(5);
    RasterOptions cull;
    cull.cull = CullMode::back;
    int dropped = 0, kept = 0;
    for (int i = 0; i < 400; ++i) {
        Tri t;
        for (glm::vec2& p : t) p = {static_cast<float>(uniform(rng, -5, 45)), static_cast<float>(uniform(rng, -5, 45))};
        const std::set<Pixel> all = covered(t, 40, 40);
        if (all.empty()) continue;
        // Orientation by hand: (b − a) × (c − a) with y down; > 0 is clockwise as seen.
        const double ax = snap_d(t[0].x, 8), ay = snap_d(t[0].y, 8);
        const double cross = (snap_d(t[1].x, 8) - ax) * (snap_d(t[2].y, 8) - ay) -
                             (snap_d(t[2].x, 8) - ax) * (snap_d(t[1].y, 8) - ay);
        const std::set<Pixel> culled = covered(t, 40, 40, cull);
        if (cross > 0) {
            EXPECT_TRUE(culled.empty()) << "triangle " << i << " runs clockwise but was drawn";
            ++dropped;
        } else {
            EXPECT_EQ(culled, all) << "triangle " << i << " runs counter-clockwise (seen on the y-down screen) and "
                                   << "keeps " << culled.size() << " of its " << all.size()
                                   << " pixels with CullMode::back, expected all";
            ++kept;
        }
    }
    EXPECT_GT(dropped, 100) << "only " << dropped << " of 400 random triangles were clockwise and drawn, expected over "
                            << "100: " << test::needs("spans from build_edge_buffer() and walk_edge()", "EdgeBuffer.KnownTriangleMatchesHandComputedRows");
    EXPECT_GT(kept, 100) << "only " << kept << " of 400 random triangles were counter-clockwise and drawn, expected "
                         << "over 100: " << test::needs("spans from build_edge_buffer() and walk_edge()", "EdgeBuffer.KnownTriangleMatchesHandComputedRows");
}

// Culling in 3-D: a closed cube (its triangles counter-clockwise seen from outside) seen
// from a corner direction. The triangles drawn with CullMode::back are exactly those whose
// normal faces the eye, (p1 − p0) × (p2 − p0) · (eye − p0) > 0 in double; without culling
// every triangle draws.
TEST(Culling, KeepsExactlyTheFacesTurnedTowardsTheEye) {
    test::points(3);
    Mesh cube;
    for (int i = 0; i < 8; ++i) cube.positions.push_back(glm::vec3(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f));
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            std::vector<int> face;  // the 4 corners with coordinate `axis` on `side`, in a cycle
            const int b1 = 1 << ((axis + 1) % 3), b2 = 1 << ((axis + 2) % 3), base = side ? 1 << axis : 0;
            for (int c : {0, b1, b1 | b2, b2}) face.push_back(base | c);
            for (const std::array<int, 3>& t : {std::array<int, 3>{face[0], face[1], face[2]},
                                                std::array<int, 3>{face[0], face[2], face[3]}}) {
                Triangle tri;
                const auto& P = cube.positions;
                const glm::vec3 n = glm::cross(P[t[1]] - P[t[0]], P[t[2]] - P[t[0]]);
                const bool outward = glm::dot(n, P[t[0]]) > 0.0f;
                tri.corners = {Corner{t[0]}, Corner{outward ? t[1] : t[2]}, Corner{outward ? t[2] : t[1]}};
                cube.triangles.push_back(tri);
            }
        }
    ASSERT_EQ(cube.triangles.size(), 12u) << "the test's cube has " << cube.triangles.size()
                                          << " triangles, expected 12";
    const glm::dvec3 eye(1.9, 1.3, 2.6);
    const glm::mat4 world_to_clip = projection() * world_to_camera(look_at_frame(glm::vec3(eye), {0, 0, 0}, {0, 1, 0}));
    const std::vector<glm::vec4> clip = transform_positions(cube, world_to_clip);
    // Without culling first: when no triangle draws at all, the spans are broken, not culling.
    for (CullMode mode : {CullMode::none, CullMode::back}) {
        RasterOptions options;
        options.cull = mode;
        std::vector<bool> drawn(12, false);
        draw_mesh(cube, clip, ProjectionKind::perspective, Viewport{64, 64}, options,
                  [&](int t, const Fragment&) { drawn[t] = true; });
        if (mode == CullMode::none) {
            ASSERT_GT(std::count(drawn.begin(), drawn.end(), true), 0)
                << ch04::spans_needed() << ": without culling no triangle of the cube gives a fragment";
        }
        int front = 0;
        for (int t = 0; t < 12; ++t) {
            const auto& c = cube.triangles[t].corners;
            const glm::dvec3 p0(cube.positions[c[0].position]), p1(cube.positions[c[1].position]),
                p2(cube.positions[c[2].position]);
            const bool faces_eye = glm::dot(glm::cross(p1 - p0, p2 - p0), eye - p0) > 0.0;
            front += faces_eye;
            EXPECT_EQ(drawn[t], mode == CullMode::none || faces_eye)
                << "cube triangle " << t << (faces_eye ? " faces" : " turns away from") << " the eye at (1.9, 1.3, 2.6) and "
                << (drawn[t] ? "was drawn" : "was not drawn") << " with "
                << (mode == CullMode::none ? "CullMode::none (every triangle draws)" : "CullMode::back (only the ones facing the eye draw)");
        }
        EXPECT_EQ(front, 6) << front << " of the cube's triangles face the eye, expected 6: three faces of the cube "
                            << "are seen from this corner direction";
    }
}
