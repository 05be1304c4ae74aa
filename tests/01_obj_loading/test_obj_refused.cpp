// Chapter 01: every bad input is refused with one line naming the file and, where there is
// one, the line. tinyobjloader alone accepts most of these (see the chapter text).

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "motor/error.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace {

// Expects `load` to throw a motor::Error about `file` at `line` (0: about the whole file),
// on one line "file:line: message" whose message contains `words`.
void expect_refused(const std::function<void()>& load, const std::string& file, int line,
                    const std::string& words) {
    try {
        load();
        ADD_FAILURE() << file << " was accepted; expected an error containing '" << words << "'";
    } catch (const motor::Error& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.file(), file) << what;
        EXPECT_EQ(e.line(), line) << what;
        const std::string prefix = line > 0 ? file + ":" + std::to_string(line) + ": " : file + ": ";
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << "'" << what << "' does not start with '" << prefix << "'";
        EXPECT_NE(what.find(words), std::string::npos) << "'" << what << "' lacks '" << words << "'";
        EXPECT_EQ(what.find('\n'), std::string::npos) << "more than one line: " << what;
    }
}

// A file of assets/meshes/bad/, refused at `line` (counted by hand in the file).
void expect_bad_file(const std::string& file, int line, const std::string& words) {
    const std::string path = motor::test::asset("meshes/bad/" + file).string();
    expect_refused([&] { motor::load_obj(path); }, path, line, words);
}

// Text in memory, refused at `line`.
void expect_bad_text(const std::string& text, int line, const std::string& words) {
    SCOPED_TRACE(text);
    expect_refused([&] { motor::parse_obj(text, "memory.obj"); }, "memory.obj", line, words);
}

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // lines 1-3

TEST(ObjRefused, IndexBeyondTheVertices) {
    motor::test::points(1);
    expect_bad_file("missing_index.obj", 5, "vertex index 9 is out of range: 3 vertices are defined");
}

TEST(ObjRefused, IndexZero) {
    motor::test::points(1);
    expect_bad_file("zero_index.obj", 5, "index 0 is invalid");
}

TEST(ObjRefused, NaNCoordinate) {
    motor::test::points(1);
    expect_bad_file("nan_vertex.obj", 2, "coordinate 'nan' is not a finite number");
}

TEST(ObjRefused, InfiniteCoordinate) {
    motor::test::points(1);
    expect_bad_file("inf_vertex.obj", 2, "coordinate '1e999' is not a finite number");
}

TEST(ObjRefused, MalformedNumber) {
    motor::test::points(1);
    expect_bad_file("malformed_number.obj", 2, "coordinate 'abc' is not a number");
}

TEST(ObjRefused, VertexWithTwoCoordinates) {
    motor::test::points(1);
    expect_bad_file("short_vertex.obj", 2, "'v' needs 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b), found 2");
}

TEST(ObjRefused, FaceWithTwoCorners) {
    motor::test::points(1);
    expect_bad_file("short_face.obj", 5, "a face needs at least 3 corners, found 2");
}

TEST(ObjRefused, UvIndexOutOfRange) {
    motor::test::points(1);
    expect_bad_file("uv_out_of_range.obj", 8, "texture coordinate index 7 is out of range: 3 texture coordinates");
}

TEST(ObjRefused, OnlyTheLastNormalIndexOutOfRange) {
    motor::test::points(1);
    expect_bad_file("normal_out_of_range.obj", 9, "normal index 4 is out of range: 3 normals");
}

TEST(ObjRefused, EmptyFileHasNoTriangles) {
    motor::test::points(1);
    expect_bad_file("empty.obj", 0, "no triangles");
}

TEST(ObjRefused, BinaryGarbage) {
    motor::test::points(2);
    // The line of the first byte no text file holds (NUL, or a control byte other than tab,
    // CR and LF), counting "\n", "\r\n" and a lone "\r" as line ends: counted here directly.
    const std::filesystem::path path = motor::test::asset("meshes/bad/garbage.bin");
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), 2048u) << "the test asset garbage.bin has " << bytes.size() << " bytes, expected 2048";
    int line = 1;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const auto c = static_cast<unsigned char>(bytes[i]);
        if (c == '\n' || (c == '\r' && (i + 1 == bytes.size() || bytes[i + 1] != '\n'))) ++line;
        else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) break;
    }
    expect_refused([&] { motor::load_obj(path); }, path.string(), line, "binary data, not an OBJ text file");
}

TEST(ObjRefused, NulByteInTheMiddleOfText) {
    motor::test::points(1);
    expect_bad_text(triangle + std::string("f 1 2\0 3\n", 9), 4, "a NUL byte: binary data");
    expect_bad_text("v 0 0 0\r\n\x1b[31m\n", 2, "control byte 0x1B: binary data");
}

TEST(ObjRefused, MissingFile) {
    motor::test::points(1);
    const std::string path = motor::test::asset("meshes/no_such_mesh.obj").string();
    expect_refused([&] { motor::load_obj(path); }, path, 0, "no such file");
}

TEST(ObjRefused, Directory) {
    motor::test::points(1);
    const std::string path = motor::test::asset("meshes").string();
    expect_refused([&] { motor::load_obj(path); }, path, 0, "is a directory");
}

TEST(ObjRefused, FifoIsRefusedWithoutBlocking) {
    motor::test::points(1);
    // Opening a FIFO for reading waits for a writer: the loader must refuse it unopened.
    const std::string path = (motor::test::output_dir() / "pipe.obj").string();
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << "the test could not make the FIFO " << path;
    expect_refused([&] { motor::load_obj(path); }, path, 0, "is not a regular file");
}

TEST(ObjRefused, UnreadableFile) {
    motor::test::points(1);
    // A regular file that opens but whose read fails (EIO): what a failing disk looks like.
    // (Permission bits cannot show this here: the tests may run as root.)
    const std::string path = "/proc/self/mem";
    ASSERT_TRUE(std::filesystem::is_regular_file(path)) << "the test needs " << path << " to be a regular file";
    expect_refused([&] { motor::load_obj(path); }, path, 0, "cannot be read");
}

TEST(ObjRefused, NumbersTinyobjloaderWouldMisread) {
    motor::test::points(3);
    expect_bad_text("v 1 2 3\nv 1.0abc 0 0\n", 2, "coordinate '1.0abc' is not a number");
    expect_bad_text("v 0x10 0 0\n", 1, "coordinate '0x10' is not a number");
    expect_bad_text("v 0 -inf 0\n", 1, "coordinate '-inf' is not a finite number");
    expect_bad_text("v 0 0 Infinity\n", 1, "coordinate 'Infinity' is not a finite number");
    expect_bad_text("v 1e39 0 0\n", 1, "coordinate '1e39' is too large for a float");
    expect_bad_text("v +-1 0 0\n", 1, "coordinate '+-1' is not a number");
    // `v x y z w`, `vt u` and `vn 0 0 0` are accepted (test_obj_forms.cpp): the first two are
    // the specification's forms, the third what exporters write for a normal they lack.
    expect_bad_text("v 1 2 3 4 5\n", 1, "found 5");
    expect_bad_text("v 1 2 3 4 5 6 7\n", 1, "found 7");
    expect_bad_text("vt\n", 1, "'vt' needs 1 to 3 numbers (u [v [w]]), found 0");
    expect_bad_text("vt 0 0 0 0\n", 1, "found 4");
    expect_bad_text("vn 0 1\n", 1, "'vn' needs 3 numbers (x y z), found 2");
    expect_bad_text("v\n", 1, "found 0");
}

TEST(ObjRefused, CornersTinyobjloaderWouldMisread) {
    motor::test::points(3);
    expect_bad_text(triangle + "f 1/1/1/1 2 3\n", 4, "corner '1/1/1/1' has more than three indices");
    expect_bad_text(triangle + "f 1/ 2/ 3/\n", 4, "corner '1/' is malformed");
    expect_bad_text(triangle + "f /1 2 3\n", 4, "corner '/1' is malformed");
    expect_bad_text(triangle + "f 1 2 x\n", 4, "corner 'x': 'x' is not an index");
    expect_bad_text(triangle + "f +1 2 3\n", 4, "'+1' is not an index");
    expect_bad_text(triangle + "f 1 2 3.0\n", 4, "'3.0' is not an index");
    expect_bad_text(triangle + "vt 0 0\nf 1/1 2 3\n", 5, "corner '2' is not of the same form as the first corner '1/1'");
    expect_bad_text(triangle + "f 1 2 -4\n", 4, "vertex index -4 is out of range: 3 vertices are defined");
    expect_bad_text(triangle + "f 1 2 99999999999\n", 4, "vertex index 99999999999 is out of range");
    expect_bad_text(triangle + "f 1/1 2/1 3/1\n", 4, "texture coordinate index 1 is out of range: no texture coordinates");
    // Indices name elements defined on earlier lines (tinyobjloader would take this one).
    expect_bad_text("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n", 3, "vertex index 3 is out of range: 2 vertices are defined");
    expect_bad_text(triangle + "l 1 0\n", 4, "index 0 is invalid");
    expect_bad_text(triangle + "l 1\n", 4, "a line ('l') needs at least 2 corners, found 1");
}

TEST(ObjRefused, StatementsThatAreNotObj) {
    motor::test::points(2);
    expect_bad_text(triangle + "f 1 2 3 # the first face\n", 4, "a comment must be on a line of its own");
    // A statement Motor does not know (`hello world`, `usemtlred`) is skipped with a warning
    // (test_obj_forms.cpp); a first word that is no keyword at all means this is not OBJ.
    expect_bad_text(triangle + "{\"meshes\": []}\n", 4, "'{\"meshes\":' is not an OBJ statement");
    expect_bad_text(triangle + "<html>\n", 4, "'<html>' is not an OBJ statement");
    expect_bad_text(triangle + "3 4 5\n", 4, "'3' is not an OBJ statement");
    expect_bad_text(triangle + "usemtl\nf 1 2 3\n", 4, "'usemtl' needs one material name");
    expect_bad_text(triangle + "usemtl a b\n", 4, "'usemtl' needs one material name");
    expect_bad_text(triangle + "s\n", 4, "'s' needs one smoothing group");
    expect_bad_text(triangle + "mtllib\n", 4, "'mtllib' needs a file name");
    expect_bad_text(triangle, 0, "no triangles: the file has 3 vertices and no faces");
    expect_bad_text(triangle + "l 1 2\np 3\n", 0, "no triangles");
    expect_bad_text("", 0, "no triangles");
}

TEST(ObjRefused, LineNumbersCountEveryLineEnding) {
    motor::test::points(2);
    // CRLF, a lone CR (old Mac files) and LF each end one line.
    expect_bad_text("v 0 0 0\r\nv 1 0 0\rv 0 1 0\n\nf 1 2 4\n", 5, "vertex index 4 is out of range");
    expect_bad_text("v 0 0 0\r\rv 1 0 0\r\nv nan 1 0\r\n", 4, "coordinate 'nan'");
    expect_bad_text("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", 4, "vertex index 4");
}

// tinyobjloader's one-byte count is corrected (test_obj_forms.cpp); the cap that is left
// bounds the ear clipping.
TEST(ObjRefused, PolygonAboveTheCornerCap) {
    motor::test::points(1);
    std::string text, face = "f";
    for (int i = 0; i <= motor::max_obj_face_corners; ++i) {
        text += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 0\n";
        face.append(" ").append(std::to_string(i + 1));  // not " " + ...: a false -Wrestrict in GCC 12
    }
    const int line = motor::max_obj_face_corners + 2;
    expect_bad_text(text + face + "\n", line, "found " + std::to_string(motor::max_obj_face_corners + 1));
}

}  // namespace
