// The whole frame: where the three cameras put the bunny, the mirror camera, the blue
// light, textures only on their faces, work done once per vertex, a double-precision ray
// cast of the benchmark scene, and the report's figures against their golden images.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "motor/transform.hpp"
#include "test_support.hpp"

namespace {

using motor::test::asset;

motor::Scene load(const std::string& relative) {
    return motor::load_scene(asset(relative));
}

motor::Framebuffer draw(const motor::Scene& scene, int camera, motor::RenderStats* stats = nullptr,
                        std::optional<motor::RenderOptions> options = std::nullopt) {
    motor::Framebuffer frame(scene.width, scene.height);
    const motor::RenderStats s =
        motor::render(scene, camera, options ? *options : motor::render_options(scene), frame);
    if (stats) *stats = s;
    return frame;
}

/// What a frame builds on, each checked on a case worked by hand: "" when all give the hand
/// value, else a first line naming the broken stage and the test that shows it (streamed
/// first into a failed check's message, and only evaluated then), so that a wrong picture is
/// not blamed on the frame when the model matrix or the shading vertices are wrong.
std::string broken_stage() {
    try {
        const glm::vec4 p = motor::model_matrix({90, 0, 0}, {1, 2, 3}, 90) * glm::vec4(0, 1, 0, 1);
        if (glm::length(glm::vec3(p) - glm::vec3(2, 2, 3)) > 1e-5f)
            return "this test needs model_matrix(), which is broken: see Transform.ModelMatrixTurnsThenTranslates\n";
        if (motor::model_matrix({0, 0, 0}, {0, 0, 0}, 360.0f) != glm::mat4(1.0f))
            return "this test needs model_matrix(), which is broken: see Transform.TwelveTurnsOf30DegreesReturnExactly\n";
        motor::Mesh one;
        one.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
        one.normals = {{0, 0, 1}};
        one.triangles = {motor::Triangle{{{{0, 0}, {1, 0}, {2, 0}}}, 0}};
        std::vector<motor::ShadingVertex> vertices;
        std::vector<std::array<int, 3>> corners;
        motor::build_shading_vertices(one, vertices, corners);
        if (vertices.size() != 3 || corners.size() != 1)
            return "this test needs build_shading_vertices(), which is broken: see "
                   "SceneFile.ShadingVerticesAreTheDistinctPositionNormalPairs\n";
    } catch (const std::exception& e) {
        return std::string("this test needs a function that is not ready: ") + e.what() + "\n";
    }
    return "";
}

/// The covered pixels' bounding box: {x_min, y_min, x_max, y_max}, inclusive.
std::array<int, 4> coverage_box(const motor::Framebuffer& f) {
    std::array<int, 4> box{f.width, f.height, -1, -1};
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x)
            if (f.covered(x, y))
                box = {std::min(box[0], x), std::min(box[1], y), std::max(box[2], x),
                       std::max(box[3], y)};
    return box;
}

const double pi = 3.14159265358979323846;

/// The report's cameras written out again from the printed values (camera 2 read as
/// chapter 02 explains: exact 30°, translation (0, 0.5, −2)), in double: rows and translation.
struct DCamera {
    glm::dmat3 rows;  // rows[i] is row i
    glm::dvec3 t;
};
DCamera report_camera_double(int k) {
    const double c = std::cos(pi / 6), s = std::sin(pi / 6);
    switch (k) {
        case 1:
            return {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, -2}};
        case 2:
            return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}, {0, 0.5, -2}};
        default:
            return {{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {0, 0, -2}};
    }
}
glm::dvec3 to_camera(const DCamera& cam, const glm::dvec3& p) {
    return {glm::dot(cam.rows[0], p) + cam.t.x, glm::dot(cam.rows[1], p) + cam.t.y,
            glm::dot(cam.rows[2], p) + cam.t.z};
}
/// x' = x·f/−z, y' = y·f/−z, then the 400×400 viewport with y down.
glm::dvec2 to_device(const glm::dvec3& c, double width, double height) {
    const double f = 1.0 / std::tan(pi / 6);
    return {(c.x * f / -c.z + 1.0) * 0.5 * width, (1.0 - c.y * f / -c.z) * 0.5 * height};
}

}  // namespace

// The bunny's bounding-box centre (the world origin after normalisation) lands where the
// printed matrices put it: the image centre for cameras 1 and 3, and 0.5·f/2·200 = 86.6
// pixels above it for camera 2. And the drawn silhouette spans exactly the columns and rows
// of the bunny's projected vertices, computed here in double from the OBJ file.
TEST(FullScene, ThreeCamerasPutTheBunnyWhereThePrintedMatricesSay) {
    motor::test::points(4);
    const motor::Scene scene = load("scenes/report.json");
    // The normalisation done again, in double, from the file.
    const motor::Mesh raw = motor::load_obj(asset("meshes/bunny.obj"));
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const glm::vec3& p : raw.positions)
        lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double radius = 0;
    for (const glm::vec3& p : raw.positions)
        radius = std::max(radius, glm::length(glm::dvec3(p) - centre));

    const glm::dvec2 expected_centre[3] = {
        {200, 200}, {200, 200 - 0.5 * (1.0 / std::tan(pi / 6)) / 2 * 200}, {200, 200}};
    EXPECT_NEAR(expected_centre[1].y, 113.397, 1e-3)
        << "the test's own hand value (not your code): " << expected_centre[1].y;
    for (int k = 1; k <= 3; ++k) {
        const DCamera cam = report_camera_double(k);
        const glm::dvec2 c = to_device(to_camera(cam, {0, 0, 0}), 400, 400);
        EXPECT_NEAR(c.x, expected_centre[k - 1].x, 1e-9)
            << "the test's own double-precision camera " << k << " (not your code)";
        EXPECT_NEAR(c.y, expected_centre[k - 1].y, 1e-9)
            << "the test's own double-precision camera " << k << " (not your code)";
        // The scene's own matrices put the origin there too.
        const motor::SceneCamera& sc = scene.cameras[k - 1];
        const motor::ScreenVertex v = motor::to_screen(
            motor::projection_matrix(sc.projection) * sc.world_to_camera * glm::vec4(0, 0, 0, 1),
            {400, 400}, motor::ProjectionKind::perspective);
        EXPECT_NEAR(v.x, c.x, 1e-3) << "camera " << k << ": report.json's matrices put the world origin at x = "
                                    << v.x << " on the screen, the printed matrix at " << c.x;
        EXPECT_NEAR(v.y, c.y, 1e-3) << "camera " << k << ": report.json's matrices put the world origin at y = "
                                    << v.y << " on the screen, the printed matrix at " << c.y;

        glm::dvec2 dmin(1e30), dmax(-1e30);
        for (const glm::vec3& p : raw.positions) {
            const glm::dvec2 d =
                to_device(to_camera(cam, (glm::dvec3(p) - centre) / radius), 400, 400);
            dmin = glm::min(dmin, d), dmax = glm::max(dmax, d);
        }
        // Covered pixels are those whose centre i + ½ is inside: first ceil(min − ½), last
        // ceil(max − ½) − 1, clamped to the image; one pixel of slack for sub-pixel snapping.
        auto first = [](double at) {
            return std::clamp(static_cast<int>(std::ceil(at - 0.5)), 0, 399);
        };
        auto last = [](double at) {
            return std::clamp(static_cast<int>(std::ceil(at - 0.5)) - 1, 0, 399);
        };
        const auto box = coverage_box(draw(scene, k - 1));
        const std::string seen = "camera " + std::to_string(k) + ": the drawn bunny spans columns " +
                                 std::to_string(box[0]) + "-" + std::to_string(box[2]) + ", rows " +
                                 std::to_string(box[1]) + "-" + std::to_string(box[3]) + "; its projected vertices " +
                                 "span columns " + std::to_string(first(dmin.x)) + "-" + std::to_string(last(dmax.x)) +
                                 ", rows " + std::to_string(first(dmin.y)) + "-" + std::to_string(last(dmax.y)) +
                                 " (±1)";
        EXPECT_NEAR(box[0], first(dmin.x), 1) << broken_stage() << seen;
        EXPECT_NEAR(box[1], first(dmin.y), 1) << broken_stage() << seen;
        EXPECT_NEAR(box[2], last(dmax.x), 1) << broken_stage() << seen;
        EXPECT_NEAR(box[3], last(dmax.y), 1) << broken_stage() << seen;
        if (k == 2) {
            EXPECT_LT(dmin.y, 0.0)
                << "the test's own premise: camera 2 puts the ears above the image (not your code)";  // camera 2 sits low: the ears leave the top of the image
            EXPECT_EQ(box[1], 0)
                << broken_stage() << "camera 2 sits low: the bunny's ears leave the top of the image, so its first covered row is 0; seen " << box[1];
        }
    }
}

namespace {

/// The cube off-centre, lit by two lights, seen by `camera` (report camera 1 or 3), with
/// the lights' z negated when `mirror_lights`.
std::string cube_scene(int camera, bool mirror_lights) {
    const std::string z = mirror_lights ? "-" : "";
    const std::string w2c = camera == 1 ? "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]]"
                                        : "[[-1, 0, 0, 0], [0, 1, 0, 0], [0, 0, -1, -2]]";
    return R"({
      "materials": [{"name": "m", "ambient": 0.23125, "diffuse": 0.2775, "specular": 0.773911, "shininess": 89.6}],
      "meshes": [{"path": "meshes/cube.obj", "normals": "faces", "translation": [0.3, 0.2, 0], "textured_faces": "none"}],
      "lights": [{"name": "white", "position": [2, 2, )" +
           z + R"(2]},
                 {"name": "blue", "position": [-2, 0, )" +
           z + R"(1], "color": [0, 0, 1]}],
      "cameras": [{"world_to_camera": )" +
           w2c + R"(, "fov_y": 60}]
    })";
}

}  // namespace

// Camera 3 turns the world half way round about y. For an object symmetric under z → −z
// (the axis-aligned cube, moved off-centre in x and y), with the lights mirrored likewise,
// what camera 3 sees is what camera 1 sees mirrored left to right: the same pixels covered,
// the same colours.
TEST(FullScene, CameraThreeIsCameraOneMirroredForASymmetricCube) {
    motor::test::points(3);
    const motor::Scene a = motor::parse_scene(cube_scene(1, false), "a.json", asset("scenes"));
    const motor::Scene b = motor::parse_scene(cube_scene(3, true), "b.json", asset("scenes"));
    const motor::Framebuffer fa = draw(a, 0), fb = draw(b, 0);
    long long covered = 0, coverage_mismatch = 0;
    int worst = 0;
    const motor::Image ia = fa.to_image(), ib = fb.to_image();
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x) {
            const int mx = 399 - x;
            covered += fa.covered(x, y);
            coverage_mismatch += fa.covered(x, y) != fb.covered(mx, y);
            const motor::Rgb8 p = ia.at(x, y), q = ib.at(mx, y);
            worst =
                std::max({worst, std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
        }
    EXPECT_GT(covered, 20000)
        << broken_stage() << "the cube seen by camera 1 covers only " << covered << " pixels, expected more than 20000";
    EXPECT_EQ(coverage_mismatch, 0)
        << broken_stage() << coverage_mismatch << " pixels are covered in camera 1's picture but not at the mirrored place in camera 3's (or the other way): camera 3 turns the world half round y";
    EXPECT_LE(worst, 1)
        << broken_stage() << "camera 3's picture, mirrored left to right, differs from camera 1's by up to " << worst << " (8-bit), expected at most 1: are the lights and normals in camera space?";  // float rounding of mirrored sums, at most one 8-bit step
    // And it is not trivially so: the cube is off-centre, so the unmirrored images differ.
    EXPECT_GT(motor::compare_images(ia, ib).pct_diff, 10.0)
        << "the test's own premise: the off-centre cube looks different from cameras 1 and 3 before mirroring";
}

// The blue light is (0,0,1): turning it off can change the blue channel only, and only
// downwards; red and green stay bit for bit.
TEST(FullScene, BlueLightOffChangesOnlyTheBlueChannel) {
    motor::test::points(2);
    motor::Scene scene = load("scenes/report.json");
    const motor::Framebuffer on = draw(scene, 0);
    motor::find_light(scene, "blue")->on = false;
    const motor::Framebuffer off = draw(scene, 0);
    long long changed = 0;
    for (std::size_t i = 0; i < on.color.size(); ++i) {
        ASSERT_EQ(on.color[i].r, off.color[i].r)
            << broken_stage() << "pixel (" << i % on.width << ", " << i / on.width << "): red " << on.color[i].r << " with the blue light on, " << off.color[i].r << " off; the blue light (0, 0, 1) adds no red";
        ASSERT_EQ(on.color[i].g, off.color[i].g)
            << broken_stage() << "pixel (" << i % on.width << ", " << i / on.width << "): green " << on.color[i].g << " with the blue light on, " << off.color[i].g << " off; the blue light adds no green";
        ASSERT_LE(off.color[i].b, on.color[i].b)
            << broken_stage() << "pixel (" << i % on.width << ", " << i / on.width << "): more blue with the blue light off (" << off.color[i].b << ") than on (" << on.color[i].b << ")";
        changed += off.color[i].b < on.color[i].b;
    }
    EXPECT_GT(changed, 1000)
        << broken_stage() << "the blue light off changed only " << changed << " pixels' blue, expected more than 1000: does render() skip a light that is off, and use one that is on?";
}

// The texture shows on its 72 faces and nowhere else: with a black and with a white 1×1
// texture, the pixels that differ all lie where those 72 faces project; a white texture
// read nearest gives albedo exactly 1, the same image as no texture at all.
TEST(FullScene, TextureOnlyOnTheFacesThatCarryIt) {
    motor::test::points(4);
    motor::Scene scene = load("scenes/report.json");
    scene.sampler.filter = motor::Filter::nearest;
    motor::RenderOptions options = motor::render_options(scene);
    const motor::Framebuffer plain = draw(scene, 0, nullptr, [&] {
        auto o = options;
        o.textures = false;
        return o;
    }());
    scene.materials[1].texture = std::make_shared<const motor::Texture>(motor::Texture{1, 1, {glm::vec3(1.0f)}});
    const motor::Framebuffer white = draw(scene, 0, nullptr, options);
    EXPECT_TRUE(white.color == plain.color)
        << broken_stage() << "a white 1x1 texture read nearest gives albedo exactly 1: the picture should be the "
        << "one with no texture at all, bit for bit (does the texel multiply the specular term, or the colour "
        << "after lighting?)";
    scene.materials[1].texture = std::make_shared<const motor::Texture>(motor::Texture{1, 1, {glm::vec3(0.0f)}});
    const motor::Framebuffer black = draw(scene, 0, nullptr, options);

    // Where the 72 faces fall on the screen, whatever is in front of them.
    motor::Scene patch = scene;
    motor::Mesh& mesh = patch.objects[0].mesh;
    std::vector<motor::Triangle> kept;
    for (const motor::Triangle& t : mesh.triangles)
        if (motor::carries_texture(t)) kept.push_back(t);
    ASSERT_EQ(kept.size(), 72u)
        << "report.json: 72 faces carry a texture, seen " << kept.size();
    mesh.triangles = kept;
    motor::build_shading_vertices(mesh, patch.objects[0].vertices,
                                  patch.objects[0].triangle_vertices);
    const motor::Framebuffer where = draw(patch, 0);

    long long differ = 0, outside = 0;
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x) {
            const std::size_t i = black.index(x, y);
            if (black.color[i] == white.color[i]) continue;
            ++differ;
            outside += !where.covered(x, y);
        }
    EXPECT_GT(differ, 500)
        << broken_stage() << "a black and a white texture differ in only " << differ << " pixels, expected more than 500: are the 72 faces sampled (uv interpolated, the texel as albedo)?";
    EXPECT_EQ(outside, 0)
        << broken_stage() << outside << " pixels outside the 72 textured faces changed with the texture: a face without uvs is never sampled";
}

// What is per vertex is done once per vertex: Gouraud evaluates the model 1,839 times for
// the bunny (its distinct vertices, not 3 × 3,674 corners), flat once per drawn triangle,
// Phong never before the pixel loop. And the counts add up.
TEST(FullScene, WorkIsDoneOncePerVertexAndCountsAddUp) {
    motor::test::points(4);
    motor::Scene scene = load("scenes/report.json");
    motor::RenderStats stats;
    for (motor::ShadingMode mode :
         {motor::ShadingMode::flat, motor::ShadingMode::gouraud, motor::ShadingMode::phong}) {
        scene.shading = mode;
        const motor::Framebuffer f = draw(scene, 0, &stats);
        EXPECT_EQ(stats.triangles_in, 3674)
            << ::testing::PrintToString(mode) << ": the bunny has 3674 triangles in, seen " << stats.triangles_in;
        EXPECT_EQ(stats.drawn + stats.culled + stats.degenerate + stats.clipped_away, stats.triangles_in)
            << ::testing::PrintToString(mode) << ": drawn " << stats.drawn << " + culled " << stats.culled
            << " + degenerate " << stats.degenerate << " + clipped away " << stats.clipped_away
            << " should add up to the triangles in, " << stats.triangles_in;
        EXPECT_LE(stats.fragments_shaded, stats.fragments)
            << ::testing::PrintToString(mode) << ": " << stats.fragments_shaded << " fragments shaded of " << stats.fragments << ": a fragment is shaded at most once";
        EXPECT_LE(stats.pixels_covered, stats.fragments_shaded)
            << ::testing::PrintToString(mode) << ": " << stats.pixels_covered << " pixels covered but only " << stats.fragments_shaded << " fragments shaded";
        long long covered = 0;
        for (int y = 0; y < 400; ++y)
            for (int x = 0; x < 400; ++x) covered += f.covered(x, y);
        EXPECT_EQ(stats.pixels_covered, covered)
            << ::testing::PrintToString(mode) << ": the statistics say " << stats.pixels_covered << " pixels covered, the frame has " << covered;
        const long long expected_lit = mode == motor::ShadingMode::gouraud ? 1839
                                       : mode == motor::ShadingMode::flat  ? stats.drawn
                                                                           : 0;
        EXPECT_EQ(stats.vertices_lit, expected_lit)
            << broken_stage() << ::testing::PrintToString(mode) << ": the model was evaluated " << stats.vertices_lit << " times before the pixels, expected " << expected_lit << " (Gouraud: once per distinct vertex, 1839; flat: once per drawn triangle; Phong: never)";
    }
}

// The bunny is closed, so culling back faces may not change the picture (DESIGN.md) — and
// it drops more than half of the triangles: an eye at a finite distance sees less than half
// of a closed surface (61% are back faces from camera 1).
TEST(FullScene, BackFaceCullingKeepsTheImageOfAClosedMesh) {
    motor::test::points(3);
    motor::Scene scene = load("scenes/report.json");
    motor::RenderStats all, culled;
    const motor::Image a = draw(scene, 0, &all).to_image();
    scene.cull = motor::CullMode::back;
    const motor::Image b = draw(scene, 0, &culled).to_image();
    EXPECT_EQ(all.culled, 0)
        << "without culling no triangle is culled, seen " << all.culled;
    EXPECT_GT(culled.culled, 3674 / 2)
        << broken_stage() << "back-face culling dropped " << culled.culled << " of 3674 triangles, expected more than half (61% are back faces from camera 1): is the winding tested in screen space?";
    EXPECT_LT(culled.culled, 3674 * 2 / 3)
        << broken_stage() << "back-face culling dropped " << culled.culled << " of 3674 triangles, expected fewer than two thirds: front faces dropped too?";
    EXPECT_LT(culled.fragments, all.fragments)
        << "culling should leave fewer fragments: " << culled.fragments << " with, " << all.fragments << " without";
    EXPECT_TRUE(a.pixels == b.pixels)
        << broken_stage() << "culling back faces changed the picture of the closed bunny: every back face is "
        << "hidden by a front face, so only back faces may be dropped";
}

// An eye inside the bunny, near plane 0.1: triangles behind the eye are dropped whole,
// triangles through the near plane are cut, and nothing comes out NaN.
TEST(FullScene, NearPlaneClippingIsCounted) {
    motor::test::points(3);
    motor::Scene scene = load("scenes/report.json");
    scene.cameras[0].world_to_camera =
        motor::world_to_camera(motor::look_at_frame({0, 0.1f, 0.05f}, {0, 0.1f, -1}, {0, 1, 0}));
    motor::RenderStats stats;
    const motor::Framebuffer f = draw(scene, 0, &stats);
    EXPECT_GT(stats.clipped_away, 100)
        << broken_stage() << "an eye inside the bunny: only " << stats.clipped_away << " triangles dropped whole behind the near plane, expected more than 100";
    EXPECT_GT(stats.clipped_cut, 0)
        << broken_stage() << "an eye inside the bunny: no triangle was cut by the near plane";
    EXPECT_GT(stats.pixels_covered, 1000)
        << broken_stage() << "an eye inside the bunny: only " << stats.pixels_covered << " pixels covered, expected more than 1000";
    for (const glm::vec3& c : f.color)
        ASSERT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))
            << broken_stage() << "an eye inside the bunny: a pixel is " << c << ", not finite (a clipped vertex with w = 0?)";
}

// Chapter 06 draws a lit mesh its own way (Gouraud per corner, not per vertex); the full
// pipeline must make the same pictures, within one 8-bit step where float sums round apart.
// On the bunny (one normal per position) and on the cube with face normals, where a corner's
// normal index is not its position index and one position has three normals (seen by
// camera 2, untextured, the cube's own turn done beforehand so both draw the same mesh).
TEST(FullScene, AgreesWithChapter06sDrawLitMesh) {
    motor::test::points(3);
    motor::Scene bench = load("scenes/bench.json");
    motor::Scene cube = load("scenes/cube.json");
    {
        motor::SceneObject& o = cube.objects[0];
        const glm::mat4 model = motor::model_matrix(o.rotation, o.translation, o.turn_y);
        for (glm::vec3& p : o.mesh.positions) p = glm::vec3(model * glm::vec4(p, 1.0f));
        for (const motor::Triangle& t : o.mesh.triangles)
            o.mesh.normals[t.corners[0].normal] = motor::face_normal(motor::triangle_positions(o.mesh, t));
        o.rotation = glm::vec3(0.0f);
    }
    const std::pair<motor::Scene*, int> cases[] = {{&bench, 0}, {&cube, 1}};
    for (const auto& [scene, camera] : cases)
        for (motor::ShadingMode mode :
             {motor::ShadingMode::flat, motor::ShadingMode::gouraud, motor::ShadingMode::phong}) {
            scene->shading = mode;
            motor::RenderOptions options = motor::render_options(*scene);
            options.textures = false;
            const motor::Image ours = draw(*scene, camera, nullptr, options).to_image();
            motor::Framebuffer theirs(400, 400);
            motor::ShadingOptions so;
            so.mode = mode;
            motor::Projection p = scene->cameras[camera].projection;
            p.aspect = 1.0f;
            const motor::SceneObject& o = scene->objects[0];
            motor::draw_lit_mesh(o.mesh, scene->materials[o.material].material, scene->lighting,
                                 scene->cameras[camera].world_to_camera, p, so, theirs);
            const motor::ImageError e = motor::compare_images(ours, theirs.to_image());
            const std::string what = scene->file + ", " + ::testing::PrintToString(mode) + " shading";
            EXPECT_LE(e.max_abs, 1) << what << ": render() and draw_lit_mesh() differ by up to " << e.max_abs
                                    << " (8-bit) in " << e.pct_diff << "% of the pixels";
            EXPECT_EQ(e.coverage_mismatch, 0) << broken_stage() << what << ": render() and draw_lit_mesh() cover "
                                              << "different pixels (" << e.coverage_mismatch << ")";
            EXPECT_LT(e.pct_diff, 0.1) << broken_stage() << what << ": render() and draw_lit_mesh() differ in "
                                       << e.pct_diff << "% of the pixels, expected under 0.1%";
        }
}

namespace {

/// The nearest hit of the ray from the origin along `d` with the triangle (Möller–Trumbore
/// in double): distance t and barycentric weights, or t = ∞.
struct Hit {
    double t = std::numeric_limits<double>::infinity();
    glm::dvec3 bary{0};
    int triangle = -1;
};
void intersect(const glm::dvec3& d, const std::array<glm::dvec3, 3>& p, int index, Hit& best) {
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec3 q = glm::cross(d, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-18) return;
    const glm::dvec3 s = -p[0];  // ray origin (the eye) minus p0
    const double u = glm::dot(s, q) / det;
    const glm::dvec3 r = glm::cross(s, e1);
    const double v = glm::dot(d, r) / det;
    const double t = glm::dot(e2, r) / det;
    if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= best.t) return;
    best = {t, {1 - u - v, u, v}, index};
}

/// Eqs. (2)–(5) as DESIGN.md states them for the benchmark, in double: r = reflect(−l, n),
/// with the specular term left out where n·l ≤ 0 (Motor's stated rule).
glm::dvec3 phong_double(const glm::dvec3& p, const glm::dvec3& n, const motor::Material& m,
                        const std::vector<std::pair<glm::dvec3, glm::dvec3>>& lights) {
    glm::dvec3 color = glm::dvec3(m.ambient) * 1.0;
    const glm::dvec3 v = glm::normalize(-p);
    for (const auto& [position, radiance] : lights) {
        const glm::dvec3 l = glm::normalize(position - p);
        const double nl = glm::dot(n, l);
        if (nl <= 0) continue;
        color += glm::dvec3(m.diffuse) * radiance * nl;
        const glm::dvec3 r = glm::reflect(-l, n);
        const double rv = glm::dot(r, v);
        if (rv > 0)
            color +=
                glm::dvec3(m.specular) * radiance * std::pow(rv, static_cast<double>(m.shininess));
    }
    return glm::clamp(color, 0.0, 1.0);
}

}  // namespace

// The benchmark scene against a ray cast done here in double precision: for pixels on a
// grid, the nearest triangle hit through the pixel centre, the normal interpolated with the
// hit's exact barycentric weights, and the Phong model. Pixels whose hit is close to a
// triangle edge are skipped (there a sub-pixel shift may pick the neighbour). Every other
// pixel must be within one 8-bit step in each channel (the two sides round nearly equal
// values on either side of a half).
TEST(FullScene, BenchPixelsMatchADoublePrecisionRayCast) {
    motor::test::points(5);
    const motor::Scene scene = load("scenes/bench.json");
    const motor::Image image = draw(scene, 0).to_image();
    const motor::Mesh& mesh = scene.objects[0].mesh;
    const glm::dvec3 t(0, 0, -2.5);  // world → camera: a translation only
    std::vector<std::array<glm::dvec3, 3>> tris;
    for (const motor::Triangle& tri : mesh.triangles) {
        const auto p = motor::triangle_positions(mesh, tri);
        tris.push_back({glm::dvec3(p[0]) + t, glm::dvec3(p[1]) + t, glm::dvec3(p[2]) + t});
    }
    const std::vector<std::pair<glm::dvec3, glm::dvec3>> lights = {
        {glm::dvec3(2, 2, 2) + t, {1, 1, 1}}, {glm::dvec3(-2, 0, 1) + t, {0, 0, 1}}};
    const double f = 1.0 / std::tan(pi / 6);
    int checked = 0, worst = 0;
    for (int y = 3; y < 400; y += 7)
        for (int x = 3; x < 400; x += 7) {
            // The ray through the centre of pixel (x, y): device → NDC → camera direction.
            const double xn = (x + 0.5) / 200.0 - 1.0, yn = 1.0 - (y + 0.5) / 200.0;
            const glm::dvec3 d(xn / f, yn / f, -1.0);
            Hit hit;
            for (std::size_t i = 0; i < tris.size(); ++i)
                intersect(d, tris[i], static_cast<int>(i), hit);
            const motor::Rgb8 got = image.at(x, y);
            if (hit.triangle < 0) {
                EXPECT_EQ(got, motor::Rgb8{}) << broken_stage() << "pixel (" << x << ", " << y << "): the ray cast "
                                              << "hits nothing there, so the background (black)";
                continue;
            }
            if (std::min({hit.bary.x, hit.bary.y, hit.bary.z}) < 0.02) continue;
            const auto& c = mesh.triangles[hit.triangle].corners;
            glm::dvec3 n(0);
            for (int k = 0; k < 3; ++k) n += hit.bary[k] * glm::dvec3(mesh.normals[c[k].normal]);
            const glm::dvec3 color =
                phong_double(hit.t * d, glm::normalize(n), scene.materials[0].material, lights);
            const int want[3] = {static_cast<int>(std::lround(color.r * 255)),
                                 static_cast<int>(std::lround(color.g * 255)),
                                 static_cast<int>(std::lround(color.b * 255))};
            const int diff = std::max(
                {std::abs(got.r - want[0]), std::abs(got.g - want[1]), std::abs(got.b - want[2])});
            worst = std::max(worst, diff);
            EXPECT_LE(diff, 1) << broken_stage() << "pixel (" << x << ", " << y << "): drawn "
                               << ::testing::PrintToString(got) << ", the double-precision ray cast with the Phong "
                               << "model gives Rgb8(" << want[0] << ", " << want[1] << ", " << want[2]
                               << "), " << diff << " levels apart (expected at most 1)";
            ++checked;
        }
    EXPECT_GT(checked, 300)
        << "only " << checked << " grid pixels were compared with the ray cast, expected more than 300";
    RecordProperty("worst_8bit_difference", worst);
}

// Figs. 8, 9 and 10 as Motor renders them, held against the images looked at and kept.
TEST(FullScene, FiguresMatchTheirGoldenImages) {
    motor::test::points(3);
    // The stages the figures are made of, checked first: a broken model matrix is named as
    // such rather than as three figures that differ.
    const std::string stage = broken_stage();
    ASSERT_TRUE(stage.empty()) << stage << "figs. 8, 9 and 10 are drawn with it, so they cannot match their golden images";
    motor::Scene cube = load("scenes/cube.json");
    motor::test::expect_matches_golden(draw(cube, 0).to_image(), "08_full_scene_fig8_cube");
    const motor::Scene bunny = load("scenes/report.json");
    motor::test::expect_matches_golden(draw(bunny, 0).to_image(), "08_full_scene_fig9_camera1");
    motor::test::expect_matches_golden(draw(bunny, 1).to_image(), "08_full_scene_fig10_camera2");
}

// A camera the scene does not have is an error, not a crash.
TEST(FullScene, CameraOutOfRangeIsAnError) {
    motor::test::points(1);
    const motor::Scene scene = load("scenes/bench.json");
    motor::Framebuffer f(8, 8);
    EXPECT_THROW(motor::render(scene, 1, motor::render_options(scene), f), motor::Error)
        << "bench.json has one camera: render() with camera index 1 must throw motor::Error";
    EXPECT_THROW(motor::render(scene, -1, motor::render_options(scene), f), motor::Error)
        << "render() with camera index -1 must throw motor::Error";
}

namespace {

/// A scene of the cube (face normals, no texture unless `textured`), material `material`,
/// white lights all round (so that some face's centroid sees a highlight), seen by `world_to_camera` (three rows of four numbers).
std::string lit_cube_scene(const std::string& world_to_camera, const std::string& material, bool textured,
                           const std::string& shading) {
    return R"({
      "ambient": [1, 1, 1], "shading": ")" + shading + R"(",
      "materials": [)" + material + R"(],
      "meshes": [{"path": "meshes/cube.obj", "normalize": "none", "normals": "faces", "rotation": [25, -35, 0],
                  "textured_faces": ")" + (textured ? "all" : "none") + R"("}],
      "lights": [{"name": "a", "position": [1, 1, 3]}, {"name": "b", "position": [-3, -2, 1]},
                 {"name": "c", "position": [3, -2, 1]}, {"name": "d", "position": [-3, 2, 1]}],
      "cameras": [{"world_to_camera": )" + world_to_camera + R"(, "fov_y": 60}]
    })";
}

motor::ShadingMode shading_named(const std::string& name) {
    return name == "flat" ? motor::ShadingMode::flat
                          : name == "gouraud" ? motor::ShadingMode::gouraud : motor::ShadingMode::phong;
}

}  // namespace

// The scene format takes any invertible world → camera matrix, and the report's printed
// camera 2 is not quite a rotation. Under a matrix that scales and shears, a surface's
// normal is not the normal carried by the matrix: it must stay perpendicular to the moved
// surface. Here the camera scales z by ½ and shears y by z; the same cube moved into camera
// space by hand (its corners by model-to-camera, its normals recomputed as the face normals
// of the moved triangles, the light moved too) and drawn with the identity camera must give
// the same picture.
TEST(FullScene, NormalsFollowACameraThatIsNotARotation) {
    motor::test::points(3);
    const std::string sheared = "[[1, 0, 0, 0], [0, 1, 0.6, 0], [0, 0, 0.5, -2.5]]";
    const std::string identity = "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]";
    const std::string material =
        R"({"name": "m", "ambient": 0.1, "diffuse": 0.5, "specular": 0.7, "shininess": 8})";
    for (const std::string shading : {"gouraud", "phong"}) {
        const motor::Scene scene =
            motor::parse_scene(lit_cube_scene(sheared, material, false, shading), "sheared.json", asset("scenes"));
        motor::Scene moved = motor::parse_scene(lit_cube_scene(identity, material, false, shading), "moved.json",
                                                asset("scenes"));
        const motor::SceneObject& o = scene.objects[0];
        const glm::mat4 model_to_camera =
            scene.cameras[0].world_to_camera * motor::model_matrix(o.rotation, o.translation, o.turn_y);
        motor::SceneObject& m = moved.objects[0];
        m.rotation = glm::vec3(0.0f);
        for (glm::vec3& p : m.mesh.positions) p = glm::vec3(model_to_camera * glm::vec4(p, 1.0f));
        for (const motor::Triangle& t : m.mesh.triangles)
            m.mesh.normals[t.corners[0].normal] = motor::face_normal(motor::triangle_positions(m.mesh, t));
        for (motor::Light& l : moved.lighting.lights)
            l.position = glm::vec3(scene.cameras[0].world_to_camera * glm::vec4(l.position, 1.0f));
        const motor::Image through = draw(scene, 0).to_image();
        const motor::Image by_hand = draw(moved, 0).to_image();
        const motor::ImageError e = motor::compare_images(through, by_hand);
        long long covered = 0;
        for (const motor::Rgb8& p : by_hand.pixels) covered += p != motor::Rgb8{};
        ASSERT_GT(covered, 10000) << broken_stage() << shading << ": the cube covers only " << covered
                                  << " pixels, expected more than 10000";
        EXPECT_EQ(e.coverage_mismatch, 0) << broken_stage() << shading << ": drawn through the shearing camera and "
                                          << "moved by hand, the cube covers different pixels ("
                                          << e.coverage_mismatch << ")";
        EXPECT_LE(e.max_abs, 1) << broken_stage() << shading << ": drawn through the shearing camera, the cube differs by up to "
                                << e.max_abs << " (8-bit) from the cube moved into camera space by hand, in "
                                << e.pct_diff << "% of the pixels: normals go to camera space by the inverse "
                                << "transpose of the model-view 3x3, and are renormalised";
    }
}

// The texture's albedo multiplies the ambient and diffuse terms, never the highlight, in
// every shading mode. Flat and Gouraud light before they know the texel, so they must keep
// the two parts apart: with a black texture (albedo 0) the cube is left with its highlight
// alone, which is the picture of the same cube with no texture and no ambient or diffuse
// coefficient.
TEST(FullScene, TexturedHighlightIsNotTintedUnderFlatAndGouraud) {
    motor::test::points(3);
    const std::string camera = "[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2]]";
    const std::string textured = R"({"name": "m", "ambient": 0.2, "diffuse": 0.5, "specular": 0.7, "shininess": 1,
                                     "texture": "textures/material1.png"})";
    const std::string highlight_only =
        R"({"name": "m", "ambient": 0, "diffuse": 0, "specular": 0.7, "shininess": 1})";
    for (const std::string shading : {"flat", "gouraud", "phong"}) {
        motor::Scene black = motor::parse_scene(lit_cube_scene(camera, textured, true, shading), "black.json",
                                                asset("scenes"));
        black.materials[0].texture = std::make_shared<const motor::Texture>(motor::Texture{1, 1, {glm::vec3(0.0f)}});
        const motor::Scene bare = motor::parse_scene(lit_cube_scene(camera, highlight_only, false, shading),
                                                     "bare.json", asset("scenes"));
        ASSERT_EQ(black.shading, shading_named(shading))
            << "the test's scene should say \"shading\": \"" << shading << "\"";
        const motor::Framebuffer a = draw(black, 0), b = draw(bare, 0);
        float brightest = 0.0f, worst = 0.0f;
        int worst_at = -1;
        for (std::size_t i = 0; i < a.color.size(); ++i) {
            brightest = std::max(brightest, b.color[i].r);
            const float d = glm::length(a.color[i] - b.color[i]);
            if (d > worst) worst = d, worst_at = static_cast<int>(i);
        }
        ASSERT_GT(brightest, 0.05f) << broken_stage() << shading << ": the scene has no highlight to look at";
        EXPECT_LT(worst, 1e-5f) << shading << ": pixel (" << worst_at % 400 << ", " << worst_at / 400
                                << ") of the black-textured cube is " << a.color[worst_at].r << ", expected "
                                << b.color[worst_at].r
                                << ", its highlight alone (0 means the albedo multiplied the specular term)";
    }
}

// Flat shading lights a triangle once, at its centroid, with its face normal. One triangle
// facing the eye at z = −3 (camera = world), a purely diffuse material (κ_D = 1) and a light
// near its right corner at (2, −1, −2): n·l at the centroid (0, −⅓, −3) is
// 1/|(2, −⅔, 1)| = 3/7 = 0.428571; at the first corner it would be 1/√10 = 0.316228.
TEST(FullScene, FlatShadingIsLitAtTheCentroid) {
    motor::test::points(3);
    const std::string text = R"({
      "ambient": [0, 0, 0], "shading": "flat",
      "materials": [{"name": "m", "ambient": 0, "diffuse": 1, "specular": 0, "shininess": 1}],
      "meshes": [{"path": "meshes/cube.obj", "normalize": "none", "normals": "faces", "textured_faces": "none"}],
      "lights": [{"name": "near", "position": [2, -1, -2]}],
      "cameras": [{"world_to_camera": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], "fov_y": 60}]
    })";
    motor::Scene scene = motor::parse_scene(text, "one_triangle.json", asset("scenes"));
    motor::SceneObject& o = scene.objects[0];
    o.mesh.positions = {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}};
    o.mesh.normals = {{0, 0, 1}};
    motor::Triangle t;
    t.corners = {motor::Corner{0, 0, -1}, motor::Corner{1, 0, -1}, motor::Corner{2, 0, -1}};
    o.mesh.triangles = {t};
    motor::build_shading_vertices(o.mesh, o.vertices, o.triangle_vertices);
    const motor::Framebuffer f = draw(scene, 0);
    const double expected = 3.0 / 7.0;
    long long covered = 0;
    for (int y = 0; y < f.height; ++y)
        for (int x = 0; x < f.width; ++x) {
            if (!f.covered(x, y)) continue;
            ++covered;
            const float got = f.color[f.index(x, y)].r;
            ASSERT_NEAR(got, expected, 1e-6)
                << "pixel (" << x << ", " << y << "): flat colour " << got << ", expected " << expected
                << " = n·l at the centroid (0, -1/3, -3) towards the light (2, -1, -2); 0.316228 is n·l at the "
                   "first corner";
        }
    EXPECT_GT(covered, 1000)
        << broken_stage() << "the triangle covers only " << covered << " pixels, expected more than 1000";
}
