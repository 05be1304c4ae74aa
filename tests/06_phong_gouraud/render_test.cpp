// Chapter 06's graded suite, part 2: lit meshes on the screen — lights on and off, energy,
// the unlit side, the bunny's goldens, and the chapter program.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/projection.hpp"
#include "motor/shading.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace motor;

namespace {

Mesh report_bunny() {
    Mesh bunny = load_obj(test::asset("meshes/bunny.obj"));
    normalize_to_unit_radius(bunny, 1.0f);
    ensure_vertex_normals(bunny, NormalWeighting::area);
    return bunny;
}

Projection report_projection() { return perspective_fov(60.0f, 1.0f, 0.1f, 100.0f); }

Framebuffer draw(const Mesh& mesh, const Material& material, const Lighting& lighting, ShadingMode mode,
                 SpecularModel specular = SpecularModel::phong, const glm::mat4& camera = report_camera(1),
                 CullMode cull = CullMode::none) {
    Framebuffer fb(400, 400);
    ShadingOptions options;
    options.mode = mode;
    options.specular = specular;
    options.raster.cull = cull;
    draw_lit_mesh(mesh, material, lighting, camera, report_projection(), options, fb);
    return fb;
}

/// A UV sphere of radius 1 around `centre` with the exact normals (the unit directions)
/// at its vertices, outward.
Mesh uv_sphere(const glm::vec3& centre, int stacks, int slices) {
    Mesh m;
    auto index = [&](int i, int j) {
        if (i == 0) return 0;
        if (i == stacks) return 1 + (stacks - 1) * slices;
        return 1 + (i - 1) * slices + (j % slices);
    };
    std::vector<glm::vec3> directions{{0, 0, 1}};
    for (int i = 1; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            const double theta = std::numbers::pi * i / stacks, phi = 2 * std::numbers::pi * j / slices;
            directions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        }
    directions.emplace_back(0, 0, -1);
    for (const glm::vec3& d : directions) m.positions.push_back(centre + d);
    m.normals = directions;
    auto tri = [&](int a, int b, int c) {
        Triangle t;
        t.corners = {Corner{a, a, -1}, Corner{b, b, -1}, Corner{c, c, -1}};
        m.triangles.push_back(t);
    };
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            if (i != 0) tri(index(i, j), index(i + 1, j), index(i, j + 1));
            if (i != stacks - 1) tri(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1));
        }
    m.groups = {Group{}};
    return m;
}

/// The name of a shading mode, as the options give it ("gouraud").
std::string name_of(ShadingMode mode) { return ::testing::PrintToString(mode); }

/// What the drawings below build on, each checked on one hand-computed case: "" when all give
/// the hand value, else a first line naming the broken stage and the test that shows it. Streamed
/// first into a failed check's message (only then evaluated), so that a picture that is wrong
/// because the model is wrong is not blamed on the drawing.
std::string broken_stage() {
    try {
        const std::vector<LightInCamera> on_n{{{0, 0, 5}, glm::vec3(1.0f)}};
        const glm::vec3 head_on = phong_model(report_material(1), glm::vec3(1), {0, 0, -2}, {0, 0, 1}, glm::vec3(1),
                                              on_n, SpecularModel::phong);
        if (glm::length(head_on - glm::vec3(1.2f)) > 1e-5f)
            return "this test needs phong_model(), which is broken (material 1, light and eye on n: " +
                   ::testing::PrintToString(head_on) + ", expected 1.2): see the PhongModel tests\n";
        const std::vector<LightInCamera> lights = lights_in_camera(report_lighting(), report_camera(1));
        if (lights.size() != 2 || lights[0].position != glm::vec3(2, 2, 0))
            return "this test needs lights_in_camera(), which is broken: see "
                   "LightsInCamera.OnlyTheLightsThatAreOnInCameraSpace\n";
        if (normal_matrix(glm::mat4(1.0f)) != glm::mat3(1.0f))
            return "this test needs normal_matrix(), which is broken (the identity's is not the identity): see "
                   "NormalMatrix.NormalsStayPerpendicularUnderTheReportsPrintedCamera2\n";
    } catch (const std::exception& e) {
        return std::string("this test needs a function that is not ready: ") + e.what() + "\n";
    }
    return "";
}

/// True when the two framebuffers hold the same bits in channel `c` of every pixel.
bool channel_identical(const Framebuffer& a, const Framebuffer& b, int c) {
    for (std::size_t i = 0; i < a.color.size(); ++i)
        if (std::memcmp(&a.color[i][c], &b.color[i][c], sizeof(float)) != 0) return false;
    return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Lights on and off

TEST(Lights, BlueOffLeavesRedAndGreenBitIdentical) {
    test::points(4);
    // The blue light's radiance is (0, 0, 1): its red and green contributions are exact
    // zeros, and x + 0 = x in floating point, so switching it off must not move a single bit
    // of red or green — in any shading mode — while blue changes.
    const Mesh bunny = report_bunny();
    const Lighting both = report_lighting();
    Lighting off = both;
    off.lights[1].on = false;
    ASSERT_EQ(off.lights[1].name, "blue") << "report_lighting()'s second light is the blue one, seen \""
                                          << off.lights[1].name << "\"";
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        const Framebuffer a = draw(bunny, report_material(2), both, mode);
        const Framebuffer b = draw(bunny, report_material(2), off, mode);
        EXPECT_TRUE(channel_identical(a, b, 0))
            << broken_stage() << name_of(mode) << ": switching the blue light (radiance (0, 0, 1)) off changed the "
            << "red channel; its red contribution is an exact 0, so red must stay bit for bit (a light that is off "
            << "adds nothing; a light's colour multiplies each channel on its own)";
        EXPECT_TRUE(channel_identical(a, b, 1))
            << broken_stage() << name_of(mode) << ": switching the blue light off changed the green channel, which "
            << "must stay bit for bit";
        EXPECT_FALSE(channel_identical(a, b, 2))
            << broken_stage() << name_of(mode) << ": switching the blue light off left blue unchanged: is a light "
            << "that is off still skipped by lights_in_camera(), and one that is on used?";
        // ... and in the 8-bit image too.
        const Image ia = a.to_image(), ib = b.to_image();
        for (std::size_t i = 0; i < ia.pixels.size(); ++i) {
            ASSERT_EQ(ia.pixels[i].r, ib.pixels[i].r)
                << name_of(mode) << ", 8-bit pixel (" << i % 400 << ", " << i / 400 << "): red " << int(ia.pixels[i].r)
                << " with the blue light, " << int(ib.pixels[i].r) << " without; expected the same";
            ASSERT_EQ(ia.pixels[i].g, ib.pixels[i].g)
                << name_of(mode) << ", 8-bit pixel (" << i % 400 << ", " << i / 400 << "): green "
                << int(ia.pixels[i].g) << " with the blue light, " << int(ib.pixels[i].g) << " without";
        }
    }
}

TEST(Lights, ALightThatIsOffIsALightThatIsNotThere) {
    test::points(3);
    const Mesh bunny = report_bunny();
    Lighting with = report_lighting();
    with.lights.insert(with.lights.begin() + 1, Light{"red", {0, 3, 1}, {1, 0, 0}, 2.0f, false});
    const Lighting without = report_lighting();
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
        const Framebuffer a = draw(bunny, report_material(1), with, mode);
        const Framebuffer b = draw(bunny, report_material(1), without, mode);
        for (int c = 0; c < 3; ++c)
            EXPECT_TRUE(channel_identical(a, b, c))
                << broken_stage() << name_of(mode) << ", channel " << "rgb"[c] << ": a red light that is off "
                << "changed the picture; a light with on = false must be left out entirely";
        // Switched on, the same light changes the picture (so the test can fail).
        with.lights[1].on = true;
        EXPECT_FALSE(channel_identical(draw(bunny, report_material(1), with, mode), b, 0))
            << broken_stage() << name_of(mode) << ": the red light switched on did not change the red channel: are "
            << "the lights that are on all used?";
        with.lights[1].on = false;
    }
}

TEST(Lights, IntensityScalesTheLightsContribution) {
    test::points(2);
    // Material 1 has no ambient term, so the whole colour comes from the lights and is linear
    // in their radiance: doubling the one light's intensity doubles every pixel (×2 is exact
    // in floating point, and so is every product and sum it goes through).
    const Mesh bunny = report_bunny();
    Lighting one;
    one.lights = {Light{"white", {2, 2, 2}, {1, 1, 1}, 1.0f, true}};
    Lighting twice = one;
    twice.lights[0].intensity = 2.0f;
    const Framebuffer a = draw(bunny, report_material(1), one, ShadingMode::phong);
    const Framebuffer b = draw(bunny, report_material(1), twice, ShadingMode::phong);
    for (std::size_t i = 0; i < a.color.size(); ++i)
        ASSERT_EQ(b.color[i], 2.0f * a.color[i])
            << broken_stage() << "pixel (" << i % 400 << ", " << i / 400 << "): with intensity 2 the colour is "
            << b.color[i] << ", expected exactly twice " << a.color[i]
            << " (material 1 has no ambient term: the colour is linear in the radiance colour × intensity)";
}

// ---------------------------------------------------------------------------------------
// Energy

TEST(Energy, TheUnlitSideGetsTheAmbientTermOnly) {
    test::points(4);
    // A sphere of radius 1 at (0,0,−3) in front of the eye (world = camera), lit by one light
    // far to the right at (100, 0, −3). With exact normals at the vertices, the interpolated
    // normal is n(b) = P(b) − centre, and n(b)·(light − P(b)) = 100·n(b).x − |n(b)|² < 0
    // wherever the triangle's vertices all have x < 0. A pixel 20 columns left of the centre
    // sees a point with x < −0.115 (the ray's slope times a depth of at least 2), and no
    // triangle is wider than 0.05: its triangle is unlit. Material 1 (ambient 0) must be black
    // there, material 2 exactly κ_A·Λ_A.
    const Mesh sphere = uv_sphere({0, 0, -3}, 64, 128);
    Lighting light;
    light.lights = {Light{"right", {100, 0, -3}, {1, 1, 1}, 1.0f, true}};
    for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
        const Framebuffer m1 = draw(sphere, report_material(1), light, mode, SpecularModel::phong, glm::mat4(1.0f));
        const Framebuffer m2 = draw(sphere, report_material(2), light, mode, SpecularModel::phong, glm::mat4(1.0f));
        long long dark = 0, bright = 0;
        for (int y = 0; y < 400; ++y)
            for (int x = 0; x < 400; ++x) {
                if (!m1.covered(x, y)) continue;
                const glm::vec3 c1 = m1.color[m1.index(x, y)], c2 = m2.color[m2.index(x, y)];
                if (x < 180) {
                    ++dark;
                    ASSERT_EQ(c1, glm::vec3(0.0f))
                        << broken_stage() << name_of(mode) << ", pixel (" << x << ", " << y << ") on the side away "
                        << "from the light (n·l < 0): material 1 (no ambient) must be black, seen " << c1
                        << " (is the diffuse term skipped where n·l ≤ 0, and the specular too?)";
                    if (mode == ShadingMode::phong)
                        ASSERT_EQ(c2, glm::vec3(0.23125f))
                            << broken_stage() << "phong, pixel (" << x << ", " << y << ") on the unlit side: "
                            << "material 2 gives exactly its ambient term κ_A·Λ_A = 0.23125, seen " << c2;
                    else  // Gouraud blends three equal colours with weights that sum to 1 ± ε
                        ASSERT_NEAR(c2.x, 0.23125f, 1e-6f)
                            << broken_stage() << "gouraud, pixel (" << x << ", " << y << ") on the unlit side: "
                            << "material 2 gives its ambient term κ_A·Λ_A = 0.23125, seen " << c2;
                } else if (x >= 220) {
                    bright += c1.x > 0.0f;
                    ASSERT_GT(c1.x, 0.0f) << broken_stage() << name_of(mode) << ", pixel (" << x << ", " << y
                                          << ") on the side facing the light: expected some light, seen " << c1;
                }
            }
        EXPECT_GT(dark, 10000) << broken_stage() << name_of(mode) << ": only " << dark << " covered pixels left of "
                               << "column 180, expected more than 10000: is the sphere drawn at all?";
        EXPECT_GT(bright, 10000) << broken_stage() << name_of(mode) << ": only " << bright << " lit pixels right of "
                                 << "column 220, expected more than 10000";
    }
}

TEST(Energy, EveryPixelIsWithinTheModelsBounds) {
    test::points(3);
    // Each light adds between 0 and (κ_D + κ_E)·L: a pixel can be no darker than the ambient
    // term and no brighter than ambient plus every light at full strength.
    const Mesh bunny = report_bunny();
    const Lighting lighting = report_lighting();
    for (int which : {1, 2}) {
        const Material m = report_material(which);
        glm::vec3 upper = m.ambient * lighting.ambient;
        for (const Light& l : lighting.lights) upper += (m.diffuse + m.specular) * l.color * l.intensity;
        for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
            const Framebuffer fb = draw(bunny, m, lighting, mode);
            for (int y = 0; y < 400; ++y)
                for (int x = 0; x < 400; ++x) {
                    if (!fb.covered(x, y)) continue;
                    const glm::vec3 c = fb.color[fb.index(x, y)];
                    for (int k = 0; k < 3; ++k) {
                        ASSERT_GE(c[k], m.ambient[k] * (1.0f - 1e-6f))
                            << broken_stage() << "material " << which << ", " << name_of(mode) << ", pixel (" << x
                            << ", " << y << ") channel " << "rgb"[k] << ": " << c[k] << " is darker than the ambient "
                            << "term " << m.ambient[k] << " alone: a light must never subtract (a negative n·l or "
                            << "o·r not clamped?)";
                        ASSERT_LE(c[k], upper[k] * (1.0f + 1e-6f))
                            << broken_stage() << "material " << which << ", " << name_of(mode) << ", pixel (" << x
                            << ", " << y << ") channel " << "rgb"[k] << ": " << c[k] << " is brighter than ambient "
                            << "plus every light at full strength, " << upper[k]
                            << " (a cosine above 1: a normal or l not normalised?)";
                    }
                }
        }
    }
}

TEST(Shading, FlatGivesOneColourPerTriangle) {
    test::points(4);
    // One big triangle facing the eye, lit from the side: Gouraud and Phong vary across it,
    // flat does not.
    Mesh m;
    m.positions = {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}};
    m.normals = {glm::normalize(glm::vec3(-1, -1, 2)), glm::normalize(glm::vec3(1, -1, 2)), glm::normalize(glm::vec3(0, 1, 2))};
    Triangle t;
    t.corners = {Corner{0, 0, -1}, Corner{1, 1, -1}, Corner{2, 2, -1}};
    m.triangles = {t};
    m.groups = {Group{}};
    Lighting light;
    light.lights = {Light{"side", {3, 0, 0}, {1, 1, 1}, 1.0f, true}};
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        const Framebuffer fb = draw(m, report_material(2), light, mode, SpecularModel::phong, glm::mat4(1.0f));
        std::vector<glm::vec3> seen;
        for (int i = 0; i < 400 * 400; ++i)
            if (fb.depth[i] != -INFINITY) seen.push_back(fb.color[i]);
        ASSERT_GT(seen.size(), 1000u) << broken_stage() << name_of(mode) << ": the triangle covers only "
                                      << seen.size() << " pixels, expected more than 1000";
        const bool uniform = std::all_of(seen.begin(), seen.end(), [&](const glm::vec3& c) { return c == seen[0]; });
        EXPECT_EQ(uniform, mode == ShadingMode::flat)
            << broken_stage() << name_of(mode) << ": "
            << (mode == ShadingMode::flat ? "flat shading must give the whole triangle one colour, the model at its "
                                            "centroid with the face normal"
                                          : "smooth shading must vary across a triangle whose corner normals differ, "
                                            "lit from the side; seen one colour");
    }
}

TEST(Shading, SmoothModesRefuseAMeshWithoutNormals) {
    test::points(2);
    Mesh bunny = load_obj(test::asset("meshes/bunny.obj"));
    Framebuffer fb(400, 400);
    ShadingOptions options;
    options.mode = ShadingMode::phong;
    EXPECT_THROW(draw_lit_mesh(bunny, report_material(1), report_lighting(), report_camera(1),
                               report_projection(), options, fb),
                 Error)
        << "the bunny as loaded has no vertex normals: Phong shading must refuse it with a motor::Error";
    options.mode = ShadingMode::flat;  // flat needs only face normals
    EXPECT_NO_THROW(draw_lit_mesh(bunny, report_material(1), report_lighting(), report_camera(1),
                                  report_projection(), options, fb))
        << "flat shading needs only face normals: it must draw a mesh without vertex normals";
}

TEST(Shading, CullingBackFacesLeavesTheClosedBunnyUnchanged) {
    test::points(2);
    // The bunny is closed and wound outward: every back face is hidden behind a front face,
    // so dropping back faces before scan conversion (what the program does, to halve the
    // work) must give the same picture, from each of the report's cameras.
    const Mesh bunny = report_bunny();
    for (int camera : {1, 2, 3})
        for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
            const Framebuffer all = draw(bunny, report_material(2), report_lighting(), mode, SpecularModel::phong,
                                         report_camera(camera), CullMode::none);
            const Framebuffer front = draw(bunny, report_material(2), report_lighting(), mode, SpecularModel::phong,
                                           report_camera(camera), CullMode::back);
            EXPECT_TRUE(all.to_image().pixels == front.to_image().pixels)
                << broken_stage() << "camera " << camera << ", " << name_of(mode) << ": the picture with back faces "
                << "culled differs from the one without; the closed bunny hides every back face, so culling must "
                << "not change a pixel (is the winding in camera space, or the cull test reversed?)";
        }
}

// ---------------------------------------------------------------------------------------
// The bunny's pictures

TEST(Golden, TheFourBunnies) {
    test::points(4);
    // The stages the pictures are made of, checked first: a broken model is named as such
    // rather than as four pictures that differ.
    const std::string stage = broken_stage();
    ASSERT_TRUE(stage.empty()) << stage << "the four bunnies are drawn with it, so they cannot match their golden images";
    // Threshold: RMSE ≤ 1 (8-bit units) and ≤ 0.5% of the pixels off by more than 1.
    const Mesh bunny = report_bunny();
    const Lighting lighting = report_lighting();
    for (int which : {1, 2})
        for (ShadingMode mode : {ShadingMode::gouraud, ShadingMode::phong}) {
            const std::string name = std::string("06_phong_gouraud_bunny_") +
                                     (mode == ShadingMode::gouraud ? "gouraud" : "phong") + "_material" +
                                     std::to_string(which);
            test::expect_matches_golden(draw(bunny, report_material(which), lighting, mode).to_image(), name,
                                        {1.0, 0.5});
        }
}

TEST(Program, WritesItsPictures) {
    test::points(3);
    const fs::path dir = test::output_dir();
    const test::ProgramRun run = test::run_chapter("--repeat 1 --out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    for (const char* name : {"bunny_gouraud_material1", "bunny_phong_material1", "bunny_gouraud_material2",
                             "bunny_phong_material2", "bunny_blinn_material2", "bunny_phong_material2_blue_off"}) {
        const fs::path file = dir / (std::string(name) + ".png");
        ASSERT_TRUE(fs::exists(file)) << "the program did not write " << file;
        EXPECT_NE(run.out.find(name), std::string::npos) << "the program should say it wrote " << name;
        const Image image = read_image(file);
        EXPECT_EQ(image.width, 400) << name << " should be 400 x 400 pixels, seen " << image.width << " x "
                                    << image.height;
        EXPECT_EQ(image.height, 400) << name << " should be 400 x 400 pixels, seen " << image.width << " x "
                                     << image.height;
    }
    // The program's pictures are the library's: Phong material 2 against an in-process draw.
    const Image phong2 = read_image(dir / "bunny_phong_material2.png");
    EXPECT_TRUE(phong2.pixels ==
                draw(report_bunny(), report_material(2), report_lighting(), ShadingMode::phong).to_image().pixels)
        << "bunny_phong_material2.png differs from draw_lit_mesh() with material 2, Phong, camera 1: the program "
           "should draw with the library's function and the report's scene";
    // Blue off: red and green unchanged, blue lower somewhere.
    const Image off = read_image(dir / "bunny_phong_material2_blue_off.png");
    bool bluer = false;
    for (std::size_t i = 0; i < off.pixels.size(); ++i) {
        ASSERT_EQ(off.pixels[i].r, phong2.pixels[i].r)
            << "bunny_phong_material2_blue_off.png, pixel (" << i % 400 << ", " << i / 400 << "): red "
            << int(off.pixels[i].r) << ", with the blue light " << int(phong2.pixels[i].r) << "; expected the same";
        ASSERT_EQ(off.pixels[i].g, phong2.pixels[i].g)
            << "bunny_phong_material2_blue_off.png, pixel (" << i % 400 << ", " << i / 400 << "): green "
            << int(off.pixels[i].g) << ", with the blue light " << int(phong2.pixels[i].g) << "; expected the same";
        bluer = bluer || phong2.pixels[i].b > off.pixels[i].b;
    }
    EXPECT_TRUE(bluer) << "bunny_phong_material2_blue_off.png is nowhere less blue than bunny_phong_material2.png: "
                          "is the blue light switched off there?";
    EXPECT_NE(run.out.find(" ms"), std::string::npos) << "the program should print each stage's time in ms";
}

TEST(Program, RefusesBadOptions) {
    test::points(2);
    for (const char* bad : {"--camera 4", "--size 0x400", "--weighting volume", "--repeat 0", "--cull front",
                            "--colour red"}) {
        const test::ProgramRun run = test::run_chapter(std::string(bad) + " --out /tmp/unused-ch06");
        EXPECT_EQ(run.exit_code, 1) << bad << " is a bad option: the program should stop with exit code 1, seen "
                                    << run.exit_code;
        EXPECT_NE(run.err.find("chapter-06: error:"), std::string::npos)
            << bad << ": the error should start \"chapter-06: error:\"; it said: " << run.err;
    }
}

// ---------------------------------------------------------------------------------------
// Which colour flat shading gives, and camera space

TEST(Shading, FlatIsLitAtTheCentroid) {
    test::points(3);
    // One triangle facing the eye at z = −3 (camera = world), its centroid (0, −⅓, −3), a
    // light close to its right corner at (2, −1, −2), a purely diffuse material (κ_D = 1, no
    // ambient or specular term). Flat shading lights the face once, at its centroid with
    // its face normal (0, 0, 1): n·l = 1/|(2, −⅔, 1)| = 3/7 = 0.428571. At the first corner
    // (−1, −1, −3) it would be 1/√10 = 0.316228, at the second 1/√2, at the third 0.5.
    Mesh m;
    m.positions = {{-1, -1, -3}, {1, -1, -3}, {0, 1, -3}};
    Triangle t;
    t.corners = {Corner{0, -1, -1}, Corner{1, -1, -1}, Corner{2, -1, -1}};
    m.triangles = {t};
    m.groups = {Group{}};
    Lighting light;
    light.ambient = glm::vec3(0.0f);
    light.lights = {Light{"near", {2, -1, -2}, {1, 1, 1}, 1.0f, true}};
    const Material diffuse_only{glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.0f), 1.0f};
    const Framebuffer fb = draw(m, diffuse_only, light, ShadingMode::flat, SpecularModel::phong, glm::mat4(1.0f));
    const double expected = 3.0 / 7.0;
    long long covered = 0;
    for (int i = 0; i < 400 * 400; ++i) {
        if (fb.depth[i] == -INFINITY) continue;
        ++covered;
        ASSERT_NEAR(fb.color[i].r, expected, 1e-6)
            << "pixel (" << i % 400 << ", " << i / 400 << "): flat colour " << fb.color[i].r << ", expected "
            << expected << " = n·l at the centroid (0, -1/3, -3) towards the light (2, -1, -2); "
            << "0.316228 would be n·l at the first corner" << (broken_stage().empty() ? "" : "\n" + broken_stage());
    }
    EXPECT_GT(covered, 1000) << broken_stage() << "the triangle covers only " << covered
                             << " pixels, expected more than 1000";
}

TEST(Shading, LightingIsTheSameInEveryCamerasSpace) {
    test::points(3);
    // Lighting is done in camera space, so moving the camera is the same as moving the
    // world the other way. Camera 3 turns the world half round y (x → −x, z → −z, then −2
    // in z); every entry is 0 or ±1, so the bunny, its normals and the lights moved by hand
    // in the same way give bit for bit the same numbers, drawn with the identity camera.
    // A normal or a position left in world space, or a light not moved, shows as a
    // different picture (the bunny lit from the other side).
    const Mesh bunny = report_bunny();
    const Lighting lighting = report_lighting();
    const glm::mat4 camera = report_camera(3);
    Mesh moved = bunny;
    for (glm::vec3& p : moved.positions) p = glm::vec3(camera * glm::vec4(p, 1.0f));
    for (glm::vec3& n : moved.normals) n = glm::vec3(-n.x, n.y, -n.z);
    Lighting moved_lighting = lighting;
    for (Light& l : moved_lighting.lights) l.position = glm::vec3(camera * glm::vec4(l.position, 1.0f));
    for (ShadingMode mode : {ShadingMode::flat, ShadingMode::gouraud, ShadingMode::phong}) {
        const Image through = draw(bunny, report_material(2), lighting, mode, SpecularModel::phong, camera).to_image();
        const Image by_hand =
            draw(moved, report_material(2), moved_lighting, mode, SpecularModel::phong, glm::mat4(1.0f)).to_image();
        const ImageError e = compare_images(through, by_hand);
        EXPECT_EQ(e.coverage_mismatch, 0)
            << broken_stage() << name_of(mode) << ": drawn through camera 3 and drawn with the bunny moved by hand "
            << "cover different pixels (" << e.coverage_mismatch << "): are the positions carried by the camera?";
        EXPECT_LE(e.max_abs, 1) << broken_stage() << name_of(mode) << ": drawn through camera 3 and drawn with the bunny and "
                                << "the lights moved by camera 3 differ by up to " << e.max_abs << " (8-bit) in "
                                << e.pct_diff << "% of the pixels: are the normals, the positions and the lights "
                                << "all in camera space?";
    }
}
