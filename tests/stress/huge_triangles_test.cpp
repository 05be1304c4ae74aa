// Huge triangles across the near plane (issue 16, item 7): a ground plane of extent 1e7 under
// an eye with near 0.1 was clipped away whole ("1 clipped away", a blank image), because the
// float z of a corner 1e7 away cannot hold a near plane of 0.1, so z + w placed the plane at
// w = 0. clip_triangle(clip, projection) measures far-off corners from w, which is exact.
// Measured here: the extent at which each way of clipping stops drawing the floor.

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "motor/fast_render.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "stress_support.hpp"

using namespace motor;
using namespace stress;

namespace {

/// A square floor y = −1 of half-extent `extent` under an eye at the origin looking down −z,
/// as two triangles in clip space (the float products render() makes).
std::vector<std::array<glm::vec4, 3>> floor_in_clip(double extent, const Projection& lens) {
    const glm::mat4 camera_to_clip = projection_matrix(lens);
    const float e = static_cast<float>(extent);
    const glm::vec3 q[4] = {{-e, -1, -e}, {e, -1, -e}, {e, -1, e}, {-e, -1, e}};
    std::vector<std::array<glm::vec4, 3>> tris;
    for (const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        std::array<glm::vec4, 3> clip;
        for (int k = 0; k < 3; ++k) clip[k] = camera_to_clip * glm::vec4(q[t[k]], 1.0f);
        tris.push_back(clip);
    }
    return tris;
}

/// Pixel centres whose coverage differs from the floor's analytic one: the line of sight
/// through the centre meets y = −1 at distance w along −z, which is drawn when near ≤ w ≤ far
/// (the extent is far beyond the far plane's reach). Centres whose w is within 2 % of the far
/// plane are not checked: there float rounding of the far cut may decide.
struct FloorCheck {
    long long wrong = 0, covered = 0, outside = 0, nonfinite = 0;
};

template <class Clip>
FloorCheck check_floor(double extent, const Projection& lens, const Device& d, Clip&& clip_and_scan) {
    CountBuffer c(d);
    for (const auto& t : floor_in_clip(extent, lens)) clip_and_scan(t, c);
    FloorCheck out{0, 0, c.outside, c.nonfinite};
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            const double ndc_y = 1.0 - 2.0 * (y + 0.5) / d.height;  // device y grows downward
            const double slope = ndc_y / lens.focal;                // y per unit along −z
            const double w = slope < 0 ? -1.0 / slope : -1.0;
            const bool inside = slope < 0 && w >= lens.near && w <= lens.far;
            const int hits = c.at(x, y);
            out.covered += hits > 0;
            if (slope < 0 && std::abs(w - lens.far) < 0.02 * lens.far) continue;
            out.wrong += hits != (inside ? 1 : 0);
        }
    return out;
}

/// With the projection's planes (what render() and the fast renderer call).
FloorCheck exact_planes(double extent, const Projection& lens, const Device& d) {
    return check_floor(extent, lens, d, [&](const std::array<glm::vec4, 3>& t, CountBuffer& c) {
        ScreenPolygon polygon;
        EdgeBuffer edges;
        if (clip_project_cull(t, lens, d.viewport(), {}, polygon).fate == TriangleFate::drawn)
            scan_polygon(polygon, d.viewport(), {}, edges, [&](const Fragment& f) { c.add(f); });
    });
}

/// From the clip coordinates alone (z + w: chapter 03's clipper given nothing more).
FloorCheck z_plus_w(double extent, const Projection& lens, const Device& d) {
    return check_floor(extent, lens, d, [&](const std::array<glm::vec4, 3>& t, CountBuffer& c) {
        EdgeBuffer edges;
        draw_triangle(t, ProjectionKind::perspective, d.viewport(), {}, edges, [&](const Fragment& f) { c.add(f); });
    });
}

/// The first extent 10^k (k = 3, 4, ...) at which `check` gets the floor wrong, or 0.
template <class Check>
double breaking_extent(Check&& check, const Projection& lens, const Device& d) {
    for (double extent = 1e3; extent <= 1e30; extent *= 10)
        if (check(extent, lens, d).wrong > 0) return extent;
    return 0;
}

}  // namespace

TEST(HugeTriangles, FloorsUpToExtent1e9AreDrawnAtEveryNearPlane) {
    const Device d{96, 96};
    for (const float near : {0.01f, 0.1f, 1.0f}) {
        const Projection lens = perspective_fov(60.0f, 1.0f, near, 100.0f);
        for (double extent = 1e3; extent <= 1e9; extent *= 10) {
            const FloorCheck got = exact_planes(extent, lens, d);
            EXPECT_EQ(got.wrong, 0) << "near " << near << ", extent " << extent;
            EXPECT_GT(got.covered, d.width * d.height / 3) << "near " << near << ", extent " << extent;
            EXPECT_EQ(got.outside, 0);
            EXPECT_EQ(got.nonfinite, 0);
        }
    }
}

// Where each way breaks, recorded and asserted: z + w at 1e7 to 1e8 times the near distance (the
// issue's 1e7 at near 0.1: a float z of that size is off by more than the near plane), w at
// 1e16 times it (the cut's w, interpolated in double, carries an error of about |w|·2^-53).
TEST(HugeTriangles, BreakingPointsOfTheTwoWaysOfClipping) {
    const Device d{64, 64};
    for (const float near : {0.01f, 0.1f, 1.0f}) {
        const Projection lens = perspective_fov(60.0f, 1.0f, near, 100.0f);
        const double old_way = breaking_extent(z_plus_w, lens, d);
        const double new_way = breaking_extent(exact_planes, lens, d);
        const std::string at = "near " + std::to_string(near);
        RecordProperty("z_plus_w_breaks_at_near_" + std::to_string(near), std::to_string(old_way));
        RecordProperty("exact_breaks_at_near_" + std::to_string(near), std::to_string(new_way));
        EXPECT_GE(old_way, 1e5 * near) << at;
        EXPECT_LE(old_way, 1e9 * near) << at;
        EXPECT_GE(new_way, 0.99e16 * near) << at;
        EXPECT_LE(new_way, 1.01e17 * near) << at;
        // Beyond the break the floor is not drawn at all (clipped away), never drawn wrongly
        // elsewhere: every covered pixel is one the analytic floor covers.
        if (new_way > 0) {
            const FloorCheck broken = exact_planes(new_way, lens, d);
            EXPECT_EQ(broken.outside, 0);
            EXPECT_EQ(broken.nonfinite, 0);
        }
    }
}

// render() and the fast renderer on a scene with a floor of extent 1e9 and near 0.01: the
// floor is drawn (no triangle clipped away), the same by both, bit for bit.
TEST(HugeTriangles, RenderAndFastRenderDrawAHugeFloor) {
    const std::string scene_text = R"({
      "materials": [{"name": "m", "ambient": 0.2, "diffuse": 0.8, "specular": 0.0, "shininess": 1}],
      "meshes": [{"path": "floor.obj"}],
      "lights": [{"name": "white", "position": [0, 5, 0]}],
      "cameras": [{"world_to_camera": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], "near": 0.01, "far": 100}],
      "image": {"width": 96, "height": 96}
    })";
    const std::filesystem::path dir = motor::test::output_dir();
    std::ofstream(dir / "floor.obj") << "v -1e9 -1 -1e9\nv 1e9 -1 -1e9\nv 1e9 -1 1e9\nv -1e9 -1 1e9\n"
                                        "vn 0 1 0\nf 1//1 3//1 2//1\nf 1//1 4//1 3//1\n";
    const Scene scene = parse_scene(scene_text, "floor.json", dir);
    Framebuffer plain(96, 96), fast(96, 96);
    const RenderStats stats = render(scene, 0, render_options(scene), plain);
    render_fast(scene, 0, render_options(scene), fast);
    EXPECT_EQ(stats.clipped_away, 0);
    EXPECT_EQ(stats.drawn, 2);
    EXPECT_GT(stats.pixels_covered, 96 * 96 / 3);
    EXPECT_TRUE(finite_framebuffer(plain));
    EXPECT_EQ(plain.color, fast.color);
    EXPECT_EQ(plain.depth, fast.depth);
}
