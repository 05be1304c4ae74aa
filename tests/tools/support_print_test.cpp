/// \file support_print_test.cpp
/// \brief What the graded suites' support prints and writes when a test fails: GLM values as
/// numbers and names (test_print.hpp), and a golden image's failure in one folder. The DISABLED_ cases
/// fail on purpose; tests/tools/test_grade.py runs them in a process of their own and reads
/// what they print, as a student would read it.

#include <cmath>
#include <limits>

#include "test_support.hpp"

namespace {

constexpr float nan_value = std::numeric_limits<float>::quiet_NaN();

TEST(GlmPrint, VectorsPrintTheirTypeAndNumbers) {
    EXPECT_EQ(testing::PrintToString(glm::vec3(0.25f, nan_value, 1.0f)), "vec3(0.25, NaN, 1)");
    EXPECT_EQ(testing::PrintToString(glm::vec2(-1.5f, 400.0f)), "vec2(-1.5, 400)");
    EXPECT_EQ(testing::PrintToString(glm::vec4(0, 1, std::numeric_limits<float>::infinity(), -0.125f)),
              "vec4(0, 1, inf, -0.125)");
    EXPECT_EQ(testing::PrintToString(glm::ivec2(3, -1)), "ivec2(3, -1)");
    EXPECT_EQ(testing::PrintToString(glm::dvec3(0.1, 2, 3)), "dvec3(0.1, 2, 3)");
    EXPECT_EQ(testing::PrintToString(glm::u8vec3(255, 0, 7)), "u8vec3(255, 0, 7)");
}

TEST(GlmPrint, MatricesPrintTheirColumns) {
    glm::mat3 m(1.0f);
    m[2][0] = 5.0f;  // column 2, row 0
    EXPECT_EQ(testing::PrintToString(m), "mat3(columns (1, 0, 0), (0, 1, 0), (5, 0, 1))");
    EXPECT_EQ(testing::PrintToString(glm::dmat4(2.0)),
              "dmat4(columns (2, 0, 0, 0), (0, 2, 0, 0), (0, 0, 2, 0), (0, 0, 0, 2))");
}

TEST(GlmPrint, TwoUnequalFloatsNeverPrintAlike) {
    const float a = 0.1f;
    const float b = std::nextafter(a, 1.0f);
    EXPECT_NE(testing::PrintToString(glm::vec2(a, 0)), testing::PrintToString(glm::vec2(b, 0)));
    EXPECT_EQ(std::stof(motor::test::number_text(b)), b);
}

TEST(GlmPrint, ATestCanStreamAVectorIntoItsMessage) {
    std::ostringstream out;
    out << "got " << glm::vec3(1, 2, 3);
    EXPECT_EQ(out.str(), "got vec3(1, 2, 3)");
}

TEST(CoursePrint, ColoursAndEnumsPrintAsTheCourseNamesThem) {
    EXPECT_EQ(testing::PrintToString(motor::Rgb8{255, 0, 7}), "Rgb8(255, 0, 7)");
    EXPECT_EQ(testing::PrintToString(motor::ShadingMode::gouraud), "gouraud");
    EXPECT_EQ(testing::PrintToString(motor::TriangleFate::drawn), "motor::TriangleFate 3");
}

// Fails on purpose (test_grade.py): what a failed comparison of two vec3 prints.
TEST(FailingOnPurpose, DISABLED_Vec3Comparison) {
    EXPECT_EQ(glm::vec3(0.25f, nan_value, 1.0f), glm::vec3(0.25f, 0.5f, 1.0f))
        << "the normal at pixel (3, 4) is not a number: normalised a zero vector?\nsecond line of the explanation";
}

// Fails on purpose (test_grade.py): a failure with nothing streamed into it.
TEST(FailingOnPurpose, DISABLED_NothingExplained) { EXPECT_LE(2.5, 1.0); }

// Fails on purpose (test_grade.py): a golden image missed; its images go to one folder.
TEST(FailingOnPurpose, DISABLED_GoldenImage) {
    const motor::Image golden = motor::read_image(std::string(MOTOR_TEST_GOLDEN_DIR) + "/" + GOLDEN_NAME + ".png");
    motor::Image changed = golden;
    for (motor::Rgb8& p : changed.pixels) p = {std::uint8_t(255 - p.r), std::uint8_t(255 - p.g), std::uint8_t(255 - p.b)};
    motor::test::expect_matches_golden(changed, GOLDEN_NAME);
}

}  // namespace
