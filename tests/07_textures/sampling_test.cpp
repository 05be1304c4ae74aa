// Chapter 07: sampling a texture. Every expected colour here is worked out by hand from
// the texel layout (row 0 at the top = v 1; texel (i, j) centred at ((i+½)/W, 1 − (j+½)/H)).

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

using motor::Filter;
using motor::Sampler;
using motor::Texture;
using motor::Wrap;

/// A 4 × 2 texture whose texel (i, j) is (i, j, 1)/8 — so every texel is distinct and a
/// blend of them is easy to predict by hand.
Texture grid() {
    Texture t;
    t.width = 4;
    t.height = 2;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) t.texels.emplace_back(i / 8.0f, j / 8.0f, 1.0f / 8.0f);
    return t;
}

glm::vec3 texel(int i, int j) { return {i / 8.0f, j / 8.0f, 1.0f / 8.0f}; }

/// `c` in the words of this file: "(0.09375, 0.0625, 0.125) = column 0.75, row 0.5 of the
/// grid" for a colour of grid() (or a blend of its texels: its red is column/8, its green
/// row/8), "the missing colour (1, 0, 1)" for that one, else its channels.
std::string words(const glm::vec3& c) {
    std::ostringstream out;
    out << "(" << c.r << ", " << c.g << ", " << c.b << ")";
    if (c == motor::missing_texel_color) out << ", the missing colour";
    else if (std::abs(c.b - 1.0f / 8.0f) < 1e-6f) out << " = column " << c.r * 8 << ", row " << c.g * 8 << " of the grid";
    return out.str();
}

/// The check: each channel of `got` within `tolerance` of `want`; on failure `what` (the
/// case), both colours in words, and `hint`.
void expect_color(const glm::vec3& got, const glm::vec3& want, const std::string& what, float tolerance = 1e-6f,
                  const std::string& hint = "") {
    const glm::vec3 off = glm::abs(got - want);
    char within[48];
    std::snprintf(within, sizeof within, " (±%g per channel)", tolerance);
    EXPECT_TRUE(off.r <= tolerance && off.g <= tolerance && off.b <= tolerance)
        << what << ": expected " << words(want) << ", seen " << words(got) << within << hint;
}

/// The check that `sample(t, uv, s)` is `want`, the case named by its uv and sampler; a
/// grid sample a whole row off where the rows are mirrored gets a hint about v.
void expect_sample(const Texture& t, glm::vec2 uv, const Sampler& s, const glm::vec3& want,
                   float tolerance = 1e-6f) {
    const glm::vec3 got = sample(t, uv, s);
    std::ostringstream what;
    what << "sample(" << (t.texels.empty() ? "an empty texture" : std::to_string(t.width) + " x " +
                                                                      std::to_string(t.height) + " texture")
         << ", uv (" << uv.x << ", " << uv.y << "), " << ::testing::PrintToString(s.filter) << ", "
         << ::testing::PrintToString(s.wrap) << ")";
    const bool grid_colours = std::abs(got.b - 1.0f / 8.0f) < 1e-6f && std::abs(want.b - 1.0f / 8.0f) < 1e-6f;
    const bool rows_mirrored = grid_colours && t.height == 2 && std::abs(got.r - want.r) < 1e-6f &&
                               std::abs(got.g * 8 - (1 - want.g * 8)) < 1e-5f && std::abs(want.g * 8 - 0.5f) > 1e-5f;
    expect_color(got, want, what.str(), tolerance,
                 rows_mirrored ? "; the row is mirrored: v = 1 is the top of the image, row 0 (y = (1 − v)·H)" : "");
}

const Sampler nearest_repeat{Filter::nearest, Wrap::repeat};
const Sampler nearest_clamp{Filter::nearest, Wrap::clamp};
const Sampler bilinear_repeat{Filter::bilinear, Wrap::repeat};
const Sampler bilinear_clamp{Filter::bilinear, Wrap::clamp};

TEST(Sampling, NearestReadsTheTexelWhoseSquareHoldsTheUv) {
    motor::test::points(4);
    const Texture t = grid();
    // u: columns are [0, ¼), [¼, ½), [½, ¾), [¾, 1). v: row 0 (top) is v ∈ (½, 1], row 1 is [0, ½).
    expect_sample(t, {0.10f, 0.90f}, nearest_clamp, texel(0, 0));
    expect_sample(t, {0.30f, 0.90f}, nearest_clamp, texel(1, 0));
    expect_sample(t, {0.60f, 0.20f}, nearest_clamp, texel(2, 1));
    expect_sample(t, {0.99f, 0.01f}, nearest_clamp, texel(3, 1));
    // Texel centres read their own texel under both wraps.
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 centre{(i + 0.5f) / 4.0f, 1.0f - (j + 0.5f) / 2.0f};
            expect_sample(t, centre, nearest_repeat, texel(i, j));
            expect_sample(t, centre, nearest_clamp, texel(i, j));
        }
}

TEST(Sampling, VIsUpRowZeroIsTheTopOfTheImage) {
    motor::test::points(4);
    // An image whose top row is white and bottom row black: v near 1 must read white.
    motor::Image image(1, 2);
    image.at(0, 0) = {255, 255, 255};
    image.at(0, 1) = {0, 0, 0};
    const Texture t = motor::texture_from_image(image);
    expect_sample(t, {0.5f, 0.95f}, nearest_clamp, glm::vec3(1.0f));
    expect_sample(t, {0.5f, 0.05f}, nearest_clamp, glm::vec3(0.0f));
}

TEST(Sampling, TextureFromImageDividesBy255WithoutGamma) {
    motor::test::points(2);
    motor::Image image(2, 1);
    image.at(0, 0) = {0, 51, 255};
    image.at(1, 0) = {128, 1, 254};
    const Texture t = motor::texture_from_image(image);
    ASSERT_EQ(t.width, 2) << "texture_from_image() of a 2 x 1 image: width 2, seen " << t.width;
    ASSERT_EQ(t.height, 1) << "texture_from_image() of a 2 x 1 image: height 1, seen " << t.height;
    ASSERT_EQ(t.texels.size(), 2u) << "a 2 x 1 texture holds 2 texels, seen " << t.texels.size();
    expect_color(t.at(0, 0), {0.0f, 0.2f, 1.0f}, "texel (0, 0) of the 8-bit pixel (0, 51, 255): each channel / 255",
                 1e-6f, " (no gamma curve: 51 is 0.2 exactly, not 0.033)");
    expect_color(t.at(1, 0), {128 / 255.0f, 1 / 255.0f, 254 / 255.0f},
                 "texel (1, 0) of the 8-bit pixel (128, 1, 254): each channel / 255 (not / 256, no gamma)");
}

TEST(Sampling, BilinearBlendsTheFourNearestTexelCentres) {
    motor::test::points(4);
    const Texture t = grid();
    // At a texel centre: that texel exactly.
    expect_sample(t, {0.375f, 0.25f}, bilinear_clamp, texel(1, 1));
    // Halfway between the centres of (1,0) and (2,0) (u = ½, v = ¾): their mean.
    expect_sample(t, {0.5f, 0.75f}, bilinear_clamp, (texel(1, 0) + texel(2, 0)) * 0.5f);
    // u = 0.3125 is texel coordinate x = 0.3125·4 − ½ = 0.75: ¼ of column 0 and ¾ of
    // column 1; v = ½ is y = (1 − ½)·2 − ½ = ½: halfway between rows 0 and 1.
    const glm::vec3 want = 0.5f * (0.25f * texel(0, 0) + 0.75f * texel(1, 0)) +
                           0.5f * (0.25f * texel(0, 1) + 0.75f * texel(1, 1));
    expect_sample(t, {0.3125f, 0.5f}, bilinear_clamp, want);
    // Written out: r = 0.75/8, g = 0.5/8, b = 1/8.
    expect_sample(t, {0.3125f, 0.5f}, bilinear_clamp, {0.75f / 8, 0.5f / 8, 1.0f / 8});
}

TEST(Sampling, RepeatTilesAcrossTheBordersAndForNegativeAndHugeUv) {
    motor::test::points(4);
    const Texture t = grid();
    // Bilinear at u = 0 lies halfway between the centres of the last and first columns.
    expect_sample(t, {0.0f, 0.75f}, bilinear_repeat, (texel(3, 0) + texel(0, 0)) * 0.5f);
    // And at v = 1 (the top edge) halfway between the top row and the bottom row.
    expect_sample(t, {0.125f, 1.0f}, bilinear_repeat, (texel(0, 0) + texel(0, 1)) * 0.5f);
    // u and u + k read the same texel, k any whole number, negative too.
    for (const float k : {1.0f, 2.0f, -1.0f, -3.0f, 1024.0f, -65536.0f}) {
        expect_sample(t, {0.30f + k, 0.90f}, nearest_repeat, texel(1, 0));
        expect_sample(t, {0.60f, 0.20f + k}, nearest_repeat, texel(2, 1));
    }
    // −0.1 ≡ 0.9 (column 3), −0.6 ≡ 0.4 (row 1).
    expect_sample(t, {-0.1f, -0.6f}, nearest_repeat, texel(3, 1));
    // Huge values are still finite and defined: 1e30 has no fraction left in float, so it
    // reads like u = 0 (column 0; v = 0 ≡ v = 1 under repeat, the top row).
    expect_sample(t, {1e30f, 1e30f}, nearest_repeat, texel(0, 0));
    expect_sample(t, {-1e30f, 3e38f}, bilinear_repeat, sample(t, {0.0f, 0.0f}, bilinear_repeat));
}

TEST(Sampling, RepeatBlendsAcrossTheRightAndBottomSeams) {
    motor::test::points(3);
    // Within half a texel of u = 1 the bilinear footprint crosses the right edge: under
    // repeat the column after the last is column 0 again. u = 0.95 is texel coordinate
    // x = 0.95·4 − ½ = 3.3: 70% of column 3 and 30% of column 0. v = ¾ is row 0's centre.
    const Texture t = grid();
    const glm::vec3 right = sample(t, {0.95f, 0.75f}, bilinear_repeat);
    const glm::vec3 want_right = 0.7f * texel(3, 0) + 0.3f * texel(0, 0);  // r = 0.2625
    EXPECT_NEAR(right.r, want_right.r, 1e-6f)
        << "bilinear, repeat, at u = 0.95, v = 0.75: red " << right.r << ", expected " << want_right.r
        << " (70% of column 3, red 0.375, and 30% of column 0, red 0); 0.375 means the last column "
           "was clamped at the seam instead of wrapping to column 0";
    // Within half a texel of v = 0 (the image's bottom row) the footprint crosses the bottom
    // edge: the row below the last is row 0, the top one. v = 0.05 is row coordinate
    // y = 0.95·2 − ½ = 1.4: 60% of row 1 and 40% of row 0. u = 0.375 is column 1's centre.
    const glm::vec3 bottom = sample(t, {0.375f, 0.05f}, bilinear_repeat);
    const glm::vec3 want_bottom = 0.6f * texel(1, 1) + 0.4f * texel(1, 0);  // g = 0.075
    EXPECT_NEAR(bottom.g, want_bottom.g, 1e-6f)
        << "bilinear, repeat, at u = 0.375, v = 0.05: green " << bottom.g << ", expected " << want_bottom.g
        << " (60% of the bottom row, green 0.125, and 40% of the top row, green 0); 0.125 means the "
           "bottom row was clamped at the seam instead of wrapping to the top row";
    // The corner: both seams at once, u = 0.95 and v = 0.05.
    const glm::vec3 corner = sample(t, {0.95f, 0.05f}, bilinear_repeat);
    const glm::vec3 want_corner = 0.6f * (0.7f * texel(3, 1) + 0.3f * texel(0, 1)) +
                                  0.4f * (0.7f * texel(3, 0) + 0.3f * texel(0, 0));
    EXPECT_NEAR(corner.r, want_corner.r, 1e-6f) << "at u = 0.95, v = 0.05 (red)";
    EXPECT_NEAR(corner.g, want_corner.g, 1e-6f) << "at u = 0.95, v = 0.05 (green)";
    // Under clamp the same points read the border texels alone.
    expect_sample(t, {0.95f, 0.75f}, bilinear_clamp, texel(3, 0));
    expect_sample(t, {0.375f, 0.05f}, bilinear_clamp, texel(1, 1));
}

TEST(Sampling, ClampExtendsTheBorderTexels) {
    motor::test::points(4);
    const Texture t = grid();
    // Beyond the left edge: column 0; beyond the right: column 3; below v = 0: row 1.
    expect_sample(t, {-5.0f, 0.9f}, nearest_clamp, texel(0, 0));
    expect_sample(t, {7.0f, 0.9f}, nearest_clamp, texel(3, 0));
    expect_sample(t, {0.6f, -2.0f}, nearest_clamp, texel(2, 1));
    expect_sample(t, {0.6f, 1e30f}, nearest_clamp, texel(2, 0));
    // u = 1 exactly is the right edge: still column 3, never column 4.
    expect_sample(t, {1.0f, 0.0f}, nearest_clamp, texel(3, 1));
    // Bilinear at the edges does not blend with the opposite side: at u = 0 it is column 0
    // alone (between rows: v = ½ is halfway between rows 0 and 1).
    expect_sample(t, {0.0f, 0.5f}, bilinear_clamp, (texel(0, 0) + texel(0, 1)) * 0.5f);
    expect_sample(t, {-1e30f, 0.75f}, bilinear_clamp, texel(0, 0));
    expect_sample(t, {1e30f, -1e30f}, bilinear_clamp, texel(3, 1));
}

TEST(Sampling, NonFiniteUvAndEmptyTextureGiveTheMissingColour) {
    motor::test::points(2);
    const Texture t = grid();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    for (const Sampler& s : {nearest_repeat, nearest_clamp, bilinear_repeat, bilinear_clamp})
        for (const glm::vec2 uv : {glm::vec2(nan, 0.5f), glm::vec2(0.5f, nan), glm::vec2(nan, nan),
                                   glm::vec2(inf, 0.5f), glm::vec2(0.5f, -inf)}) {
            expect_sample(t, uv, s, motor::missing_texel_color, 0.0f);
            expect_sample(Texture{}, {0.5f, 0.5f}, s, motor::missing_texel_color, 0.0f);
        }
    // A texture whose texel count does not match its size is refused the same way.
    Texture broken = grid();
    broken.texels.pop_back();
    expect_sample(broken, {0.5f, 0.5f}, bilinear_repeat, motor::missing_texel_color, 0.0f);
}

}  // namespace
