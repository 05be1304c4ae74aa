// Chapter 07: the bunny's textured patch. Which faces are chosen (exactly 72, the nearest to
// the point nearest camera 1, deterministic), their planar uvs, and that a texture reaches
// those faces and no others.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <set>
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
    ASSERT_EQ(patch.size(), 72u);
    EXPECT_EQ(std::set<int>(patch.begin(), patch.end()).size(), 72u) << "no face twice";
    EXPECT_EQ(chosen_patch(bunny), patch) << "the same faces in the same order every time";
    EXPECT_EQ(chosen_patch(normalised_bunny()), patch) << "and from a fresh load";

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
    ASSERT_GT(d[order[72]] - d[order[71]], 1e-6 * d[order[72]]);
    EXPECT_EQ(std::set<int>(patch.begin(), patch.end()), std::set<int>(order.begin(), order.begin() + 72));
    // Nearest first.
    for (std::size_t k = 1; k < patch.size(); ++k) EXPECT_LE(d[patch[k - 1]], d[patch[k]] * (1 + 1e-6));
}

TEST(Patch, FacesNearestCountsAndBadCentre) {
    motor::test::points(1);
    const Mesh bunny = normalised_bunny();
    EXPECT_TRUE(motor::faces_nearest(bunny, {0, 0, 0}, 0).empty());
    EXPECT_TRUE(motor::faces_nearest(bunny, {0, 0, 0}, -5).empty());
    EXPECT_EQ(motor::faces_nearest(bunny, {0, 0, 0}, 1 << 20).size(), bunny.triangles.size());
    EXPECT_THROW(motor::faces_nearest(bunny, {std::nanf(""), 0, 0}, 72), motor::Error);
    EXPECT_THROW(motor::nearest_position(bunny, {0, INFINITY, 0}), motor::Error);
    EXPECT_THROW(motor::nearest_position(Mesh{}, {0, 0, 0}), motor::Error);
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
    ASSERT_EQ(m.uvs.size(), 6u) << "one uv per position used";
    for (const motor::Triangle& t : m.triangles)
        for (const motor::Corner& c : t.corners) {
            ASSERT_GE(c.uv, 0);
            const glm::vec3 p = m.positions[c.position];
            EXPECT_FLOAT_EQ(m.uvs[c.uv].x, p.x / 2.0f);
            EXPECT_FLOAT_EQ(m.uvs[c.uv].y, (p.y + 0.5f) / 2.0f);
        }
    // Corners sharing a position share one uv.
    EXPECT_EQ(m.triangles[0].corners[2].uv, m.triangles[1].corners[1].uv);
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
            EXPECT_FLOAT_EQ(m.uvs[c.uv].x, p.x);
            EXPECT_FLOAT_EQ(m.uvs[c.uv].y, 1.0f - p.z);
        }
}

TEST(PlanarUvs, OnlyTheChosenFacesGetUvsAndTheyFillTheUnitSquare) {
    motor::test::points(3);
    Mesh bunny = normalised_bunny();
    ASSERT_TRUE(bunny.uvs.empty());
    const std::vector<int> patch = chosen_patch(bunny);
    motor::generate_planar_uvs(bunny, patch);
    const std::set<int> chosen(patch.begin(), patch.end());
    std::set<int> positions;
    for (std::size_t t = 0; t < bunny.triangles.size(); ++t) {
        const bool in_patch = chosen.count(static_cast<int>(t)) != 0;
        EXPECT_EQ(motor::carries_texture(bunny.triangles[t]), in_patch) << "face " << t;
        for (const motor::Corner& c : bunny.triangles[t].corners) {
            if (in_patch) {
                positions.insert(c.position);
            } else {
                EXPECT_EQ(c.uv, -1) << "face " << t;
            }
        }
    }
    EXPECT_EQ(bunny.uvs.size(), positions.size());
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (const glm::vec2& uv : bunny.uvs) lo = glm::min(lo, uv), hi = glm::max(hi, uv);
    EXPECT_GE(lo.x, 0.0f);
    EXPECT_GE(lo.y, 0.0f);
    EXPECT_LE(hi.x, 1.0f);
    EXPECT_LE(hi.y, 1.0f);
    // The longer side spans [0, 1] exactly.
    EXPECT_FLOAT_EQ(std::max(hi.x - lo.x, hi.y - lo.y), 1.0f);
    EXPECT_THROW(motor::generate_planar_uvs(bunny, {static_cast<int>(bunny.triangles.size())}), motor::Error);
    EXPECT_THROW(motor::generate_planar_uvs(bunny, {-1}), motor::Error);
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
    ASSERT_EQ(checker.ids, marble.ids) << "the geometry is the same";
    int changed = 0, patch_pixels = 0;
    std::set<int> visible_patch_faces;
    for (std::size_t i = 0; i < checker.ids.size(); ++i) {
        const bool in_patch = chosen.count(checker.ids[i]) != 0;
        if (in_patch) ++patch_pixels, visible_patch_faces.insert(checker.ids[i]);
        if (checker.image.pixels[i] == marble.image.pixels[i]) continue;
        ++changed;
        EXPECT_TRUE(in_patch) << "pixel " << i << " of face " << checker.ids[i] << " changed";
    }
    // The patch faces camera 1: every one of its 72 faces wins pixels, and most of those
    // pixels change between two unlike textures.
    EXPECT_EQ(visible_patch_faces.size(), 72u);
    EXPECT_GT(patch_pixels, 1000);
    EXPECT_GT(changed, patch_pixels / 2);

    // An empty texture makes every sample the missing-texel magenta, so a magenta pixel is
    // exactly a pixel that was sampled: they must be the patch's pixels, all of them.
    const Drawn empty = draw_bunny(bunny, motor::Texture{});
    const motor::Rgb8 magenta{255, 0, 255};
    for (std::size_t i = 0; i < empty.ids.size(); ++i)
        EXPECT_EQ(empty.image.pixels[i] == magenta, chosen.count(empty.ids[i]) != 0) << "pixel " << i;
}

}  // namespace
