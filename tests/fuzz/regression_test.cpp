// Regression tests for what the fuzzers (and probing past their input size) found: each
// input that once crashed, overflowed or tripped a sanitizer is committed under
// tests/fuzz/regressions/ and must now be refused with a motor::Error that says why.
// Built by the normal build as test-fuzz-regressions (label fuzz); tests/fuzz/README.md
// tells the story of each.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/obj.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/texture.hpp"

namespace {

namespace fs = std::filesystem;

fs::path regression(const std::string& name) { return fs::path(MOTOR_FUZZ_REGRESSIONS_DIR) / name; }

std::string read_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    EXPECT_TRUE(in) << path;
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The motor::Error that `f` throws; fails the test when it throws nothing or anything else.
template <class F>
motor::Error error_of(F&& f) {
    try {
        f();
    } catch (const motor::Error& e) {
        return e;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "threw something other than motor::Error: " << e.what();
        return motor::Error("", "wrong exception");
    }
    ADD_FAILURE() << "did not throw";
    return motor::Error("", "no exception");
}

bool mentions(const motor::Error& e, const std::string& text) {
    return std::string(e.what()).find(text) != std::string::npos;
}

// ---- fuzz_obj: an exponent tinyobjloader's number parser cannot take --------------------

TEST(FuzzObj, HugeExponentOfZeroIsRefusedWithItsLine) {
    // "0e9993" is exactly 0 (std::from_chars in the validation pass), but tinyobjloader
    // computes 0 · 5^9993 · 2^9993 = 0 · inf = NaN: a NaN position reached the mesh.
    const std::string text = read_bytes(regression("obj_huge_exponent.obj"));
    const motor::Error e = error_of([&] { motor::parse_obj(text, "huge.obj"); });
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_TRUE(mentions(e, "NaN")) << e.what();
    // The fuzzer's own input, as it found it: the bad vertex is on line 5.
    const fs::path found = regression("obj_huge_exponent_fuzzer.obj");
    const motor::Error f = error_of([&] { motor::load_obj(found); });
    EXPECT_EQ(f.line(), 5) << f.what();
    EXPECT_EQ(f.file(), found.string());
}

TEST(FuzzObj, HugeExponentInAUvOrANormalIsRefusedToo) {
    const std::string uv = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 0e999 1\nvt 1 1\nf 1/1 2/2 3/3\n";
    EXPECT_EQ(error_of([&] { motor::parse_obj(uv, "uv.obj"); }).line(), 5);
    const std::string normal = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 1 0e999 1\nf 1//1 2//2 3//1\n";
    EXPECT_EQ(error_of([&] { motor::parse_obj(normal, "vn.obj"); }).line(), 5);
}

TEST(FuzzObj, OrdinaryExponentsStillRead) {
    // The refusal is of what tinyobjloader misreads, not of exponents: these are exact in
    // float, so the values are known without running the parser.
    const motor::Mesh mesh = motor::parse_obj("v 1e2 0 0\nv 0 2.5E-1 0\nv 0 0 -3e+0\nf 1 2 3\n", "e.obj");
    ASSERT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.positions[0].x, 100.0f);
    EXPECT_EQ(mesh.positions[1].y, 0.25f);
    EXPECT_EQ(mesh.positions[2].z, -3.0f);
}

// ---- scene files: nesting deep enough to overflow the stack ------------------------------

TEST(FuzzScene, DeepNestingIsRefusedNotAStackOverflow) {
    // 100,000 '[' in a camera's "eye": the message about it dumped the value, and
    // nlohmann's dump() recursed once per level until the stack ran out (SIGSEGV).
    const std::string text = read_bytes(regression("scene_deep_nesting.json"));
    ASSERT_GT(text.size(), 200000u);
    const motor::Error e =
        error_of([&] { motor::parse_scene(text, "deep.json", regression(""), {}); });
    EXPECT_TRUE(mentions(e, "nested more than 64 deep")) << e.what();
    EXPECT_EQ(e.file(), "deep.json");
}

TEST(FuzzScene, SixtyFourLevelsAreStillRead) {
    // The root object and 63 lists: within the limit, so the error is the ordinary one
    // about the value, not about nesting. One level more is refused for nesting.
    const auto eye_nested = [](int lists) {
        return "{\"cameras\": [{\"eye\": " + std::string(static_cast<std::size_t>(lists), '[') +
               std::string(static_cast<std::size_t>(lists), ']') + "}]}";
    };
    // root {, cameras [, camera {, then the eye's lists: 3 + 61 = 64 levels.
    const motor::Error within =
        error_of([&] { motor::parse_scene(eye_nested(61), "ok.json", regression(""), {}); });
    EXPECT_FALSE(mentions(within, "nested")) << within.what();
    const motor::Error beyond =
        error_of([&] { motor::parse_scene(eye_nested(62), "deep.json", regression(""), {}); });
    EXPECT_TRUE(mentions(beyond, "nested more than 64 deep")) << beyond.what();
}

// ---- fuzz_texture: stb_image's decoders --------------------------------------------------

TEST(FuzzTexture, JpegWithAnOversizedHuffmanTableNeverReachesStbImage) {
    // A DHT segment whose 16 code counts add up to 289: stb_image 2.27 writes the code
    // lengths past its 257-byte array (UBSan: index 257 out of bounds). Only PNG reaches
    // stb_image now.
    const fs::path path = regression("texture_jpeg_huffman_overflow.jpg");
    const std::string bytes = read_bytes(path);
    ASSERT_EQ(bytes.substr(0, 3), "\xFF\xD8\xFF");  // it is a JPEG
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const motor::Error e = error_of([&] { motor::decode_image(data, bytes.size(), "h.jpg"); });
    EXPECT_TRUE(mentions(e, "not a PNG")) << e.what();
    const motor::Error t = error_of([&] { motor::load_texture(path); });
    EXPECT_TRUE(mentions(t, "not a PNG")) << t.what();
    EXPECT_EQ(t.file(), path.string());
}

TEST(FuzzTexture, EmptyFirstIdatChunkIsRefused) {
    // A 2 × 2 PNG whose first IDAT chunk is empty: stb_image memcpy'd 0 bytes to its
    // still-null data buffer (UBSan: null pointer passed as argument 1).
    const fs::path path = regression("texture_png_empty_idat.png");
    const std::string bytes = read_bytes(path);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const motor::Error e = error_of([&] { motor::decode_image(data, bytes.size(), "e.png"); });
    EXPECT_TRUE(mentions(e, "empty IDAT")) << e.what();
    EXPECT_TRUE(mentions(error_of([&] { motor::read_image(path); }), "empty IDAT"));

    // The same file without the empty chunk (its 12 bytes: length 0, "IDAT", CRC) is a
    // good PNG, and reads as the pixels the regression file was made from.
    const std::string empty_chunk = std::string(4, '\0') + "IDAT";
    const std::size_t at = bytes.find(empty_chunk);
    ASSERT_NE(at, std::string::npos);
    const std::string fixed = bytes.substr(0, at) + bytes.substr(at + 12);
    const motor::Image image = motor::decode_image(
        reinterpret_cast<const unsigned char*>(fixed.data()), fixed.size(), "fixed.png");
    ASSERT_EQ(image.width, 2);
    ASSERT_EQ(image.height, 2);
    EXPECT_EQ(image.at(0, 0), (motor::Rgb8{0x10, 0x80, 0xf0}));
    EXPECT_EQ(image.at(1, 0), (motor::Rgb8{0x20, 0x30, 0x40}));
    EXPECT_EQ(image.at(0, 1), (motor::Rgb8{1, 2, 3}));
    EXPECT_EQ(image.at(1, 1), (motor::Rgb8{4, 5, 6}));
}

TEST(FuzzTexture, ChunkLongerThanTheFileIsRefusedBeforeAllocating) {
    // A 141-byte PNG whose second IDAT chunk claims 1,291,845,692 bytes: stb_image grew its
    // buffer to the claim (realloc of 2 GiB, libFuzzer's malloc limit) before finding the
    // data missing.
    const fs::path path = regression("texture_png_idat_claims_2gib.png");
    const std::string bytes = read_bytes(path);
    ASSERT_LT(bytes.size(), 200u);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const motor::Error e = error_of([&] { motor::decode_image(data, bytes.size(), "c.png"); });
    EXPECT_TRUE(mentions(e, "claims 1291845692 bytes")) << e.what();
    EXPECT_TRUE(mentions(error_of([&] { motor::load_texture(path); }), "more than the file holds"));
}

TEST(FuzzTexture, DecodeImageAgreesWithReadImage) {
    // decode_image is read_image without the file: the same pixels from the same bytes.
    const fs::path path = fs::path(MOTOR_FUZZ_ASSETS_DIR) / "textures" / "checker.png";
    const std::string bytes = read_bytes(path);
    const motor::Image from_file = motor::read_image(path);
    const motor::Image from_memory = motor::decode_image(
        reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "checker.png");
    ASSERT_EQ(from_memory.width, from_file.width);
    ASSERT_EQ(from_memory.height, from_file.height);
    EXPECT_TRUE(from_memory.pixels == from_file.pixels);
    // Empty and truncated data are refused, not read out of bounds.
    EXPECT_TRUE(mentions(error_of([] { motor::decode_image(nullptr, 0, "empty.png"); }), "not a PNG"));
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    EXPECT_TRUE(mentions(error_of([&] { motor::decode_image(data, 40, "cut.png"); }), "cut.png"));
}

// ---- the PNG corpus through the texture loader and a render (make memcheck) -------------

// Every PNG of the seeds and the regressions, decoded (or refused), made a texture and drawn
// on the committed cube. Under valgrind (`make memcheck`) this is where a read of memory the
// decoder never wrote shows up: a palette PNG whose pixels index past PLTE read stb_image's
// unfilled palette, and its pixels steered the render's branches (issue 16, item 1). Without
// valgrind it checks that the same bytes always give the same image.
TEST(FuzzTexture, CorpusDecodesTheSameAndRendersWithinTheImage) {
    std::vector<fs::path> pngs;
    for (const fs::path& folder : {fs::path(MOTOR_FUZZ_CORPUS_DIR) / "fuzz_texture", fs::path(MOTOR_FUZZ_REGRESSIONS_DIR)})
        for (const auto& entry : fs::directory_iterator(folder))
            if (entry.path().extension() == ".png") pngs.push_back(entry.path());
    std::sort(pngs.begin(), pngs.end());
    ASSERT_GE(pngs.size(), 12u);
    motor::Scene scene = motor::load_scene(fs::path(MOTOR_FUZZ_ASSETS_DIR) / "scenes" / "cube.json",
                                           {MOTOR_FUZZ_ASSETS_DIR, ""});
    scene.width = scene.height = 24;
    int decoded = 0;
    for (const fs::path& path : pngs) {
        SCOPED_TRACE(path.filename().string());
        motor::Image first, again;
        try {
            first = motor::read_image(path);
            again = motor::read_image(path);
        } catch (const motor::Error&) {
            continue;  // refused: what bad data gets
        }
        ++decoded;
        EXPECT_TRUE(first.pixels == again.pixels);
        const auto texture = std::make_shared<const motor::Texture>(motor::texture_from_image(first));
        for (motor::SceneMaterial& m : scene.materials) m.texture = texture;
        motor::Framebuffer frame(scene.width, scene.height);
        motor::render(scene, 0, motor::render_options(scene), frame);
        long long lit = 0;
        for (const glm::vec3& c : frame.color) lit += c.r > 0.0f || c.g > 0.0f || c.b > 0.0f;
        EXPECT_GT(lit, 0);
    }
    EXPECT_GE(decoded, 6);
}

}  // namespace
