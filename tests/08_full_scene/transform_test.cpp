// The model matrix of report 6.1: each rotation's direction, the Euler order, the turn of
// the R key, and why twelve turns of 30° come back only nearly to the start.

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "motor/transform.hpp"
#include "test_support.hpp"

namespace {

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance) {
    EXPECT_NEAR(a.x, b.x, tolerance);
    EXPECT_NEAR(a.y, b.y, tolerance);
    EXPECT_NEAR(a.z, b.z, tolerance);
}

float max_difference(const glm::mat4& a, const glm::mat4& b) {
    float worst = 0.0f;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) worst = std::max(worst, std::abs(a[c][r] - b[c][r]));
    return worst;
}

}  // namespace

// Right-handed, counter-clockwise seen from the positive axis: x→y about z, y→z about x,
// z→x about y (the cyclic order of the axes).
TEST(Transform, EachRotationTurnsCounterClockwiseSeenFromItsAxis) {
    motor::test::points(3);
    const float e = 1e-6f;
    expect_near(apply(motor::rotation_z(90), {1, 0, 0}), {0, 1, 0}, e);
    expect_near(apply(motor::rotation_x(90), {0, 1, 0}), {0, 0, 1}, e);
    expect_near(apply(motor::rotation_y(90), {0, 0, 1}), {1, 0, 0}, e);
    // 30° by hand: (cos 30°, sin 30°) = (0.8660254, 0.5).
    expect_near(apply(motor::rotation_z(30), {1, 0, 0}), {0.8660254f, 0.5f, 0}, e);
    expect_near(apply(motor::rotation_y(30), {1, 0, 0}), {0.8660254f, 0, -0.5f}, e);
}

// R = Rx·Ry·Rz: on a column vector z acts first. A hand-traced case: x=90, y=90, z=0 takes
// +x first about y (to −z), then about x (−z goes to +y).
TEST(Transform, EulerOrderIsXYZOnTheObjectsOwnAxes) {
    motor::test::points(3);
    expect_near(apply(motor::euler_rotation({90, 90, 0}), {1, 0, 0}), {0, 1, 0}, 1e-6f);
    // The other order (y after x) would give +x → +x → −z instead.
    expect_near(apply(motor::rotation_y(90) * motor::rotation_x(90), {1, 0, 0}), {0, 0, -1}, 1e-6f);
    // And against glm's own axis-angle rotations, composed in the stated order.
    const glm::vec3 angles{25, -35, 10};
    const glm::mat4 I(1.0f);
    const glm::mat4 expected = glm::rotate(I, glm::radians(angles.x), {1, 0, 0}) *
                               glm::rotate(I, glm::radians(angles.y), {0, 1, 0}) *
                               glm::rotate(I, glm::radians(angles.z), {0, 0, 1});
    EXPECT_LT(max_difference(motor::euler_rotation(angles), expected), 1e-6f);
}

// M = T · Ry(turn) · R: the turn is about the world's vertical axis through the object's
// origin, after its own rotation, and the translation comes last.
TEST(Transform, ModelMatrixTurnsThenTranslates) {
    motor::test::points(3);
    const glm::mat4 m = motor::model_matrix({90, 0, 0}, {1, 2, 3}, 90);
    // +y: Rx(90) → +z; Ry(90) → +x; + (1,2,3).
    expect_near(apply(m, {0, 1, 0}), {2, 2, 3}, 1e-6f);
    expect_near(apply(m, {0, 0, 0}), {1, 2, 3}, 0.0f);
    EXPECT_EQ(m[3][3], 1.0f);
    EXPECT_EQ(glm::vec4(m[0][3], m[1][3], m[2][3], m[3][3]), glm::vec4(0, 0, 0, 1));
}

// Twelve presses of R are a turn of 360°, and Motor comes back exactly, with zero tolerance.
// That is not automatic in float: radians(360°) rounds to 6.2831855f, 1.75e-7 above 2π, so
// sin(radians(360°)) is about 1.7e-7 and the vertices would move by up to that much (a few
// pixels could change where a centre sits on an edge). Motor keeps the angle in degrees,
// reduces it exactly (fmod 360, then whole quarter turns) and only then converts to radians.
// Turning the vertices themselves by Ry(30°) twelve times — the report's in-place rotation
// of its vertex array — is shown here to miss the start.
TEST(Transform, TwelveTurnsOf30DegreesReturnExactly) {
    motor::test::points(3);
    const glm::mat4 I(1.0f);
    float turn = 0.0f;
    for (int i = 0; i < 12; ++i) turn += 30.0f;
    ASSERT_EQ(turn, 360.0f);  // 30° steps are exact in float
    EXPECT_EQ(motor::model_matrix({0, 0, 0}, {0, 0, 0}, turn), I);
    EXPECT_EQ(motor::model_matrix({0, 0, 0}, {0, 0, 0}, 36000.0f), I);  // 1200 presses
    EXPECT_EQ(motor::rotation_y(-720.0f), I);

    // The naive conversion is not exact, which is why the reduction is there.
    EXPECT_NE(std::sin(glm::radians(360.0f)), 0.0f);
    EXPECT_NE(std::cos(glm::radians(90.0f)), 0.0f);
    // Vertices turned in place twelve times have moved (by a few 1e-7 on a unit-sized mesh).
    const glm::mat4 step = motor::rotation_y(30.0f);
    float moved = 0.0f;
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 start(std::sin(0.37f * i), std::cos(0.91f * i), std::sin(1.3f * i + 0.2f));
        glm::vec3 p = start;
        for (int k = 0; k < 12; ++k) p = apply(step, p);
        moved = std::max(moved, glm::length(p - start));
    }
    EXPECT_GT(moved, 0.0f);
    EXPECT_LT(moved, 1e-5f);
}

// Three presses are exactly a quarter turn: a permutation of the axes with signs, which is
// what makes `--keys RRR` and `--rotate-y 90` the same image.
TEST(Transform, QuarterTurnsAreExactPermutations) {
    motor::test::points(1);
    EXPECT_EQ(apply(motor::rotation_y(90), {1, 2, 3}), glm::vec3(3, 2, -1));
    EXPECT_EQ(apply(motor::rotation_x(-90), {1, 2, 3}), glm::vec3(1, 3, -2));
    EXPECT_EQ(apply(motor::rotation_z(270), {1, 2, 3}), glm::vec3(2, -1, 3));
    EXPECT_EQ(motor::rotation_y(30.0f + 30.0f + 30.0f), motor::rotation_y(90.0f));
    // Angles just off a quarter turn keep their small sine.
    EXPECT_FLOAT_EQ(apply(motor::rotation_z(90.001f), {1, 0, 0}).x,
                    -std::sin(glm::radians(90.001f - 90.0f)));
}
