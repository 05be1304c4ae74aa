// The model matrix of report 6.1: each rotation's direction, the Euler order, the turn of
// the R key, and why twelve turns of 30° come back only nearly to the start.

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "motor/transform.hpp"
#include "test_support.hpp"

namespace {

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) {
    return glm::vec3(m * glm::vec4(p, 1.0f));
}

/// The check: `a` is `b` within `tolerance` per coordinate; on failure `what` (the case and
/// the rule), with both points.
void expect_near(const glm::vec3& a, const glm::vec3& b, float tolerance, const std::string& what) {
    const glm::vec3 off = glm::abs(a - b);
    EXPECT_TRUE(off.x <= tolerance && off.y <= tolerance && off.z <= tolerance)
        << what << ": expected " << b << ", seen " << a << " (±" << motor::test::number_text(tolerance)
        << " per coordinate)";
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
    const std::string ccw = ": counter-clockwise seen from the positive axis (the opposite sign is the transpose)";
    expect_near(apply(motor::rotation_z(90), {1, 0, 0}), {0, 1, 0}, e, "rotation_z(90) takes +x to +y" + ccw);
    expect_near(apply(motor::rotation_x(90), {0, 1, 0}), {0, 0, 1}, e, "rotation_x(90) takes +y to +z" + ccw);
    expect_near(apply(motor::rotation_y(90), {0, 0, 1}), {1, 0, 0}, e, "rotation_y(90) takes +z to +x" + ccw);
    // 30° by hand: (cos 30°, sin 30°) = (0.8660254, 0.5).
    expect_near(apply(motor::rotation_z(30), {1, 0, 0}), {0.8660254f, 0.5f, 0}, e,
                "rotation_z(30) takes +x to (cos 30°, sin 30°, 0)");
    expect_near(apply(motor::rotation_y(30), {1, 0, 0}), {0.8660254f, 0, -0.5f}, e,
                "rotation_y(30) takes +x to (cos 30°, 0, −sin 30°) (z → x about y, so x → −z)");
}

// R = Rx·Ry·Rz: on a column vector z acts first. A hand-traced case: x=90, y=90, z=0 takes
// +x first about y (to −z), then about x (−z goes to +y).
TEST(Transform, EulerOrderIsXYZOnTheObjectsOwnAxes) {
    motor::test::points(3);
    expect_near(apply(motor::euler_rotation({90, 90, 0}), {1, 0, 0}), {0, 1, 0}, 1e-6f,
                "euler_rotation((90, 90, 0)) = Rx·Ry·Rz takes +x about y to −z, then about x to +y"
                " (−z means the order is Ry·Rx)");
    // The other order (y after x) would give +x → +x → −z instead.
    expect_near(apply(motor::rotation_y(90) * motor::rotation_x(90), {1, 0, 0}), {0, 0, -1}, 1e-6f,
                "Ry(90)·Rx(90) takes +x to +x, then to −z");
    // And against glm's own axis-angle rotations, composed in the stated order.
    const glm::vec3 angles{25, -35, 10};
    const glm::mat4 I(1.0f);
    const glm::mat4 expected = glm::rotate(I, glm::radians(angles.x), {1, 0, 0}) *
                               glm::rotate(I, glm::radians(angles.y), {0, 1, 0}) *
                               glm::rotate(I, glm::radians(angles.z), {0, 0, 1});
    EXPECT_LT(max_difference(motor::euler_rotation(angles), expected), 1e-6f)
        << "euler_rotation((25, -35, 10)) should be Rx(25)·Ry(-35)·Rz(10) (z acts first on a column vector): "
        << "expected " << expected << ", seen " << motor::euler_rotation(angles);
}

// M = T · Ry(turn) · R: the turn is about the world's vertical axis through the object's
// origin, after its own rotation, and the translation comes last.
TEST(Transform, ModelMatrixTurnsThenTranslates) {
    motor::test::points(3);
    const glm::mat4 m = motor::model_matrix({90, 0, 0}, {1, 2, 3}, 90);
    // +y: Rx(90) → +z; Ry(90) → +x; + (1,2,3).
    expect_near(apply(m, {0, 1, 0}), {2, 2, 3}, 1e-6f,
                "model_matrix(rotation (90, 0, 0), position (1, 2, 3), turn 90) = T·Ry(90)·R takes +y by Rx(90) to "
                "+z, by the turn to +x, then adds (1, 2, 3)");
    expect_near(apply(m, {0, 0, 0}), {1, 2, 3}, 0.0f,
                "the model matrix takes the object's origin to its position (1, 2, 3): the translation comes last");
    EXPECT_EQ(m[3][3], 1.0f) << "the model matrix's corner m[3][3] is 1, seen " << m[3][3];
    EXPECT_EQ(glm::vec4(m[0][3], m[1][3], m[2][3], m[3][3]), glm::vec4(0, 0, 0, 1))
        << "the model matrix's bottom row is (0, 0, 0, 1) (an affine map); seen " << m
        << " (is the translation in the last column, m[3]?)";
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
    ASSERT_EQ(turn, 360.0f) << "the test's own premise: twelve 30° steps add up to 360 exactly in float";
    const std::string reduce = ": reduce the angle in degrees (fmod 360, then whole quarter turns) before "
                               "converting to radians; sin(radians(360°)) is 1.7e-7, not 0";
    EXPECT_EQ(motor::model_matrix({0, 0, 0}, {0, 0, 0}, turn), I)
        << "a turn of 360° must be the identity exactly, seen " << motor::model_matrix({0, 0, 0}, {0, 0, 0}, turn)
        << reduce;
    EXPECT_EQ(motor::model_matrix({0, 0, 0}, {0, 0, 0}, 36000.0f), I)  // 1200 presses
        << "a turn of 36000° (1200 presses of R) must be the identity exactly" << reduce;
    EXPECT_EQ(motor::rotation_y(-720.0f), I)
        << "rotation_y(-720) must be the identity exactly, seen " << motor::rotation_y(-720.0f) << reduce;

    // The naive conversion is not exact, which is why the reduction is there.
    EXPECT_NE(std::sin(glm::radians(360.0f)), 0.0f) << "the test's own premise about float (not your code)";
    EXPECT_NE(std::cos(glm::radians(90.0f)), 0.0f) << "the test's own premise about float (not your code)";
    // Vertices turned in place twelve times have moved (by a few 1e-7 on a unit-sized mesh).
    const glm::mat4 step = motor::rotation_y(30.0f);
    float moved = 0.0f;
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 start(std::sin(0.37f * i), std::cos(0.91f * i), std::sin(1.3f * i + 0.2f));
        glm::vec3 p = start;
        for (int k = 0; k < 12; ++k) p = apply(step, p);
        moved = std::max(moved, glm::length(p - start));
    }
    EXPECT_GT(moved, 0.0f) << "points turned in place twelve times by rotation_y(30) came back exactly; the test "
                              "expects float rounding to move them a little (is rotation_y(30) exact? it cannot be)";
    EXPECT_LT(moved, 1e-5f) << "points turned in place twelve times by rotation_y(30) moved by " << moved
                            << ", expected a few 1e-7: is rotation_y(30) a rotation (cos 30°, sin 30° in degrees)?";
}

// Three presses are exactly a quarter turn: a permutation of the axes with signs, which is
// what makes `--keys RRR` and `--rotate-y 90` the same image.
TEST(Transform, QuarterTurnsAreExactPermutations) {
    motor::test::points(1);
    const std::string exact = " exactly: a quarter turn has cosine 0 and sine ±1, no rounding (reduce to whole "
                              "quarter turns first)";
    EXPECT_EQ(apply(motor::rotation_y(90), {1, 2, 3}), glm::vec3(3, 2, -1))
        << "rotation_y(90) takes (1, 2, 3) to (3, 2, -1)" << exact << "; seen "
        << apply(motor::rotation_y(90), {1, 2, 3});
    EXPECT_EQ(apply(motor::rotation_x(-90), {1, 2, 3}), glm::vec3(1, 3, -2))
        << "rotation_x(-90) takes (1, 2, 3) to (1, 3, -2)" << exact << "; seen "
        << apply(motor::rotation_x(-90), {1, 2, 3});
    EXPECT_EQ(apply(motor::rotation_z(270), {1, 2, 3}), glm::vec3(2, -1, 3))
        << "rotation_z(270) takes (1, 2, 3) to (2, -1, 3)" << exact << "; seen "
        << apply(motor::rotation_z(270), {1, 2, 3});
    EXPECT_EQ(motor::rotation_y(30.0f + 30.0f + 30.0f), motor::rotation_y(90.0f))
        << "three presses of R (30° each) must be the quarter turn rotation_y(90)" << exact;
    // Angles just off a quarter turn keep their small sine.
    EXPECT_FLOAT_EQ(apply(motor::rotation_z(90.001f), {1, 0, 0}).x, -std::sin(glm::radians(90.001f - 90.0f)))
        << "rotation_z(90.001) takes +x to x = −sin(0.001°) = -1.745e-5, seen "
        << apply(motor::rotation_z(90.001f), {1, 0, 0}).x << " (the angle left after the quarter turns keeps its "
        << "small sine)";
}
