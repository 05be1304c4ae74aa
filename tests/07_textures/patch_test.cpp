// Chapter 07: the bunny's textured patch. Which faces are chosen (exactly 72, the nearest to
// the point nearest camera 1, deterministic), their planar uvs, and that a texture reaches
// those faces and no others.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
#include <string>
#include <vector>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

using motor::Mesh;

Mesh normalised_bunny() {
    Mesh bunny = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    motor::normalize_to_unit_radius(bunny, 1.0f);
    return bunny;
}

/// Where camera 1's eye is in the world (the bunny is not moved: model = identity).
glm::vec3 eye_of_camera_1() { return motor::frame_of(motor::report_camera(1)).origin; }

/// The chapter's choice: 72 faces around the bunny's vertex nearest to camera 1.
std::vector<int> chosen_patch(const Mesh& bunny) {
    return motor::faces_nearest(bunny, motor::nearest_position(bunny, eye_of_camera_1()), 72);
}

TEST(Patch, ExactlySeventyTwoFacesNearestFirstAndDeterministic) {
    motor::test::points(4);
    const Mesh bunny = normalised_bunny();
    const std::vector<int> patch = chosen_patch(bunny);
    ASSERT_EQ(patch.size(), 72u) << "faces_nearest(bunny, centre, 72) gives exactly 72 faces, seen " << patch.size();
    EXPECT_EQ(std::set<int>(patch.begin(), patch.end()).size(), 72u)
        << "the 72 faces hold only " << std::set<int>(patch.begin(), patch.end()).size()
        << " different ones: no face may appear twice";
    EXPECT_TRUE(chosen_patch(bunny) == patch)
        << "a second call chose other faces or another order: the choice must be deterministic (ties broken by "
           "the lower face index, not by an unstable sort)";
    EXPECT_TRUE(chosen_patch(normalised_bunny()) == patch)
        << "the bunny loaded afresh gives another patch: the choice must depend on the mesh alone";

    // Brute force in double: rank every face by the distance of its centroid.
    const glm::dvec3 centre(motor::nearest_position(bunny, eye_of_camera_1()));
    std::vector<double> d(bunny.triangles.size());
    for (std::size_t t = 0; t < d.size(); ++t) {
        const auto p = motor::triangle_positions(bunny, bunny.triangles[t]);
        const glm::dvec3 c = (glm::dvec3(p[0]) + glm::dvec3(p[1]) + glm::dvec3(p[2])) / 3.0;
        d[t] = glm::dot(c - centre, c - centre);
    }
    std::vector<int> order(d.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b] || (d[a] == d[b] && a < b); });
    // The 72nd and 73rd faces are clearly apart, so "the 72 nearest" is one set.
    ASSERT_GT(d[order[72]] - d[order[71]], 1e-6 * d[order[72]])
        << "the test's own premise: the 72nd and 73rd faces are apart (not your code)";
    EXPECT_TRUE(std::set<int>(patch.begin(), patch.end()) == std::set<int>(order.begin(), order.begin() + 72))
        << "the patch is not the 72 faces whose centroids are nearest the centre vertex (squared distance of the "
           "centroid (p0 + p1 + p2)/3, in double): is the distance the centroid's, not a corner's?";
    // Nearest first.
    for (std::size_t k = 1; k < patch.size(); ++k)
        EXPECT_LE(d[patch[k - 1]], d[patch[k]] * (1 + 1e-6))
            << "faces " << k - 1 << " and " << k << " of the patch (faces " << patch[k - 1] << ", " << patch[k]
            << ") are at squared distances " << d[patch[k - 1]] << " and " << d[patch[k]] << ": nearest first";
}

TEST(Patch, FacesNearestCountsAndBadCentre) {
    motor::test::points(1);
    const Mesh bunny = normalised_bunny();
    EXPECT_TRUE(motor::faces_nearest(bunny, {0, 0, 0}, 0).empty()) << "faces_nearest(..., 0): no faces";
    EXPECT_TRUE(motor::faces_nearest(bunny, {0, 0, 0}, -5).empty()) << "faces_nearest(..., -5): no faces";
    const std::size_t all = motor::faces_nearest(bunny, {0, 0, 0}, 1 << 20).size();
    EXPECT_EQ(all, bunny.triangles.size()) << "asked for more faces than the mesh has: all " << bunny.triangles.size()
                                           << " of them, seen " << all;
    EXPECT_THROW(motor::faces_nearest(bunny, {std::nanf(""), 0, 0}, 72), motor::Error)
        << "a centre with a NaN coordinate: faces_nearest() must throw motor::Error";
    EXPECT_THROW(motor::nearest_position(bunny, {0, INFINITY, 0}), motor::Error)
        << "an infinite point: nearest_position() must throw motor::Error";
    EXPECT_THROW(motor::nearest_position(Mesh{}, {0, 0, 0}), motor::Error)
        << "a mesh without positions has no nearest one: nearest_position() must throw motor::Error";
}

TEST(Patch, EqualDistancesKeepTheLowerIndexFirst) {
    motor::test::points(2);
    // Six triangles whose centroids are whole numbers (so every distance is exact): faces
    // 0–4 have their centroid 2 from the origin (on ±x, ±y and +z), face 5 is 1 from it.
    // faces_nearest promises nearest first and equal distances in index order, so the three
    // nearest are 5, then 0 and 1 of the five tied faces.
    Mesh m;
    const std::array<glm::vec3, 5> at2 = {glm::vec3(2, 0, 0), glm::vec3(-2, 0, 0), glm::vec3(0, 2, 0),
                                          glm::vec3(0, -2, 0), glm::vec3(0, 0, 2)};
    auto add = [&](glm::vec3 c) {  // corners c + (1,0,0), c + (−1,1,0), c + (0,−1,0): centroid c
        const int first = static_cast<int>(m.positions.size());
        m.positions.insert(m.positions.end(), {c + glm::vec3(1, 0, 0), c + glm::vec3(-1, 1, 0), c + glm::vec3(0, -1, 0)});
        m.triangles.push_back(motor::Triangle{{{{first}, {first + 1}, {first + 2}}}, 0});
    };
    for (const glm::vec3& c : at2) add(c);
    add({0, 0, 1});
    m.groups = {{"ties", ""}};
    const std::vector<int> three = motor::faces_nearest(m, {0, 0, 0}, 3);
    EXPECT_EQ(three, (std::vector<int>{5, 0, 1}))
        << "the 3 faces nearest the origin: face 5 (distance 1), then the first two of faces 0-4 "
           "(all at distance 2), lower index first";
    EXPECT_EQ(motor::faces_nearest(m, {0, 0, 0}, 6), (std::vector<int>{5, 0, 1, 2, 3, 4}))
        << "all six: face 5, then the tied faces 0 to 4 in index order";
}

/// A 2 × 1 grid of unit squares in the plane z = 0 (normal +z), four triangles.
Mesh strip() {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
    auto tri = [](int a, int b, int c) { return motor::Triangle{{{{a}, {b}, {c}}}, 0}; };
    m.triangles = {tri(0, 1, 4), tri(0, 4, 3), tri(1, 2, 5), tri(1, 5, 4)};
    m.groups = {{"strip", ""}};
    return m;
}

TEST(PlanarUvs, HandComputedOnAFlatStrip) {
    motor::test::points(4);
    Mesh m = strip();
    motor::generate_planar_uvs(m, {0, 1, 2, 3});
    // Normal +z, so u runs along y × z = +x and v along z × x = +y. The extent is 2 × 1;
    // one scale (½) fits the longer side to [0, 1] and the shorter is centred:
    // uv = (x/2, (y + ½)/2).
    ASSERT_EQ(m.uvs.size(), 6u) << "one uv per position used: 6, seen " << m.uvs.size();
    for (const motor::Triangle& t : m.triangles)
        for (const motor::Corner& c : t.corners) {
            ASSERT_GE(c.uv, 0) << "a corner of a chosen face has no uv index (-1)";
            const glm::vec3 p = m.positions[c.position];
            const glm::vec2 want(p.x / 2.0f, (p.y + 0.5f) / 2.0f);
            EXPECT_FLOAT_EQ(m.uvs[c.uv].x, want.x)
                << "the strip's position " << p << ": uv = (x/2, (y + ½)/2) = " << want << ", seen " << m.uvs[c.uv]
                << " (u along +x, one scale ½ for both axes, the shorter side centred)";
            EXPECT_FLOAT_EQ(m.uvs[c.uv].y, want.y)
                << "the strip's position " << p << ": uv = (x/2, (y + ½)/2) = " << want << ", seen " << m.uvs[c.uv]
                << " (v along +y; the 2 x 1 strip's shorter side is centred in [0, 1])";
        }
    // Corners sharing a position share one uv.
    EXPECT_EQ(m.triangles[0].corners[2].uv, m.triangles[1].corners[1].uv)
        << "two corners at position 4 should share one uv index";
}

TEST(PlanarUvs, FacingUpHasMinusZAsTextureUpLikeTheCube) {
    motor::test::points(2);
    // The unit square in y = 0, counter-clockwise seen from +y (normal +y).
    Mesh m;
    m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0}};
    m.triangles = {{{{{0}, {1}, {2}}}, 0}, {{{{0}, {2}, {3}}}, 0}};
    m.groups = {{"floor", ""}};
    motor::generate_planar_uvs(m, {0, 1});
    // up = −z: u along (−z) × y = +x, v along y × x = −z, so uv = (x, 1 − z).
    for (const motor::Triangle& t : m.triangles)
        for (const motor::Corner& c : t.corners) {
            const glm::vec3 p = m.positions[c.position];
            EXPECT_FLOAT_EQ(m.uvs[c.uv].x, p.x)
                << "the floor (normal +y) at " << p << ": up is −z, so uv = (x, 1 − z) = " << glm::vec2(p.x, 1 - p.z)
                << ", seen " << m.uvs[c.uv];
            EXPECT_FLOAT_EQ(m.uvs[c.uv].y, 1.0f - p.z)
                << "the floor (normal +y) at " << p << ": v = 1 − z, seen " << m.uvs[c.uv].y
                << " (for a normal along ±y the up direction is −z, as on the cube's top face)";
        }
}

TEST(PlanarUvs, OnlyTheChosenFacesGetUvsAndTheyFillTheUnitSquare) {
    motor::test::points(3);
    Mesh bunny = normalised_bunny();
    ASSERT_TRUE(bunny.uvs.empty()) << "the test's own premise: the bunny as loaded has no uvs";
    const std::vector<int> patch = chosen_patch(bunny);
    motor::generate_planar_uvs(bunny, patch);
    const std::set<int> chosen(patch.begin(), patch.end());
    std::set<int> positions;
    for (std::size_t t = 0; t < bunny.triangles.size(); ++t) {
        const bool in_patch = chosen.count(static_cast<int>(t)) != 0;
        EXPECT_EQ(motor::carries_texture(bunny.triangles[t]), in_patch)
            << "face " << t << (in_patch ? " is in the patch: it must carry a texture (uvs at its corners)"
                                         : " is not in the patch: it must carry no texture");
        for (const motor::Corner& c : bunny.triangles[t].corners) {
            if (in_patch) {
                positions.insert(c.position);
            } else {
                EXPECT_EQ(c.uv, -1) << "face " << t << " is not in the patch: its corners keep uv index -1, seen "
                                    << c.uv;
            }
        }
    }
    EXPECT_EQ(bunny.uvs.size(), positions.size())
        << "one uv per position the patch uses: " << positions.size() << ", seen " << bunny.uvs.size();
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const glm::vec2& uv : bunny.uvs) lo = glm::min(lo, uv), hi = glm::max(hi, uv);
    const std::string range = "the patch's uvs span " + ::testing::PrintToString(lo) + " to " +
                              ::testing::PrintToString(hi) + ", expected inside the unit square [0, 1]²";
    EXPECT_GE(lo.x, 0.0f) << range;
    EXPECT_GE(lo.y, 0.0f) << range;
    EXPECT_LE(hi.x, 1.0f) << range;
    EXPECT_LE(hi.y, 1.0f) << range;
    // The longer side spans [0, 1] exactly.
    EXPECT_FLOAT_EQ(std::max(hi.x - lo.x, hi.y - lo.y), 1.0f)
        << range << ", the longer side spanning it exactly (one scale: 1 / the longer extent)";
    EXPECT_THROW(motor::generate_planar_uvs(bunny, {static_cast<int>(bunny.triangles.size())}), motor::Error)
        << "face index " << bunny.triangles.size() << " is past the last face: generate_planar_uvs() must throw "
        << "motor::Error";
    EXPECT_THROW(motor::generate_planar_uvs(bunny, {-1}), motor::Error)
        << "face index -1: generate_planar_uvs() must throw motor::Error";
}

/// What the drawing test builds on: "" when interpolate_uv() and sample() give hand values,
/// else a first line naming the broken one (streamed first into a failed check's message).
std::string broken_stage() {
    try {
        const glm::vec2 uv = motor::interpolate_uv({glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1)},
                                                   glm::vec3(0.2f, 0.3f, 0.5f));
        if (glm::length(uv - glm::vec2(0.3f, 0.5f)) > 1e-6f)
            return "this test needs interpolate_uv(), which is broken: see Mapping.UvIsExactAtTheCornersForBoth"
                   "Interpolations\n";
    } catch (const std::exception& e) {
        return std::string("this test needs a function that is not ready: ") + e.what() + "\n";
    }
    return "";
}

/// The bunny with its patch, drawn unlit from camera 1: colour and the triangle of each pixel.
struct Drawn {
    motor::Image image;
    motor::TriangleIds ids;
};

Drawn draw_bunny(const Mesh& bunny, const motor::Texture& texture) {
    const glm::mat4 to_clip = motor::projection_matrix(motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) *
                              motor::report_camera(1);
    const auto clip = motor::transform_positions(bunny, to_clip);
    motor::Framebuffer target(400, 400);
    Drawn drawn;
    motor::draw_textured_mesh(bunny, clip, motor::ProjectionKind::perspective, motor::RasterOptions{}, texture,
                              motor::Sampler{}, glm::vec3(0.5f), target, &drawn.ids,
                              [](int, const motor::Fragment&, glm::vec3 albedo) { return albedo; });
    drawn.image = target.to_image();
    return drawn;
}

TEST(Patch, OnlyTheChosenFacesChangeWhenTheTextureChanges) {
    motor::test::points(4);
    Mesh bunny = normalised_bunny();
    const std::vector<int> patch = chosen_patch(bunny);
    motor::generate_planar_uvs(bunny, patch);
    const std::set<int> chosen(patch.begin(), patch.end());

    const Drawn checker = draw_bunny(bunny, motor::texture_from_image(motor::checker_image(256, 8)));
    const Drawn marble = draw_bunny(bunny, motor::texture_from_image(motor::marble_image(256)));
    ASSERT_TRUE(checker.ids == marble.ids)
        << "the triangle of some pixel changed with the texture: the texture changes colours, never which "
           "triangle wins a pixel";
    int changed = 0, patch_pixels = 0;
    std::set<int> visible_patch_faces;
    for (std::size_t i = 0; i < checker.ids.size(); ++i) {
        const bool in_patch = chosen.count(checker.ids[i]) != 0;
        if (in_patch) ++patch_pixels, visible_patch_faces.insert(checker.ids[i]);
        if (checker.image.pixels[i] == marble.image.pixels[i]) continue;
        ++changed;
        EXPECT_TRUE(in_patch) << "pixel (" << i % 400 << ", " << i / 400 << ") of face " << checker.ids[i]
                              << " changed with the texture, but that face is not in the patch: a face without uvs "
                                 "must keep the untextured colour (0.5, 0.5, 0.5)";
    }
    // The patch faces camera 1: every one of its 72 faces wins pixels, and most of those
    // pixels change between two unlike textures.
    EXPECT_EQ(visible_patch_faces.size(), 72u)
        << "only " << visible_patch_faces.size() << " of the patch's 72 faces win a pixel from camera 1";
    EXPECT_GT(patch_pixels, 1000) << "the patch covers only " << patch_pixels << " pixels, expected more than 1000";
    EXPECT_GT(changed, patch_pixels / 2)
        << broken_stage() << "only " << changed << " of the patch's " << patch_pixels << " pixels differ between "
        << "the checker and the marble texture, expected more than half: is each pixel's uv interpolated and "
        << "sampled?";

    // An empty texture makes every sample the missing-texel magenta, so a magenta pixel is
    // exactly a pixel that was sampled: they must be the patch's pixels, all of them.
    const Drawn empty = draw_bunny(bunny, motor::Texture{});
    const motor::Rgb8 magenta{255, 0, 255};
    for (std::size_t i = 0; i < empty.ids.size(); ++i)
        EXPECT_EQ(empty.image.pixels[i] == magenta, chosen.count(empty.ids[i]) != 0)
            << "pixel (" << i % 400 << ", " << i / 400 << "), face " << empty.ids[i] << ", with an empty texture: "
            << (chosen.count(empty.ids[i]) ? "a patch pixel is sampled, so it shows the missing colour magenta"
                                           : "a pixel outside the patch is never sampled, so it is not magenta");
}

}  // namespace
