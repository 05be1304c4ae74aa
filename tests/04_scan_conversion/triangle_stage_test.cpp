// Chapter 04: the triangle stage (clip, project, cull, scan) and what it says became of each
// triangle: one triangle built for each fate, and the same counts whoever runs the stage
// (draw_mesh, render(), the fast renderer's slow path).

#include <array>
#include <cmath>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "test_support.hpp"

#include "motor/camera.hpp"
#include "motor/pipeline.hpp"
#include "motor/raster.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/transform.hpp"
#include "raster_helpers.hpp"
#ifdef MOTOR_HAVE_FAST_RENDERER
#include "motor/fast_render.hpp"
#endif

using namespace motor;

namespace {

const Viewport device{32, 32};

/// What draw_triangle did with one clip-space triangle, and the fragments it produced.
struct Drawn {
    TriangleOutcome outcome;
    std::vector<Fragment> fragments;
};

Drawn draw(const std::array<glm::vec4, 3>& clip, const RasterOptions& options = {}) {
    EdgeBuffer edges;
    Drawn d;
    d.outcome = draw_triangle(clip, ProjectionKind::perspective, device, options, edges,
                              [&](const Fragment& f) { d.fragments.push_back(f); });
    return d;
}

/// A point of clip space at NDC (x, y), depth z, with w = 1 (the divide changes nothing).
glm::vec4 at(float x, float y, float z = 0.0f) { return {x, y, z, 1.0f}; }

// Counter-clockwise in NDC (y up), so counter-clockwise on the screen too: a front face.
const std::array<glm::vec4, 3> front{at(-0.5f, -0.5f), at(0.5f, -0.5f), at(0.0f, 0.5f)};
const std::array<glm::vec4, 3> back{front[0], front[2], front[1]};

RasterOptions culling() {
    RasterOptions o;
    o.cull = CullMode::back;
    return o;
}

bool same(const std::vector<Fragment>& a, const std::vector<Fragment>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].depth != b[i].depth || a[i].bary != b[i].bary)
            return false;
    return true;
}

}  // namespace

// Each fate from a triangle built for it, the cut flag beside it, and fragments only for
// the drawn ones.
TEST(TriangleStage, EachOutcomeFromATriangleBuiltForIt) {
    test::points(3);

    // Drawn: in view, facing the eye, kept with culling on; its fragments are
    // scan_triangle()'s on the same device corners.
    const Drawn drawn = draw(front, culling());
    EXPECT_EQ(drawn.outcome.fate, TriangleFate::drawn);
    EXPECT_FALSE(drawn.outcome.cut);
    EXPECT_GT(drawn.fragments.size(), 100u);  // 16 × 16 px triangle: about 128 centres
    std::vector<Fragment> scanned;
    EdgeBuffer edges;
    std::array<ScreenVertex, 3> v;
    for (int k = 0; k < 3; ++k) v[k] = to_screen(front[k], device, ProjectionKind::perspective);
    scan_triangle(v, ch04::unit_bary, device, culling(), edges, [&](const Fragment& f) { scanned.push_back(f); });
    EXPECT_TRUE(same(drawn.fragments, scanned));

    // Culled: the same triangle wound the other way, with culling on; drawn with it off.
    const Drawn culled = draw(back, culling());
    EXPECT_EQ(culled.outcome.fate, TriangleFate::culled);
    EXPECT_FALSE(culled.outcome.cut);
    EXPECT_TRUE(culled.fragments.empty());
    const Drawn both_sides = draw(back);
    EXPECT_EQ(both_sides.outcome.fate, TriangleFate::drawn);
    EXPECT_EQ(both_sides.fragments.size(), drawn.fragments.size());

    // Degenerate: corners on one line; and corners off the line by 1/2000 px, which the
    // 8-bit grid puts back on it (drawn when nothing is snapped).
    const Drawn line = draw({at(-0.5f, -0.5f), at(0.0f, 0.0f), at(0.5f, 0.5f)});
    EXPECT_EQ(line.outcome.fate, TriangleFate::degenerate);
    EXPECT_TRUE(line.fragments.empty());
    const float off = 2.0f / 32.0f / 2000.0f;  // 1/2000 px in NDC
    const std::array<glm::vec4, 3> nearly{at(-0.5f, 0.0f), at(0.0f, off), at(0.5f, 0.0f)};
    const Drawn snapped = draw(nearly);
    EXPECT_EQ(snapped.outcome.fate, TriangleFate::degenerate);
    EXPECT_TRUE(snapped.fragments.empty());
    RasterOptions unsnapped;
    unsnapped.subpixel_bits = -1;
    EXPECT_EQ(draw(nearly, unsnapped).outcome.fate, TriangleFate::drawn);

    // Clipped away: the whole triangle in front of the near plane's wrong side (z < −w).
    const Drawn away = draw({at(-0.5f, -0.5f, -2.0f), at(0.5f, -0.5f, -2.0f), at(0.0f, 0.5f, -2.0f)});
    EXPECT_EQ(away.outcome.fate, TriangleFate::clipped_away);
    EXPECT_FALSE(away.outcome.cut);
    EXPECT_TRUE(away.fragments.empty());
    // ... and beyond the far plane (z > w).
    EXPECT_EQ(draw({at(-0.5f, -0.5f, 2.0f), at(0.5f, -0.5f, 2.0f), at(0.0f, 0.5f, 2.0f)}).outcome.fate,
              TriangleFate::clipped_away);

    // Cut: one corner past the near plane; the rest is drawn, fewer fragments than the
    // whole, with weights on the triangle as given: they sum to 1, and the cut corner's is
    // at most 1/3, where its edges cross the near plane (z + w goes 1 → −2 along them).
    const std::array<glm::vec4, 3> through{front[0], front[1], at(0.0f, 0.5f, -3.0f)};
    const Drawn cut = draw(through, culling());
    EXPECT_EQ(cut.outcome.fate, TriangleFate::drawn);
    EXPECT_TRUE(cut.outcome.cut);
    EXPECT_GT(cut.fragments.size(), 10u);
    EXPECT_LT(cut.fragments.size(), drawn.fragments.size());
    for (const Fragment& f : cut.fragments) {
        EXPECT_NEAR(f.bary.x + f.bary.y + f.bary.z, 1.0f, 1e-5f);
        EXPECT_LE(f.bary.z, 1.0f / 3.0f + 1e-5f);
    }
    // Cut, then culled: the same triangle wound the other way. Cut is said of it too.
    const Drawn cut_back = draw({through[0], through[2], through[1]}, culling());
    EXPECT_EQ(cut_back.outcome.fate, TriangleFate::culled);
    EXPECT_TRUE(cut_back.outcome.cut);
    EXPECT_TRUE(cut_back.fragments.empty());

    // TriangleCounts counts what it is told.
    TriangleCounts counts;
    for (const Drawn* d : {&drawn, &culled, &line, &snapped, &away, &cut, &cut_back}) counts.add(d->outcome);
    EXPECT_EQ(counts.drawn, 2);
    EXPECT_EQ(counts.culled, 2);
    EXPECT_EQ(counts.degenerate, 2);
    EXPECT_EQ(counts.clipped_away, 1);
    EXPECT_EQ(counts.clipped_cut, 2);
}

// The eye just in front of the report's bunny, so close that the near plane cuts it, culling
// on, a small image and whole-pixel snapping: triangles of every fate. draw_mesh, render() and (where the tree has it, with its own skips off) the
// fast renderer run the same stage on the same clip-space corners, so they count alike and
// cover the same pixel centres.
TEST(TriangleStage, DrawMeshRenderAndFastRendererCountAlike) {
    test::points(2);
    Scene scene = load_scene(test::asset("scenes/report.json"));
    scene.cameras[0].world_to_camera =
        world_to_camera(look_at_frame({0, 0.1f, 0.5f}, {0, 0.1f, -1}, {0, 1, 0}));
    scene.width = scene.height = 64;  // small, so that many triangles are under a pixel
    RenderOptions options = render_options(scene);
    options.raster.cull = CullMode::back;
    options.raster.subpixel_bits = 0;  // whole pixels: the small triangles become degenerate

    Framebuffer frame(scene.width, scene.height);
    const RenderStats stats = render(scene, 0, options, frame);
    EXPECT_GT(stats.drawn, 100);
    EXPECT_GT(stats.culled, 100);
    EXPECT_GT(stats.degenerate, 10);
    EXPECT_GT(stats.fragments, 1000);
    EXPECT_GT(stats.clipped_away, 100);
    EXPECT_GT(stats.clipped_cut, 0);
    EXPECT_EQ(stats.drawn + stats.culled + stats.degenerate + stats.clipped_away, stats.triangles_in);

    // draw_mesh on the corners render() computes: model → camera, then camera → clip.
    const SceneObject& object = scene.objects[0];
    const SceneCamera& camera = scene.cameras[0];
    Projection projection = camera.projection;
    projection.aspect = static_cast<float>(scene.width) / static_cast<float>(scene.height);
    const glm::mat4 model_to_camera =
        camera.world_to_camera * model_matrix(object.rotation, object.translation, object.turn_y);
    const glm::mat4 camera_to_clip = projection_matrix(projection);
    std::vector<glm::vec4> clip;
    for (const glm::vec3& p : object.mesh.positions) clip.push_back(camera_to_clip * (model_to_camera * glm::vec4(p, 1.0f)));
    long long fragments = 0;
    const TriangleCounts counts = draw_mesh(object.mesh, clip, projection.kind, {scene.width, scene.height},
                                            options.raster, [&](int, const Fragment&) { ++fragments; });
    EXPECT_EQ(counts.drawn, stats.drawn);
    EXPECT_EQ(counts.culled, stats.culled);
    EXPECT_EQ(counts.degenerate, stats.degenerate);
    EXPECT_EQ(counts.clipped_away, stats.clipped_away);
    EXPECT_EQ(counts.clipped_cut, stats.clipped_cut);
    EXPECT_EQ(fragments, stats.fragments);

#ifdef MOTOR_HAVE_FAST_RENDERER
    FastOptions fast;
    fast.cull_back_faces = fast.cull_frustum = fast.cull_small = false;
    Framebuffer fast_target(scene.width, scene.height);
    const RenderStats f = render_fast(scene, 0, options, fast_target, fast);
    EXPECT_EQ(f.triangles_in, stats.triangles_in);
    EXPECT_EQ(f.drawn, stats.drawn);
    EXPECT_EQ(f.culled, stats.culled);
    EXPECT_EQ(f.degenerate, stats.degenerate);
    EXPECT_EQ(f.clipped_away, stats.clipped_away);
    EXPECT_EQ(f.clipped_cut, stats.clipped_cut);
    EXPECT_EQ(fast_target.depth, frame.depth);
#endif
}
