// Hostile input, round 2 (issue 16): about 480 inputs a user could give, of which these were
// handled badly. Each test failed before its fix (item numbers are the issue's). The huge
// triangles of item 7 are in tests/stress/huge_triangles_test.cpp.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/obj.hpp"
#include "motor/output.hpp"
#include "motor/scene.hpp"
#include "motor/texture.hpp"
#include "error_of.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using motor::test::run_program;

namespace {

using hostile::error_of;

void write_file(const fs::path& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int count_lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

void expect_one_line_error(const motor::test::ProgramRun& run, const std::string& program, const std::string& says) {
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(count_lines(run.err), 1) << run.err;
    EXPECT_EQ(run.err.rfind(program + ": error: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(says), std::string::npos) << run.err;
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

// ---- PNG bytes made here, chunk by chunk ----------------------------------------------

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t c = 0xffffffffu;
    for (const unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::string be32(std::uint32_t v) {
    return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
    return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// zlib "stored" blocks (no compression): the IDAT of raw rows, each with filter byte 0.
std::string zlib_stored(const std::string& raw) {
    std::string out = "\x78\x01";
    std::size_t at = 0;
    do {
        const std::size_t n = std::min<std::size_t>(65535, raw.size() - at);
        const bool last = at + n == raw.size();
        out += static_cast<char>(last ? 1 : 0);
        out += static_cast<char>(n & 0xff), out += static_cast<char>(n >> 8);
        out += static_cast<char>(~n & 0xff), out += static_cast<char>((~n >> 8) & 0xff);
        out += raw.substr(at, n);
        at += n;
    } while (at < raw.size());
    std::uint32_t a = 1, b = 0;
    for (const unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
    return out + be32(b << 16 | a);
}

struct Png {
    std::uint32_t width = 4, height = 4;
    int bit_depth = 8, colour_type = 2;
    std::string palette;      // PLTE data, for colour type 3
    std::string row;          // one row's bytes, repeated
    bool iend = true;
    std::string bytes() const {
        std::string ihdr = be32(width) + be32(height);
        ihdr += static_cast<char>(bit_depth), ihdr += static_cast<char>(colour_type);
        ihdr += std::string(3, '\0');
        std::string raw;
        for (std::uint32_t y = 0; y < height && !row.empty(); ++y) raw += '\0' + row;
        std::string out = "\x89PNG\r\n\x1a\n" + chunk("IHDR", ihdr);
        if (!palette.empty()) out += chunk("PLTE", palette);
        out += chunk("IDAT", zlib_stored(raw));
        if (iend) out += chunk("IEND", "");
        return out;
    }
};

std::string rgb_png(std::uint32_t w, std::uint32_t h) {
    Png p;
    p.width = w, p.height = h, p.row = std::string(3 * w, '\x40');
    return p.bytes();
}

// ---- a run under a memory limit ------------------------------------------------------

/// Runs `load` in a child process whose address space may grow by `headroom` bytes only, and
/// returns the message of the motor::Error it threw (or what else happened).
std::string message_with_memory_limit(std::size_t headroom, const std::function<void()>& load) {
    int pipe_fds[2];
    if (::pipe(pipe_fds) != 0) return "pipe failed";
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(pipe_fds[0]);
        std::string said = "accepted";
        std::ifstream statm("/proc/self/statm");
        std::size_t pages = 0;
        statm >> pages;
        const rlimit limit{pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) + headroom, RLIM_INFINITY};
        ::setrlimit(RLIMIT_AS, &limit);
        try {
            load();
        } catch (const motor::Error& e) {
            said = e.what();
        } catch (const std::exception& e) {
            said = std::string("not a motor::Error: ") + e.what();
        }
        (void)!::write(pipe_fds[1], said.data(), said.size());
        ::_exit(0);
    }
    ::close(pipe_fds[1]);
    std::string said;
    char buffer[512];
    for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;) said.append(buffer, static_cast<std::size_t>(n));
    ::close(pipe_fds[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    return said;
}

bool sanitized() {
#if defined(__SANITIZE_ADDRESS__)
    return true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    return true;
#endif
#endif
    return false;
}

/// A small valid scene: one material (with `texture` when not empty), `meshes` entries of
/// `mesh`, one light.
std::string scene_text(const std::string& mesh, int meshes = 1, const std::string& texture = "") {
    std::string s = R"({"materials": [{"name": "m", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10)";
    if (!texture.empty()) s += R"(, "texture": ")" + texture + "\"";
    s += R"(}], "meshes": [)";
    for (int i = 0; i < meshes; ++i)
        s += std::string(i ? ", " : "") + R"({"path": ")" + mesh + R"(", "rotation": [25, -35, 0], "textured_faces": "all"})";
    return s + R"(], "lights": [{"name": "white", "position": [2, 2, 2]}], "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}]})";
}

}  // namespace

// ---- 1. uninitialised memory -----------------------------------------------------------

// Pixel indices past the end of PLTE made stb_image read its unfilled palette array: exit 0,
// valgrind errors, three runs, three images.
TEST(HostileRound2Png, PaletteIndexPastThePaletteIsRefused) {
    Png p;
    p.colour_type = 3;
    p.palette = std::string("\xff\x00\x00\x00\xff\x00", 6);  // two colours
    p.row = std::string("\x00\x01\x01\xc8", 4);                // index 200
    const std::string bytes = p.bytes();
    const std::string message = error_of([&] {
        motor::decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "past.png");
    });
    EXPECT_NE(message.find("past.png: corrupt image: a pixel names a colour past the 2 of its palette"),
              std::string::npos) << message;
    // The same palette used within its two colours is read, exactly.
    p.row = std::string("\x00\x01\x01\x00", 4);
    const std::string good = p.bytes();
    const motor::Image image =
        motor::decode_image(reinterpret_cast<const unsigned char*>(good.data()), good.size(), "good.png");
    ASSERT_EQ(image.width, 4);
    EXPECT_EQ(image.at(0, 0), (motor::Rgb8{255, 0, 0}));
    EXPECT_EQ(image.at(1, 3), (motor::Rgb8{0, 255, 0}));
}

// ---- 2. inputs overwritten -------------------------------------------------------------

TEST(HostileRound2Output, OutNamingAnInputOfTheSceneIsRefused) {
    const fs::path dir = motor::test::output_dir();
    fs::create_directories(dir / "textures");
    fs::copy_file(motor::test::asset("textures/checker.png"), dir / "textures" / "t.png");
    fs::copy_file(motor::test::asset("meshes/cube.obj"), dir / "cube.obj");
    write_file(dir / "s.json", scene_text("cube.obj", 1, "textures/t.png"));
    fs::create_symlink(dir / "s.json", dir / "scene_link.png");
    const std::string texture_before = read_file(dir / "textures" / "t.png");
    const std::string scene = "--scene " + quoted(dir / "s.json") + " --size 32x32 --out ";
    for (const fs::path& input : {dir / "textures" / "t.png", dir / "scene_link.png"}) {
        const auto run = run_program(MOTOR_CHAPTER_08, scene + quoted(input));
        expect_one_line_error(run, "chapter-08", "is an input of this run");
    }
    EXPECT_EQ(read_file(dir / "textures" / "t.png"), texture_before);
    EXPECT_TRUE(fs::is_symlink(dir / "scene_link.png"));
    // An output that is no input is written.
    EXPECT_EQ(run_program(MOTOR_CHAPTER_08, scene + quoted(dir / "view.png")).exit_code, 0);
}

TEST(HostileRound2Output, SubdivideRefusesToWriteOverItsInput) {
    const fs::path dir = motor::test::output_dir();
    fs::copy_file(motor::test::asset("meshes/cube.obj"), dir / "cube.obj");
    const std::string before = read_file(dir / "cube.obj");
    const auto run = run_program(MOTOR_SUBDIVIDE, "--in " + quoted(dir / "cube.obj") + " --out " + quoted(dir / "cube.obj"));
    expect_one_line_error(run, "subdivide", "is an input of this run");
    EXPECT_EQ(read_file(dir / "cube.obj"), before);
}

// A rename over a path that is not a regular file replaced it (as root, /dev/full became a
// regular file); a FIFO shows the same without root.
TEST(HostileRound2Output, OnlyRegularFilesAreWrittenOver) {
    const fs::path fifo = motor::test::output_dir() / "out.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(error_of([&] { motor::write_png(motor::Image(2, 2), fifo); }).find("not a regular file"), std::string::npos);
    EXPECT_NE(error_of([&] { motor::write_text_file("x", fifo); }).find("not a regular file"), std::string::npos);
    const auto run = run_program(MOTOR_SUBDIVIDE, "--in " + quoted(motor::test::asset("meshes/cube.obj")) +
                                                      " --levels 0 --out " + quoted(fifo));
    expect_one_line_error(run, "subdivide", "not a regular file");
    EXPECT_EQ(fs::status(fifo).type(), fs::file_type::fifo);
    EXPECT_NE(error_of([] { motor::write_text_file("x", "/dev/null"); }).find("not a regular file"), std::string::npos);
}

// ---- 3. outputs that are not what was asked --------------------------------------------

TEST(HostileRound2Output, OutMustBeAPngOrAnExistingFolder) {
    const fs::path dir = motor::test::output_dir();
    for (const char* name : {"x.jpg", "name", "x.png.txt"}) {
        const auto run = run_program(MOTOR_CHAPTER_08, "--size 16x16 --out " + quoted(dir / name));
        expect_one_line_error(run, "chapter-08", "expected a file name ending in .png");
        EXPECT_FALSE(fs::exists(dir / name)) << name;
    }
    const auto upper = run_program(MOTOR_CHAPTER_08, "--size 16x16 --out " + quoted(dir / "X.PNG"));
    EXPECT_EQ(upper.exit_code, 0) << upper.err;
    EXPECT_TRUE(fs::is_regular_file(dir / "X.PNG"));
    fs::create_directories(dir / "folder");
    EXPECT_EQ(run_program(MOTOR_CHAPTER_08, "--size 16x16 --out " + quoted(dir / "folder")).exit_code, 0);
    EXPECT_TRUE(fs::is_regular_file(dir / "folder" / "view.png"));
    EXPECT_TRUE(motor::has_png_extension("a.Png"));
    EXPECT_FALSE(motor::has_png_extension("png"));
}

// SIGTERM during a write left NAME.tmp behind. A child writes a large file over and over and
// is sent SIGTERM by a timer; nothing but the finished file may be left.
TEST(HostileRound2Output, SigtermLeavesNoTemporaryFile) {
    const fs::path dir = motor::test::output_dir() / "killed";
    fs::create_directories(dir);
    for (int round = 0; round < 3; ++round) {
        const pid_t child = ::fork();
        if (child == 0) {
            const std::string big(32 << 20, 'x');
            timer_t timer;
            sigevent event{};
            event.sigev_notify = SIGEV_SIGNAL;
            event.sigev_signo = SIGTERM;
            ::timer_create(CLOCK_MONOTONIC, &event, &timer);
            const itimerspec when{{0, 0}, {0, 30'000'000 + round * 7'000'000}};
            ::timer_settime(timer, 0, &when, nullptr);
            for (;;) motor::write_text_file(big, dir / "big.txt");
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << status;
        EXPECT_EQ(WTERMSIG(status), SIGTERM);
        for (const auto& entry : fs::directory_iterator(dir))
            EXPECT_EQ(entry.path().filename(), "big.txt") << "left behind: " << entry.path();
    }
}

// Two runs writing the same file shared one temporary name: one failed with "No such file
// or directory" when the other renamed it away.
TEST(HostileRound2Output, TwoWritersOfOneFileBothSucceed) {
    const fs::path target = motor::test::output_dir() / "shared.png";
    const motor::Image image(64, 64, {10, 20, 30});
    std::vector<pid_t> children;
    for (int k = 0; k < 2; ++k) {
        const pid_t child = ::fork();
        if (child == 0) {
            try {
                for (int i = 0; i < 100; ++i) motor::write_png(image, target);
            } catch (...) {
                ::_exit(1);
            }
            ::_exit(0);
        }
        children.push_back(child);
    }
    for (const pid_t child : children) {
        int status = 0;
        ::waitpid(child, &status, 0);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    }
    EXPECT_EQ(motor::read_image(target).pixels, image.pixels);
}

// ---- 4. bounded cost -------------------------------------------------------------------

// 1,000 materials naming one texture read it 1,000 times (784 MB, 7.6 s).
TEST(HostileRound2Scene, EachFileIsReadOncePerScene) {
    const fs::path dir = motor::test::output_dir();
    std::string s = R"({"materials": [)";
    for (int i = 0; i < 1000; ++i)
        s += std::string(i ? ", " : "") + R"({"name": "m)" + std::to_string(i) +
             R"(", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10, "texture": "textures/checker.png"})";
    s += R"(], "meshes": [{"path": "meshes/cube.obj"}], "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}]})";
    const motor::Scene scene = motor::parse_scene(s, "many.json", dir);
    ASSERT_EQ(scene.materials.size(), 1000u);
    for (const motor::SceneMaterial& m : scene.materials) EXPECT_EQ(m.texture.get(), scene.materials[0].texture.get());
    // An OBJ named by 50 entries is read once: its one warning is printed once.
    write_file(dir / "warned.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvw 1 0 0.5\nf 1 2 3\n");
    write_file(dir / "fifty.json", scene_text("warned.obj", 50));
    const auto run = run_program(MOTOR_CHAPTER_08, "--scene " + quoted(dir / "fifty.json") + " --size 16x16 --out " +
                                                       quoted(dir / "fifty.png"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(count_lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("warned.obj: warning: 1 statement Motor does not know skipped (first 'vw' on line 4)"),
              std::string::npos) << run.err;
}

// 100,000 lights were checked for duplicate names in quadratic time (17.5 s), and nothing
// bounded their number, nor that of materials and meshes.
TEST(HostileRound2Scene, CountsOfLightsMaterialsMeshesAreCapped) {
    const auto many = [](const std::string& key, std::size_t n, const std::string& item) {
        std::string s = R"({"materials": [{"name": "m", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10}],
                            "meshes": [{"path": "meshes/cube.obj"}], "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}], ")";
        s += key + "\": [";
        for (std::size_t i = 0; i < n; ++i) s += std::string(i ? ", " : "") + item + std::to_string(i) + "\"}";
        // Later keys win in this object: the list given replaces the one above.
        return s + "]}";
    };
    const std::string light = R"({"position": [1, 1, 1], "name": "l)";
    const std::string material = R"({"ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10, "name": "m)";
    // A scene with a key twice is refused, so each list is written on its own.
    const auto without = [](std::string s, const std::string& key) {
        const auto at = s.find("\"" + key + "\": [");
        const auto end = s.find("]", s.find("}]", at)) + 1;
        return s.erase(at, end - at + 1);
    };
    const std::string lights = many("lights", motor::max_scene_lights + 1, light);
    EXPECT_NE(error_of([&] { motor::parse_scene(lights, "l.json", MOTOR_TEST_ASSETS_DIR); })
                  .find("l.json: lights: 257 lights, more than the 256 a scene may have"),
              std::string::npos);
    // 100,000 lights (4 MB of JSON): nlohmann's parser callback looked through the whole list
    // at the end of every object, 17.5 s in all; read as SAX events now, about a second here.
    const std::string hundred_thousand = many("lights", 100000, light);
    EXPECT_NE(error_of([&] { motor::parse_scene(hundred_thousand, "h.json", MOTOR_TEST_ASSETS_DIR); })
                  .find("h.json: lights: 100000 lights, more than the 256"),
              std::string::npos);
    const std::string materials = without(many("materials", motor::max_scene_materials + 1, material), "materials");
    EXPECT_NE(error_of([&] { motor::parse_scene(materials, "m.json", MOTOR_TEST_ASSETS_DIR); })
                  .find("m.json: materials: 1025 materials, more than the 1024"),
              std::string::npos);
    std::string meshes = R"({"materials": [{"name": "m", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10}],
                             "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}], "meshes": [)";
    for (std::size_t i = 0; i <= motor::max_scene_meshes; ++i) meshes += std::string(i ? ", " : "") + R"({"path": "meshes/cube.obj"})";
    meshes += "]}";
    EXPECT_NE(error_of([&] { motor::parse_scene(meshes, "n.json", MOTOR_TEST_ASSETS_DIR); })
                  .find("n.json: meshes: 1025 meshes, more than the 1024"),
              std::string::npos);
    // At the cap, duplicate names are still found, naming both places.
    std::string twice = many("lights", motor::max_scene_lights, light);
    twice.replace(twice.rfind("\"l255\""), 6, "\"l0\"");
    EXPECT_NE(error_of([&] { motor::parse_scene(twice, "t.json", MOTOR_TEST_ASSETS_DIR); })
                  .find("lights[255].name: \"l0\" is already the name of lights[0]"),
              std::string::npos);
}

// ---- 5. out of memory ------------------------------------------------------------------

TEST(HostileRound2Memory, ExhaustionIsSaidAsSuchNamingTheFile) {
    if (sanitized()) GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit allows";
    const fs::path dir = motor::test::output_dir();
    write_file(dir / "big.png", rgb_png(2048, 2048));  // 12 MB of rows, ~58 MB to decode
    const std::string texture = message_with_memory_limit(24 << 20, [&] { motor::load_texture(dir / "big.png"); });
    EXPECT_NE(texture.find("big.png: not enough memory to load " + (dir / "big.png").string() + " ("), std::string::npos)
        << texture;
    std::string obj;
    for (int i = 0; i < 400000; ++i) obj += "v 0.125 0.25 0.5\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n";
    write_file(dir / "big.obj", obj);
    const std::string mesh = message_with_memory_limit(24 << 20, [&] { motor::load_obj(dir / "big.obj"); });
    EXPECT_NE(mesh.find("big.obj: not enough memory to load " + (dir / "big.obj").string() + " ("), std::string::npos)
        << mesh;
}

// ---- 6. real exporters' files ------------------------------------------------------------

TEST(HostileRound2Obj, ExportersQuirksAreReadWithOneWarningPerKind) {
    std::vector<std::string> warnings;
    // A zero normal nobody uses, one that two corners use, and a statement Motor does not know.
    const motor::Mesh mesh = motor::parse_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\nvn 0 0 0\nvw 1 -1 0.5\nfoo bar\n"
        "f 1//2 2//3 3//3\n", "quirks.obj", warnings);
    ASSERT_EQ(warnings.size(), 2u);
    EXPECT_EQ(warnings[0], "2 normals are (0, 0, 0) (first on line 4): the corners that use them get normals computed from the faces");
    EXPECT_EQ(warnings[1], "2 statements Motor does not know skipped (first 'vw' on line 7)");
    ASSERT_EQ(mesh.normals.size(), 1u);
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.triangles[0].corners[0].normal, 0);
    EXPECT_EQ(mesh.triangles[0].corners[1].normal, -1);
    // Normals named in a file that defines none (some exporters write v//vn regardless).
    const motor::Mesh bare = motor::parse_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//2 3//3\n", "bare.obj", warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "3 face corners name normals but the file defines none ('vn') (first on line 4): "
                           "normals are computed from the faces");
    EXPECT_EQ(bare.triangles[0].corners[2].normal, -1);
    // The specification's v x y z w and vt u: read, w ignored (said when it is not 1).
    const motor::Mesh forms = motor::parse_obj("v 0 0 0 1\nv 1 0 0 2\nv 0 1 0\nvt 0.5\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3\n",
                                               "forms.obj", warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_EQ(warnings[0], "1 vertices have a weight w other than 1 (first on line 2): ignored (w weighs rational curves, not polygons)");
    EXPECT_EQ(forms.positions[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(forms.uvs[0], glm::vec2(0.5f, 0.0f));
    // With "recompute_normals" a scene takes such a file too (one vn 0 0 0 refused it whole).
    const fs::path dir = motor::test::output_dir();
    write_file(dir / "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n");
    write_file(dir / "zero.json", R"({"materials": [{"name": "m", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10}],
        "meshes": [{"path": "zero.obj", "recompute_normals": true}], "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}]})");
    const motor::Scene scene = motor::load_scene(dir / "zero.json");
    EXPECT_EQ(scene.objects[0].mesh.normals.size(), 3u);  // one per position, computed
    // A face of 300 corners (tinyobjloader counts them in one byte: 44).
    std::string polygon, face = "f";
    for (int i = 0; i < 300; ++i) {
        polygon += "v " + std::to_string(std::cos(i * 0.0209439510239)) + " " + std::to_string(std::sin(i * 0.0209439510239)) + " 0\n";
        face.append(" ").append(std::to_string(i + 1));
    }
    EXPECT_EQ(motor::parse_obj(polygon + face + "\n", "big.obj", warnings).triangles.size(), 298u);
}

TEST(HostileRound2Obj, MalformedDataStaysAnError) {
    const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    EXPECT_NE(error_of([&] { motor::parse_obj(triangle + "f 1 2 9\n", "m.obj"); }).find("m.obj:4: vertex index 9 is out of range"),
              std::string::npos);
    EXPECT_NE(error_of([&] { motor::parse_obj(triangle + "vn 0 0 1\nf 1//2 2//1 3//1\n", "m.obj"); })
                  .find("m.obj:5: normal index 2 is out of range"),
              std::string::npos);
    EXPECT_NE(error_of([&] { motor::parse_obj(triangle + "f 1//1 2//1 3//1\nvn 0 0 1\n", "m.obj"); })
                  .find("m.obj:4: a face names normals before any 'vn' line"),
              std::string::npos);
    EXPECT_NE(error_of([&] { motor::parse_obj("v 0 0 x\n", "m.obj"); }).find("m.obj:1: coordinate 'x' is not a number"),
              std::string::npos);
    EXPECT_NE(error_of([&] { motor::parse_obj(triangle + "}\n", "m.obj"); }).find("'}' is not an OBJ statement"),
              std::string::npos);
}

// ---- 8. messages -----------------------------------------------------------------------

TEST(HostileRound2Messages, SceneMessagesSayWhatIsWrong) {
    const std::string head = R"({"materials": [{"name": "m", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10}],
        "meshes": [{"path": "meshes/cube.obj"}], "cameras": [)";
    const auto load = [&](const std::string& camera) { return motor::parse_scene(head + camera + "]}", "c.json", MOTOR_TEST_ASSETS_DIR); };
    // An eye 2e19 from its target said: missing key "up" (with up: "up is parallel").
    const motor::Scene far = load(R"({"eye": [0, 0, 2e19], "target": [0, 0, 0]})");
    EXPECT_TRUE(std::isfinite(far.cameras[0].world_to_camera[3][2]));
    load(R"({"eye": [0, 0, 2e19], "target": [0, 0, 0], "up": [0, 1, 0]})");
    EXPECT_NE(error_of([&] { load(R"({"eye": [0, 5, 0], "target": [0, 0, 0]})"); })
                  .find("c.json: cameras[0]: the direction of view is vertical, parallel to the default up"),
              std::string::npos);
    // A matrix scaled by 1e20 was "singular (determinant inf)".
    load(R"({"world_to_camera": [[1e20, 0, 0, 0], [0, 1e20, 0, 0], [0, 0, 1e20, -2]]})");
    // 1e400 in a multi-line scene had no line.
    EXPECT_NE(error_of([&] { motor::parse_scene("{\n\"materials\": [],\n\"x\": 1e400\n}", "n.json", "."); })
                  .find("n.json:3: not valid JSON: number overflow"),
              std::string::npos);
    // Names with a newline, an escape or NUL forged lines of output or cut the summary.
    for (const char* name : {R"(a\nb)", R"(a\u001b[2J)", R"(a\u0000b)"}) {
        const std::string s = std::string(R"({"materials": [{"name": ")") + name +
                              R"(", "ambient": 0.1, "diffuse": 0.7, "specular": 0.2, "shininess": 10}],
            "meshes": [{"path": "meshes/cube.obj"}], "cameras": [{"eye": [0, 0, 3], "target": [0, 0, 0]}]})";
        EXPECT_NE(error_of([&] { motor::parse_scene(s, "x.json", MOTOR_TEST_ASSETS_DIR); })
                      .find("x.json: materials[0].name: expected a name without control characters"),
                  std::string::npos) << name;
    }
}

TEST(HostileRound2Messages, ErrorsInNamedFilesNameTheSceneKey) {
    const fs::path dir = motor::test::output_dir();
    write_file(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
    write_file(dir / "bad.png", "\x89PNG\r\n\x1a\n");
    write_file(dir / "m.json", scene_text("bad.obj"));
    const std::string mesh = error_of([&] { motor::load_scene(dir / "m.json"); });
    EXPECT_NE(mesh.find("m.json: meshes[0].path: " + (dir / "bad.obj").string() + ":3: vertex index 3 is out of range"),
              std::string::npos) << mesh;
    write_file(dir / "t.json", scene_text("meshes/cube.obj", 1, "bad.png"));
    const std::string texture = error_of([&] { motor::load_scene(dir / "t.json"); });
    EXPECT_NE(texture.find("t.json: materials[0].texture: " + (dir / "bad.png").string() + ": corrupt image"),
              std::string::npos) << texture;
}

TEST(HostileRound2Messages, PngHeadersAndEndsAreNamed) {
    const auto message = [](const std::string& bytes) {
        return error_of([&] { motor::decode_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), "p.png"); });
    };
    Png no_end;
    no_end.row = std::string(12, '\x10');
    no_end.iend = false;
    EXPECT_NE(message(no_end.bytes()).find("p.png: corrupt image: the file ends before its IEND chunk"), std::string::npos);
    Png zero;
    zero.width = zero.height = 0;
    EXPECT_NE(message(zero.bytes()).find("its header says 0x0 pixels"), std::string::npos);
    Png depth;
    depth.bit_depth = 7, depth.row = std::string(12, '\x10');
    EXPECT_NE(message(depth.bytes()).find("bit depth 7 is not a PNG bit depth"), std::string::npos);
    Png huge;
    huge.width = huge.height = 65535, huge.row = "";
    EXPECT_NE(message(huge.bytes()).find("image of 65535x65535 pixels is larger than the limit"), std::string::npos);
}

TEST(HostileRound2Messages, SymlinkLoopsAndUnreadableFilesSayWhy) {
    const fs::path dir = motor::test::output_dir();
    fs::create_symlink(dir / "loop_b", dir / "loop_a");
    fs::create_symlink(dir / "loop_a", dir / "loop_b");
    // Removed however the test ends: a loop left in the build folder trips up the tools that
    // walk it (Doxygen's search for snippets).
    struct RemoveLoop {
        fs::path dir;
        ~RemoveLoop() {
            std::error_code ec;
            fs::remove(dir / "loop_a", ec);
            fs::remove(dir / "loop_b", ec);
        }
    } remove_loop{dir};
    const auto run = run_program(MOTOR_CHAPTER_08, "--scene " + quoted(dir / "loop_a"));
    expect_one_line_error(run, "chapter-08", "Too many levels of symbolic links");
    EXPECT_NE(error_of([&] { motor::load_scene(dir / "loop_a"); }).find("cannot be examined: Too many levels"), std::string::npos);
    EXPECT_NE(error_of([&] { motor::read_image(dir / "loop_a"); }).find("cannot be examined: Too many levels"), std::string::npos);
    EXPECT_NE(error_of([&] { motor::load_obj(dir / "loop_a"); }).find("cannot be examined: Too many levels"), std::string::npos);
    if (::geteuid() != 0) {  // root reads any file
        write_file(dir / "locked.json", "{}");
        fs::permissions(dir / "locked.json", fs::perms::none);
        EXPECT_NE(error_of([&] { motor::load_scene(dir / "locked.json"); }).find("cannot be read: Permission denied"),
                  std::string::npos);
    }
}

// ---- 9. --frames bounded ---------------------------------------------------------------

TEST(HostileRound2Program, FramesAreBounded) {
    const auto run = run_program(MOTOR_CHAPTER_08, "--size 64x64 --frames 100000");
    expect_one_line_error(run, "chapter-08", "expected a whole number from 1 to 1000");
    const auto most = run_program(MOTOR_CHAPTER_08, "--size 8x8 --frames 1000 --renderer plain");
    EXPECT_EQ(most.exit_code, 0) << most.err;
    EXPECT_NE(most.out.find("frames=1000 "), std::string::npos) << most.out;
}
