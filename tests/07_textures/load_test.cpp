// Chapter 07: reading textures from files, and the committed textures themselves.

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "motor/error.hpp"
#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

/// CRC-32 (ISO 3309, as PNG uses), bit by bit: slow and obviously right.
std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        crc ^= b;
        for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc ^ 0xFFFFFFFFu;
}

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
            static_cast<char>(v)};
}

/// One PNG chunk: length, type, data, CRC of type + data.
std::string chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

/// A well-formed PNG header (signature, IHDR for 8-bit RGB) claiming width × height, then
/// a tiny IDAT (an empty stored zlib block) and IEND: a small file that lies about its size.
std::string png_claiming(std::uint32_t width, std::uint32_t height) {
    const std::string signature = "\x89PNG\r\n\x1a\n";
    const std::string ihdr = be32(width) + be32(height) + std::string("\x08\x02\x00\x00\x00", 5);
    const std::string idat("\x78\x01\x01\x00\x00\xff\xff\x00\x00\x00\x01", 11);
    return signature + chunk("IHDR", ihdr) + chunk("IDAT", idat) + chunk("IEND", "");
}

void write_bytes(const fs::path& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The message load_texture throws for `path`; fails the test when it does not throw
/// motor::Error.
std::string load_error(const fs::path& path) {
    try {
        motor::load_texture(path);
    } catch (const motor::Error& e) {
        EXPECT_EQ(e.file(), path.string()) << "the error's file() should be " << path << ", seen " << e.file();
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than motor::Error: " << e.what();
        return {};
    }
    ADD_FAILURE() << "load_texture(" << path << ") did not throw";
    return {};
}

/// The check that load_texture(`path`) throws a motor::Error whose message holds `words`;
/// `why` is the case, in the course's words.
void expect_error_says(const fs::path& path, const std::string& words, const std::string& why) {
    const std::string message = load_error(path);
    EXPECT_NE(message.find(words), std::string::npos)
        << why << ": load_texture(" << path.filename() << ") should throw a motor::Error saying \"" << words
        << "\"; it said \"" << message << "\"";
}

TEST(LoadTexture, ReadsAPngTexelForTexel) {
    motor::test::points(3);
    const fs::path dir = motor::test::output_dir();
    motor::Image image(3, 2);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i)
            image.at(i, j) = {static_cast<std::uint8_t>(40 * i), static_cast<std::uint8_t>(100 * j), 7};
    motor::write_png(image, dir / "small.png");
    const motor::Texture t = motor::load_texture(dir / "small.png");
    ASSERT_EQ(t.width, 3) << "a 3 x 2 PNG gives a 3 x 2 texture, seen " << t.width << " x " << t.height;
    ASSERT_EQ(t.height, 2) << "a 3 x 2 PNG gives a 3 x 2 texture, seen " << t.width << " x " << t.height;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
            const glm::vec3 want(40 * i / 255.0f, 100 * j / 255.0f, 7 / 255.0f);
            const std::string where = "texel (" + std::to_string(i) + ", " + std::to_string(j) + ") of the 8-bit "
                                      "pixel (" + std::to_string(40 * i) + ", " + std::to_string(100 * j) +
                                      ", 7): expected each channel / 255, " + ::testing::PrintToString(want) +
                                      ", seen " + ::testing::PrintToString(t.at(i, j));
            EXPECT_FLOAT_EQ(t.at(i, j).r, want.r) << where << " (red)";
            EXPECT_FLOAT_EQ(t.at(i, j).g, want.g) << where << " (green)";
            EXPECT_FLOAT_EQ(t.at(i, j).b, want.b) << where << " (blue)";
        }
}

TEST(LoadTexture, MissingFileAndFolderAreErrors) {
    motor::test::points(1);
    const fs::path dir = motor::test::output_dir();
    expect_error_says(dir / "no_such_texture.png", "no such file", "a file that does not exist");
    expect_error_says(dir, "folder", "a folder, not a file");
}

TEST(LoadTexture, TruncatedPngIsAnError) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    motor::write_png(motor::marble_image(64), dir / "whole.png");
    const std::string bytes = read_bytes(dir / "whole.png");
    ASSERT_GT(bytes.size(), 1000u) << "the test's own premise: the marble PNG is more than 1000 bytes";
    // Cut in the middle of the pixel data (the header still reads), and inside the header.
    write_bytes(dir / "half.png", bytes.substr(0, bytes.size() / 2));
    write_bytes(dir / "header_cut.png", bytes.substr(0, 20));
    expect_error_says(dir / "half.png", "corrupt", "a PNG cut in the middle of its pixel data");
    EXPECT_FALSE(load_error(dir / "header_cut.png").empty())
        << "a PNG cut inside its header (20 bytes): load_texture() should throw a motor::Error with a message";
}

TEST(LoadTexture, HeaderClaimingAHugeImageIsRefusedBeforeAllocating) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    // 100000 × 100000 × 3 bytes would be 30 GB: stb_image's own header check refuses it.
    write_bytes(dir / "huge.png", png_claiming(100000, 100000));
    ASSERT_LT(fs::file_size(dir / "huge.png"), 100u) << "the test's own premise: the crafted file is tiny";
    expect_error_says(dir / "huge.png", "huge.png", "a header claiming 100000 x 100000 texels (30 GB)");
    // 10000 × 10000 (300 MB) passes stb_image's check; Motor's limit (4096² texels), read
    // from the header before any pixel memory exists, refuses it. The message shows that
    // this check fired, not a failed decode after a 300 MB allocation.
    write_bytes(dir / "large.png", png_claiming(10000, 10000));
    const std::string message = load_error(dir / "large.png");
    EXPECT_NE(message.find("10000x10000"), std::string::npos) << message;
    EXPECT_NE(message.find("limit"), std::string::npos) << message;
    // The same header claiming a 1 × 1 image is accepted as far as the header goes, so the
    // crafted bytes are a real PNG header and the refusals above are about size alone.
    write_bytes(dir / "tiny.png", png_claiming(1, 1));
    const std::string tiny = load_error(dir / "tiny.png");
    EXPECT_EQ(tiny.find("limit"), std::string::npos)
        << "the same crafted header claiming 1 x 1 texels is within the limit, yet the error was \"" << tiny << "\"";
}

TEST(LoadTexture, TextFileIsAnError) {
    motor::test::points(1);
    const fs::path dir = motor::test::output_dir();
    write_bytes(dir / "notes.png", "this is not an image\n");
    expect_error_says(dir / "notes.png", "not a readable image", "a text file named .png");
}

/// Mean absolute difference between neighbouring texels across column i|i+1 (mod width).
double column_step(const motor::Image& image, int i) {
    double sum = 0.0;
    for (int j = 0; j < image.height; ++j) {
        const motor::Rgb8 a = image.at(i, j), b = image.at((i + 1) % image.width, j);
        sum += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    }
    return sum / image.height;
}

/// The same across row j|j+1 (mod height).
double row_step(const motor::Image& image, int j) {
    double sum = 0.0;
    for (int i = 0; i < image.width; ++i) {
        const motor::Rgb8 a = image.at(i, j), b = image.at(i, (j + 1) % image.height);
        sum += std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
    }
    return sum / image.width;
}

TEST(CommittedTextures, AreSmallSquareAndLoad) {
    motor::test::points(1);
    for (const char* name : {"textures/checker.png", "textures/material1.png", "textures/material2.png"}) {
        const fs::path path = motor::test::asset(name);
        ASSERT_TRUE(fs::exists(path)) << "the committed texture " << path << " is missing";
        EXPECT_LT(fs::file_size(path), 200u * 1024u) << path << " is " << fs::file_size(path) / 1024
                                                     << " KiB, expected under 200 KiB";
        const motor::Texture t = motor::load_texture(path);
        EXPECT_EQ(t.width, 256) << path << " should load as 256 x 256 texels, seen " << t.width << " x " << t.height;
        EXPECT_EQ(t.height, 256) << path << " should load as 256 x 256 texels, seen " << t.width << " x "
                                 << t.height;
    }
}

TEST(CommittedTextures, AreWhatTheGeneratorsMake) {
    motor::test::points(2);
    // The provenance claim of assets/README.md: the committed PNGs are the generators'
    // output (≤ 1 level apart, room for a libm that rounds sin or pow differently).
    const std::array<std::pair<const char*, motor::Image>, 3> made{{
        {"textures/checker.png", motor::checker_image(256, 8)},
        {"textures/material1.png", motor::marble_image(256)},
        {"textures/material2.png", motor::brushed_metal_image(256)},
    }};
    for (const auto& [name, image] : made) {
        const motor::Image committed = motor::read_image(motor::test::asset(name));
        ASSERT_EQ(committed.width, image.width) << name << " is " << committed.width << " wide, its generator makes "
                                                << image.width;
        ASSERT_EQ(committed.height, image.height) << name << " is " << committed.height << " high, its generator "
                                                  << "makes " << image.height;
        const int max_abs = motor::compare_images(image, committed).max_abs;
        EXPECT_LE(max_abs, 1) << name << " differs from its generator's output by up to " << max_abs
                              << " levels (8-bit), expected at most 1: regenerate it with chapter-07 --write-assets";
    }
}

TEST(CommittedTextures, TileWithoutASeam) {
    motor::test::points(2);
    // Under Wrap::repeat the last column meets the first and the last row the first: the
    // step across that border must look like any other step between neighbours.
    for (const char* name : {"textures/material1.png", "textures/material2.png"}) {
        const motor::Image image = motor::read_image(motor::test::asset(name));
        double columns = 0.0, rows = 0.0;
        for (int k = 0; k + 1 < image.width; ++k) columns += column_step(image, k);
        for (int k = 0; k + 1 < image.height; ++k) rows += row_step(image, k);
        columns /= image.width - 1;
        rows /= image.height - 1;
        EXPECT_LT(column_step(image, image.width - 1), 2.0 * columns + 1.0)
            << name << ": the step from the last column to the first is " << column_step(image, image.width - 1)
            << " levels on average, a step between neighbours " << columns << ": a seam shows under repeat";
        EXPECT_LT(row_step(image, image.height - 1), 2.0 * rows + 1.0)
            << name << ": the step from the last row to the first is " << row_step(image, image.height - 1)
            << " levels on average, a step between neighbours " << rows << ": a seam shows under repeat";
    }
    // The checker's border steps are exactly its interior cell borders: light meets dark.
    const motor::Image checker = motor::read_image(motor::test::asset("textures/checker.png"));
    EXPECT_DOUBLE_EQ(column_step(checker, 255), column_step(checker, 31))
        << "the checker's step across its right border should be a cell border's (column 31|32)";
    EXPECT_DOUBLE_EQ(row_step(checker, 255), row_step(checker, 31))
        << "the checker's step across its bottom border should be a cell border's (row 31|32)";
}

}  // namespace
