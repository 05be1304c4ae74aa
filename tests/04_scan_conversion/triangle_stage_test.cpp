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
    const auto fate_of = [](const char* what, TriangleFate seen, TriangleFate expected) {
        return std::string(what) + ": the fate said is " + testing::PrintToString(seen) + ", expected " +
               testing::PrintToString(expected);
    };
    EXPECT_EQ(drawn.outcome.fate, TriangleFate::drawn)
        << fate_of("a triangle in view, facing the eye (counter-clockwise on the screen), culling on",
                   drawn.outcome.fate, TriangleFate::drawn);
    EXPECT_FALSE(drawn.outcome.cut) << "a triangle wholly in view is said to be cut by the near plane";
    EXPECT_GT(drawn.fragments.size(), 100u)  // 16 × 16 px triangle: about 128 centres
        << "the 16 x 16 px front triangle gives " << drawn.fragments.size() << " fragments, expected about 128: "
        << ch04::spans_needed();
    std::vector<Fragment> scanned;
    EdgeBuffer edges;
    std::array<ScreenVertex, 3> v;
    for (int k = 0; k < 3; ++k) v[k] = to_screen(front[k], device, ProjectionKind::perspective);
    scan_triangle(v, ch04::unit_bary, device, culling(), edges, [&](const Fragment& f) { scanned.push_back(f); });
    EXPECT_TRUE(same(drawn.fragments, scanned))
        << "draw_triangle gives " << drawn.fragments.size() << " fragments, scan_triangle on the same screen corners "
        << scanned.size() << " (or the same count with other positions, depths or weights): an uncut triangle is "
        << "projected with to_screen() and scanned as it is";

    // Culled: the same triangle wound the other way, with culling on; drawn with it off.
    const Drawn culled = draw(back, culling());
    EXPECT_EQ(culled.outcome.fate, TriangleFate::culled)
        << fate_of("the front triangle wound clockwise, culling on", culled.outcome.fate, TriangleFate::culled);
    EXPECT_FALSE(culled.outcome.cut) << "a culled triangle wholly in view is said to be cut by the near plane";
    EXPECT_TRUE(culled.fragments.empty()) << "a culled triangle gave " << culled.fragments.size() << " fragments";
    const Drawn both_sides = draw(back);
    EXPECT_EQ(both_sides.outcome.fate, TriangleFate::drawn)
        << fate_of("the clockwise triangle with culling off", both_sides.outcome.fate, TriangleFate::drawn);
    EXPECT_EQ(both_sides.fragments.size(), drawn.fragments.size())
        << "wound the other way, with culling off, the triangle gives " << both_sides.fragments.size()
        << " fragments, the front one " << drawn.fragments.size() << ": the winding changes nothing of the pixels";

    // Degenerate: corners on one line; and corners off the line by 1/2000 px, which the
    // 8-bit grid puts back on it (drawn when nothing is snapped).
    const Drawn line = draw({at(-0.5f, -0.5f), at(0.0f, 0.0f), at(0.5f, 0.5f)});
    EXPECT_EQ(line.outcome.fate, TriangleFate::degenerate)
        << fate_of("corners (-0.5, -0.5), (0, 0), (0.5, 0.5) on one line", line.outcome.fate, TriangleFate::degenerate);
    EXPECT_TRUE(line.fragments.empty()) << "a triangle of zero area gave " << line.fragments.size() << " fragments";
    const float off = 2.0f / 32.0f / 2000.0f;  // 1/2000 px in NDC
    const std::array<glm::vec4, 3> nearly{at(-0.5f, 0.0f), at(0.0f, off), at(0.5f, 0.0f)};
    const Drawn snapped = draw(nearly);
    EXPECT_EQ(snapped.outcome.fate, TriangleFate::degenerate)
        << fate_of("a corner 1/2000 px off the line, put back on it by the 8-bit grid", snapped.outcome.fate,
                   TriangleFate::degenerate)
        << ": the area is decided on the snapped corners";
    EXPECT_TRUE(snapped.fragments.empty()) << "a triangle of zero area once snapped gave " << snapped.fragments.size()
                                           << " fragments";
    RasterOptions unsnapped;
    unsnapped.subpixel_bits = -1;
    EXPECT_EQ(draw(nearly, unsnapped).outcome.fate, TriangleFate::drawn)
        << fate_of("the corner 1/2000 px off the line, nothing snapped (subpixel_bits -1)",
                   draw(nearly, unsnapped).outcome.fate, TriangleFate::drawn);

    // Clipped away: the whole triangle in front of the near plane's wrong side (z < −w).
    const Drawn away = draw({at(-0.5f, -0.5f, -2.0f), at(0.5f, -0.5f, -2.0f), at(0.0f, 0.5f, -2.0f)});
    EXPECT_EQ(away.outcome.fate, TriangleFate::clipped_away)
        << fate_of("every corner at z = -2, w = 1 (past the near plane, z < -w)", away.outcome.fate,
                   TriangleFate::clipped_away);
    EXPECT_FALSE(away.outcome.cut) << "a triangle clipped away whole is said to be cut";
    EXPECT_TRUE(away.fragments.empty()) << "a triangle clipped away gave " << away.fragments.size() << " fragments";
    // ... and beyond the far plane (z > w).
    const TriangleFate far = draw({at(-0.5f, -0.5f, 2.0f), at(0.5f, -0.5f, 2.0f), at(0.0f, 0.5f, 2.0f)}).outcome.fate;
    EXPECT_EQ(far, TriangleFate::clipped_away)
        << fate_of("every corner at z = 2, w = 1 (beyond the far plane, z > w)", far, TriangleFate::clipped_away);

    // Cut: one corner past the near plane; the rest is drawn, fewer fragments than the
    // whole, with weights on the triangle as given: they sum to 1, and the cut corner's is
    // at most 1/3, where its edges cross the near plane (z + w goes 1 → −2 along them).
    const std::array<glm::vec4, 3> through{front[0], front[1], at(0.0f, 0.5f, -3.0f)};
    const Drawn cut = draw(through, culling());
    EXPECT_EQ(cut.outcome.fate, TriangleFate::drawn)
        << fate_of("one corner past the near plane, the rest in view", cut.outcome.fate, TriangleFate::drawn);
    EXPECT_TRUE(cut.outcome.cut) << "a triangle with one corner past the near plane is not said to be cut";
    EXPECT_GT(cut.fragments.size(), 10u) << "the cut triangle gives " << cut.fragments.size()
                                         << " fragments, expected over 10 (the part in view)";
    EXPECT_LT(cut.fragments.size(), drawn.fragments.size())
        << "the cut triangle gives " << cut.fragments.size() << " fragments, the whole one " << drawn.fragments.size()
        << ": the part past the near plane must be gone";
    for (const Fragment& f : cut.fragments) {
        EXPECT_NEAR(f.bary.x + f.bary.y + f.bary.z, 1.0f, 1e-5f)
            << "pixel (" << f.x << ", " << f.y << ") of the cut triangle: weights " << f.bary << " sum to "
            << f.bary.x + f.bary.y + f.bary.z << ", expected 1";
        EXPECT_LE(f.bary.z, 1.0f / 3.0f + 1e-5f)
            << "pixel (" << f.x << ", " << f.y << ") of the cut triangle: the cut corner's weight is " << f.bary.z
            << ", expected at most 1/3, where its edges cross the near plane: are the weights those of the "
               "triangle as given, not of the clipped polygon?";
    }
    // Cut, then culled: the same triangle wound the other way. Cut is said of it too.
    const Drawn cut_back = draw({through[0], through[2], through[1]}, culling());
    EXPECT_EQ(cut_back.outcome.fate, TriangleFate::culled)
        << fate_of("the cut triangle wound clockwise, culling on", cut_back.outcome.fate, TriangleFate::culled);
    EXPECT_TRUE(cut_back.outcome.cut) << "a triangle cut and then culled is not said to be cut";
    EXPECT_TRUE(cut_back.fragments.empty()) << "a culled triangle gave " << cut_back.fragments.size()
                                            << " fragments";

    // TriangleCounts counts what it is told.
    TriangleCounts counts;
    for (const Drawn* d : {&drawn, &culled, &line, &snapped, &away, &cut, &cut_back}) counts.add(d->outcome);
    const std::string told = " after adding the seven outcomes above (drawn 2, culled 2, degenerate 2, clipped "
                             "away 1, of which cut 2)";
    EXPECT_EQ(counts.drawn, 2) << "TriangleCounts.drawn is " << counts.drawn << told;
    EXPECT_EQ(counts.culled, 2) << "TriangleCounts.culled is " << counts.culled << told;
    EXPECT_EQ(counts.degenerate, 2) << "TriangleCounts.degenerate is " << counts.degenerate << told;
    EXPECT_EQ(counts.clipped_away, 1) << "TriangleCounts.clipped_away is " << counts.clipped_away << told;
    EXPECT_EQ(counts.clipped_cut, 2) << "TriangleCounts.clipped_cut is " << counts.clipped_cut << told;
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
    const std::string seen = "render() of the bunny from just in front, 64 x 64, culling on, whole-pixel snapping: "
                             "drawn " + std::to_string(stats.drawn) + ", culled " + std::to_string(stats.culled) +
                             ", degenerate " + std::to_string(stats.degenerate) + ", clipped away " +
                             std::to_string(stats.clipped_away) + ", cut " + std::to_string(stats.clipped_cut) +
                             ", fragments " + std::to_string(stats.fragments) + " of " +
                             std::to_string(stats.triangles_in) + " triangles; expected ";
    EXPECT_GT(stats.drawn, 100) << seen << "over 100 drawn";
    EXPECT_GT(stats.culled, 100) << seen << "over 100 culled";
    EXPECT_GT(stats.degenerate, 10) << seen << "over 10 degenerate";
    EXPECT_GT(stats.fragments, 1000) << seen << "over 1000 fragments"
                                     << (stats.fragments == 0 ? ": " + ch04::spans_needed() : std::string());
    EXPECT_GT(stats.clipped_away, 100) << seen << "over 100 clipped away";
    EXPECT_GT(stats.clipped_cut, 0) << seen << "some cut by the near plane";
    EXPECT_EQ(stats.drawn + stats.culled + stats.degenerate + stats.clipped_away, stats.triangles_in)
        << seen << "each triangle to have exactly one fate (drawn + culled + degenerate + clipped away = triangles)";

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
    const auto alike = [](const char* what, long long by_draw_mesh, long long by_render) {
        return std::string(what) + ": draw_mesh counts " + std::to_string(by_draw_mesh) + ", render() " +
               std::to_string(by_render) + " on the same clip-space corners";
    };
    EXPECT_EQ(counts.drawn, stats.drawn) << alike("drawn", counts.drawn, stats.drawn);
    EXPECT_EQ(counts.culled, stats.culled) << alike("culled", counts.culled, stats.culled);
    EXPECT_EQ(counts.degenerate, stats.degenerate) << alike("degenerate", counts.degenerate, stats.degenerate);
    EXPECT_EQ(counts.clipped_away, stats.clipped_away) << alike("clipped away", counts.clipped_away, stats.clipped_away);
    EXPECT_EQ(counts.clipped_cut, stats.clipped_cut) << alike("cut", counts.clipped_cut, stats.clipped_cut);
    EXPECT_EQ(fragments, stats.fragments) << alike("fragments", fragments, stats.fragments);

#ifdef MOTOR_HAVE_FAST_RENDERER
    FastOptions fast;
    fast.cull_back_faces = fast.cull_frustum = fast.cull_small = false;
    Framebuffer fast_target(scene.width, scene.height);
    const RenderStats f = render_fast(scene, 0, options, fast_target, fast);
    const auto fast_alike = [](const char* what, long long by_fast, long long by_render) {
        return std::string(what) + ": the fast renderer (its skips off) counts " + std::to_string(by_fast) +
               ", render() " + std::to_string(by_render);
    };
    EXPECT_EQ(f.triangles_in, stats.triangles_in) << fast_alike("triangles in", f.triangles_in, stats.triangles_in);
    EXPECT_EQ(f.drawn, stats.drawn) << fast_alike("drawn", f.drawn, stats.drawn);
    EXPECT_EQ(f.culled, stats.culled) << fast_alike("culled", f.culled, stats.culled);
    EXPECT_EQ(f.degenerate, stats.degenerate) << fast_alike("degenerate", f.degenerate, stats.degenerate);
    EXPECT_EQ(f.clipped_away, stats.clipped_away) << fast_alike("clipped away", f.clipped_away, stats.clipped_away);
    EXPECT_EQ(f.clipped_cut, stats.clipped_cut) << fast_alike("cut", f.clipped_cut, stats.clipped_cut);
    EXPECT_EQ(fast_target.depth, frame.depth) << "the fast renderer's depth buffer differs from render()'s";
#endif
}
