#include "motor/obj.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <istream>
#include <sstream>
#include <streambuf>
#include <string_view>
#include <system_error>
#include <vector>

#include <glm/vec3.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {

namespace fs = std::filesystem;

// The three kinds of element a face corner points at, in the order of "v/vt/vn".
enum Kind { kind_position = 0, kind_uv = 1, kind_normal = 2 };

const char* const kind_singular[3] = {"vertex", "texture coordinate", "normal"};
const char* const kind_plural[3] = {"vertices", "texture coordinates", "normals"};

// "3 vertices", "1 normal", "no texture coordinates".
std::string how_many(int n, Kind kind) {
    if (n == 0) return std::string("no ") + kind_plural[kind];
    return std::to_string(n) + " " + (n == 1 ? kind_singular[kind] : kind_plural[kind]);
}

// The next line of `text` from `pos`, without its line ending. A line ends at "\n", "\r\n"
// or a lone "\r": the rule of tinyobjloader's safeGetline, so both count lines alike.
std::string_view next_line(std::string_view text, std::size_t& pos) {
    const std::size_t start = pos;
    while (pos < text.size() && text[pos] != '\n' && text[pos] != '\r') ++pos;
    const std::string_view line = text.substr(start, pos - start);
    if (pos < text.size()) {
        if (text[pos] == '\r' && pos + 1 < text.size() && text[pos + 1] == '\n') ++pos;
        ++pos;
    }
    return line;
}

// [binary]
// Refuses binary data before any line is read: for an image or an archive handed over by
// mistake, "not a text file" is the useful message, not "line 3: unknown keyword". A text
// file holds no NUL and no control byte other than tab and the line endings. Bytes >= 0x80
// are allowed (UTF-8 names and comments); in a number they are refused by the number check.
void refuse_binary(std::string_view text, const std::string& name) {
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n' || (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) {
            ++line;
        } else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
            char what[32];
            std::snprintf(what, sizeof what, c == 0 ? "a NUL byte" : "control byte 0x%02X", c);
            throw Error(name, line, std::string(what) + ": binary data, not an OBJ text file");
        }
    }
}
// [binary]

// Splits a line into words at spaces and tabs, the only separators tinyobjloader knows.
void split_words(std::string_view line, std::vector<std::string_view>& words) {
    words.clear();
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
}

// Appended piece by piece: "'" + std::string(word) + "'" sets off a false -Wrestrict in GCC 12.
std::string quoted(std::string_view word) {
    std::string text;
    text.reserve(word.size() + 2);
    text.append(1, '\'').append(word).append(1, '\'');
    return text;
}

// Statements of the OBJ format that chapter 01 has no use for (smoothing groups, material
// libraries, free-form curves and surfaces). They are accepted and skipped, as tinyobjloader
// skips them; any other keyword is refused, so a text file that is not OBJ at all is caught.
bool is_ignored_keyword(std::string_view word) {
    static constexpr std::string_view ignored[] = {
        "s",     "mtllib", "vp",       "cstype",   "deg",       "bmat",      "step",
        "curv",  "curv2",  "surf",     "parm",     "trim",      "hole",      "scrv",
        "sp",    "end",    "con",      "mg",       "bevel",     "c_interp",  "d_interp",
        "lod",   "usemap", "maplib",   "shadow_obj", "trace_obj", "ctech",   "stech"};
    for (std::string_view keyword : ignored)
        if (word == keyword) return true;
    return false;
}

// One face as the validation pass saw it. tinyobjloader delivers the numbers; this is what
// it does not keep (the line, and the usemtl name when there is no .mtl file).
struct FaceRecord {
    int line = 0;     // 1-based line of the `f` statement
    int corners = 0;  // corners before triangulation
    int group = 0;    // index into Checked::groups
};

// What the validation pass knows once it has accepted a whole file.
struct Checked {
    std::array<int, 3> counts{};   // `v`, `vt`, `vn` lines
    std::array<std::vector<int>, 3> lines;  // the line of each `v`, `vt`, `vn`, for messages
    std::vector<FaceRecord> faces;  // every `f`, in file order
    std::vector<Group> groups;      // the runs of faces, in file order
};

// The validation pass: reads every line, refuses the first bad one with its line number,
// and records the groups. Not a second parser of the data: it decides yes or no, and
// tinyobjloader then reads the numbers.
class Validator {
public:
    explicit Validator(const std::string& name) : name_(name) {}

    // Checks one line (1-based number `line`).
    void check_line(int line, std::string_view text);

    // Everything learned, once the last line is checked.
    Checked finish() { return std::move(checked_); }

private:
    [[noreturn]] void fail(const std::string& message) const { throw Error(name_, line_, message); }

    double coordinate(std::string_view word) const;
    void element(Kind kind);
    void corners(std::size_t at_least, const char* what);
    int resolve(std::string_view index, std::string_view corner, Kind kind) const;
    unsigned corner_form(std::string_view corner) const;
    void face();
    void start_group();
    void use_material();

    const std::string& name_;
    int line_ = 0;
    std::vector<std::string_view> words_;
    Checked checked_;
    std::string group_name_;  // the last `g`/`o` name
    std::string material_;    // the last `usemtl` name
    bool new_run_ = true;     // a `g`, `o` or new `usemtl` came since the last face
};

void Validator::check_line(int line, std::string_view text) {
    line_ = line;
    split_words(text, words_);
    if (words_.empty() || words_[0][0] == '#') return;  // blank line or comment
    for (std::size_t i = 1; i < words_.size(); ++i)
        if (words_[i][0] == '#')
            fail("'#' after a statement: a comment must be on a line of its own");
    // The OBJ format lets a '\' at the end of a line continue it on the next one;
    // tinyobjloader does not, and would read the '\' as a number or an index.
    if (words_.back().back() == '\\')
        fail("a line ending in '\\' (continued on the next line) is not supported: join the two lines");
    const std::string_view keyword = words_[0];
    if (keyword == "v") element(kind_position);
    else if (keyword == "vt") element(kind_uv);
    else if (keyword == "vn") element(kind_normal);
    else if (keyword == "f") face();
    else if (keyword == "l") corners(2, "a line ('l')");
    else if (keyword == "p") corners(1, "a point ('p')");
    else if (keyword == "g" || keyword == "o") start_group();
    else if (keyword == "usemtl") use_material();
    else if (keyword == "s" && words_.size() != 2) fail("'s' needs one smoothing group (a number or 'off')");
    else if (keyword == "mtllib" && words_.size() < 2) fail("'mtllib' needs a file name");
    else if (!is_ignored_keyword(keyword)) fail("unknown keyword " + quoted(keyword));
}

// [coordinate]
// One number of a `v`, `vt` or `vn` line. std::from_chars rather than strtod: it reads no
// locale and no hex, and tells where it stopped, so "1.0abc" is refused instead of read as
// 1.0. The value must be finite as a float, because a float is what tinyobjloader stores.
double Validator::coordinate(std::string_view word) const {
    std::string_view digits = word;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '+' && digits[1] != '-')
        digits.remove_prefix(1);  // from_chars takes no '+', OBJ writers sometimes do
    double value = 0;
    const char* const last = digits.data() + digits.size();
    const auto [stop, status] = std::from_chars(digits.data(), last, value);
    if (status == std::errc::invalid_argument || stop != last)
        fail("coordinate " + quoted(word) + " is not a number");
    if (status == std::errc::result_out_of_range)  // from_chars left `value` alone:
        value = std::strtod(std::string(digits).c_str(), nullptr);  // ±inf, or a tiny number
    if (!std::isfinite(value)) fail("coordinate " + quoted(word) + " is not a finite number");
    if (std::abs(value) > std::numeric_limits<float>::max())
        fail("coordinate " + quoted(word) + " is too large for a float");
    return static_cast<double>(static_cast<float>(value));
}
// [coordinate]

// A `v`, `vt` or `vn` line: the right count of finite numbers.
void Validator::element(Kind kind) {
    std::array<double, 3> xyz{};
    for (std::size_t i = 1; i < words_.size(); ++i) {
        const double value = coordinate(words_[i]);
        if (i <= 3) xyz[i - 1] = value;
    }
    const std::size_t n = words_.size() - 1;
    const std::string found = ", found " + std::to_string(n);
    if (kind == kind_position && n != 3 && n != 6)
        fail("'v' needs 3 numbers (x y z) or 6 (x y z r g b)" + found);
    if (kind == kind_uv && n != 2 && n != 3) fail("'vt' needs 2 numbers (u v) or 3 (u v w)" + found);
    if (kind == kind_normal && n != 3) fail("'vn' needs 3 numbers (x y z)" + found);
    if (kind == kind_normal && xyz[0] * xyz[0] + xyz[1] * xyz[1] + xyz[2] * xyz[2] == 0.0)
        fail("normal (0, 0, 0) has no direction");
    ++checked_.counts[kind];
    checked_.lines[kind].push_back(line_);
}

// [resolve]
// One index of a corner: 1 is the first element, -1 the last one defined so far. An index
// must name an element defined on an earlier line (0 never does). tinyobjloader checks none
// of this: it passes an out-of-range index on with a warning, and reads out of bounds.
int Validator::resolve(std::string_view index, std::string_view corner, Kind kind) const {
    // BEGIN SOLUTION chapter-01
    int value = 0;
    const char* const last = index.data() + index.size();
    const auto [stop, status] = std::from_chars(index.data(), last, value);
    if (status == std::errc::invalid_argument || stop != last)
        fail("corner " + quoted(corner) + ": " + quoted(index) + " is not an index");
    const int defined = checked_.counts[kind];
    const std::string range = std::string(kind_singular[kind]) + " index " + std::string(index) +
                              " is out of range: " + how_many(defined, kind) +
                              (defined == 1 ? " is" : " are") + " defined before this line";
    if (status == std::errc::result_out_of_range) fail(range);
    if (value == 0) fail("corner " + quoted(corner) + ": index 0 is invalid (OBJ counts from 1, or back from -1)");
    const long long resolved = value > 0 ? value - 1LL : defined + static_cast<long long>(value);
    if (resolved < 0 || resolved >= defined) fail(range);
    return static_cast<int>(resolved);
    // END SOLUTION
}
// [resolve]

// Checks a corner "v", "v/vt", "v//vn" or "v/vt/vn" and returns its form: bit 0 set when it
// has a vt, bit 1 when it has a vn.
unsigned Validator::corner_form(std::string_view corner) const {
    std::array<std::string_view, 3> part{};
    std::size_t parts = 0, start = 0;
    for (;;) {
        const std::size_t slash = corner.find('/', start);
        if (parts == 3) fail("corner " + quoted(corner) + " has more than three indices");
        part[parts++] = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    // "1/" and "1/2/" name a slot and leave it empty; only the vt of "v//vn" may be empty.
    if (part[0].empty() || (parts == 2 && part[1].empty()) || (parts == 3 && part[2].empty()))
        fail("corner " + quoted(corner) + " is malformed (the forms are v, v/vt, v//vn, v/vt/vn)");
    resolve(part[0], corner, kind_position);
    if (!part[1].empty()) resolve(part[1], corner, kind_uv);
    if (!part[2].empty()) resolve(part[2], corner, kind_normal);
    return (part[1].empty() ? 0u : 1u) | (part[2].empty() ? 0u : 2u);
}

// The corners of an `f`, `l` or `p` statement: at least `at_least`, all of one form.
void Validator::corners(std::size_t at_least, const char* what) {
    const std::size_t n = words_.size() - 1;
    if (n < at_least)
        fail(std::string(what) + " needs at least " + std::to_string(at_least) + " corners, found " +
             std::to_string(n));
    const unsigned form = corner_form(words_[1]);
    for (std::size_t i = 2; i < words_.size(); ++i)
        if (corner_form(words_[i]) != form)
            fail("corner " + quoted(words_[i]) + " is not of the same form as the first corner " +
                 quoted(words_[1]));
}

// An `f` line: checked corners, then recorded with the group it belongs to.
void Validator::face() {
    corners(3, "a face");
    const int n = static_cast<int>(words_.size() - 1);
    if (n > max_obj_face_corners)
        fail("a face has at most " + std::to_string(max_obj_face_corners) +
             " corners here (tinyobjloader counts them in one byte), found " + std::to_string(n));
    if (new_run_) {
        checked_.groups.push_back({group_name_, material_});
        new_run_ = false;
    }
    checked_.faces.push_back({line_, n, static_cast<int>(checked_.groups.size()) - 1});
}

// `g name...` or `o name...`: the faces after it form a new group. A `g` with several names
// gets them joined with spaces, as tinyobjloader joins them.
void Validator::start_group() {
    group_name_.clear();
    for (std::size_t i = 1; i < words_.size(); ++i) {
        if (i > 1) group_name_ += ' ';
        group_name_ += words_[i];
    }
    new_run_ = true;
}

// `usemtl name`: a different material starts a new group; the same one again does not.
void Validator::use_material() {
    if (words_.size() != 2) fail("'usemtl' needs one material name");
    if (words_[1] == material_) return;
    material_ = std::string(words_[1]);
    new_run_ = true;
}

// The validation pass over the whole text.
Checked validate(std::string_view text, const std::string& name) {
    refuse_binary(text, name);
    Validator validator(name);
    std::size_t pos = 0;
    for (int line = 1; pos < text.size(); ++line) validator.check_line(line, next_line(text, pos));
    Checked checked = validator.finish();
    if (checked.faces.empty())
        throw Error(name, "no triangles: the file has " + how_many(checked.counts[kind_position], kind_position) +
                              " and no faces ('f' lines)");
    return checked;
}

// [tinyobj]
// tinyobjloader reads the accepted text. Two of its options are turned off on purpose:
// triangulation (it splits a quad along its shorter diagonal and clips larger polygons as
// ears; Motor fans every polygon, below) and the .mtl reader (chapter 01 keeps the usemtl
// names only). Its warnings are dropped: after the validation pass the only ones left are
// harmless ("material not found", expected without a .mtl file; "empty group name").
struct TinyObj {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
};

// An input stream's buffer over text already in memory: tinyobjloader reads the file's bytes
// where they are, instead of from a copy (for the 1.1M-triangle bunny, 44 MB less at the peak).
class TextBuffer : public std::streambuf {
public:
    explicit TextBuffer(std::string_view text) {
        // The get area is only read, never written: the const_cast does not lead to a write.
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

TinyObj run_tinyobjloader(std::string_view text, const std::string& name) {
    TinyObj obj;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    TextBuffer buffer(text);
    std::istream stream(&buffer);
    if (!tinyobj::LoadObj(&obj.attrib, &obj.shapes, &materials, &warning, &error, &stream,
                          /*readMatFn=*/nullptr, /*triangulate=*/false,
                          /*default_vcols_fallback=*/false))
        throw Error(name, "tinyobjloader refused a file the validation pass accepted: " +
                              error.substr(0, error.find('\n')));
    return obj;
}
// [tinyobj]

// Raised when tinyobjloader's data does not match what the validation pass counted: the
// two disagree about the file, so neither can be trusted with it.
[[noreturn]] void disagree(const std::string& name, int line, const std::string& what) {
    throw Error(name, line, "tinyobjloader and the validation pass disagree: " + what);
}

// One corner from tinyobjloader's 0-based indices (-1 where absent), checked once more
// against the arrays so that no later stage can read out of bounds.
Corner to_corner(const tinyobj::index_t& index, const Mesh& mesh, const std::string& name, int line) {
    const Corner c{index.vertex_index, index.normal_index, index.texcoord_index};
    const auto inside = [](int i, std::size_t size, bool optional) {
        return (optional && i == -1) || (i >= 0 && static_cast<std::size_t>(i) < size);
    };
    if (!inside(c.position, mesh.positions.size(), false) || !inside(c.normal, mesh.normals.size(), true) ||
        !inside(c.uv, mesh.uvs.size(), true))
        disagree(name, line, "a corner index is out of range");
    return c;
}

// tinyobjloader has its own number parser, which computes mantissa · 5^e · 2^e: an exponent
// too large for that ("0e9999", exactly 0) gives it NaN or infinity where the validation
// pass read a finite number. Such a value never reaches the mesh.
void refuse_unread(float value, Kind kind, std::size_t element, const Checked& checked,
                   const std::string& name) {
    if (std::isfinite(value)) return;
    throw Error(name, checked.lines[kind][element],
                std::string("tinyobjloader reads a number of this line as ") +
                    (std::isnan(value) ? "NaN" : "infinite") +
                    " (its parser overflows on a large exponent); write the number without it");
}

// The numbers tinyobjloader read, as Motor's arrays. Normals are made unit length (OBJ does
// not require it; Mesh promises it); the validation pass refused the zero normal.
void copy_arrays(const tinyobj::attrib_t& attrib, const Checked& checked, Mesh& mesh, const std::string& name) {
    if (attrib.vertices.size() != 3 * static_cast<std::size_t>(checked.counts[kind_position]) ||
        attrib.texcoords.size() != 2 * static_cast<std::size_t>(checked.counts[kind_uv]) ||
        attrib.normals.size() != 3 * static_cast<std::size_t>(checked.counts[kind_normal]))
        disagree(name, 0, "they count different numbers of v, vt or vn lines");
    mesh.positions.reserve(attrib.vertices.size() / 3);
    mesh.uvs.reserve(attrib.texcoords.size() / 2);
    mesh.normals.reserve(attrib.normals.size() / 3);
    const std::vector<float>& v = attrib.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) refuse_unread(v[i], kind_position, i / 3, checked, name);
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) mesh.positions.emplace_back(v[i], v[i + 1], v[i + 2]);
    const std::vector<float>& t = attrib.texcoords;
    for (std::size_t i = 0; i < t.size(); ++i) refuse_unread(t[i], kind_uv, i / 2, checked, name);
    for (std::size_t i = 0; i + 1 < t.size(); i += 2) mesh.uvs.emplace_back(t[i], t[i + 1]);
    const std::vector<float>& n = attrib.normals;
    for (std::size_t i = 0; i < n.size(); ++i) refuse_unread(n[i], kind_normal, i / 3, checked, name);
    for (std::size_t i = 0; i + 2 < n.size(); i += 3) {
        // In double: the square of a tiny float component would underflow to zero in float.
        const double x = n[i], y = n[i + 1], z = n[i + 2];
        const double length = std::sqrt(x * x + y * y + z * z);
        // The validation pass refused (0, 0, 0) as it read the numbers; tinyobjloader can
        // still round a tiny component the other way, to zero.
        if (!(length > 0.0)) disagree(name, checked.lines[kind_normal][i / 3], "a normal of length 0");
        mesh.normals.emplace_back(x / length, y / length, z / length);
    }
}

// [ear_clip]
// The polygon of `n` corners (positions `at(0)` ... `at(n-1)`) in the plane it faces, as 2D
// points: the axis its Newell normal leans on most is dropped. `orientation` is +1 or -1,
// the sign of the 2D winding, so that "convex" means the same for either winding.
struct Polygon2 {
    std::vector<std::array<double, 2>> p;
    double orientation = 0;  // 0: no area at all (every corner on one line)
};

template <class At>
Polygon2 project_polygon(std::size_t n, const At& at) {
    std::array<double, 3> normal{};
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 a = at(i), b = at((i + 1) % n);
        normal[0] += (double(a.y) - b.y) * (double(a.z) + b.z);
        normal[1] += (double(a.z) - b.z) * (double(a.x) + b.x);
        normal[2] += (double(a.x) - b.x) * (double(a.y) + b.y);
    }
    const std::size_t drop = std::abs(normal[0]) > std::abs(normal[1])
                                 ? (std::abs(normal[0]) > std::abs(normal[2]) ? 0 : 2)
                                 : (std::abs(normal[1]) > std::abs(normal[2]) ? 1 : 2);
    Polygon2 polygon;
    for (std::size_t i = 0; i < n; ++i) {
        const glm::vec3 a = at(i);
        const double xyz[3] = {a.x, a.y, a.z};
        polygon.p.push_back({xyz[(drop + 1) % 3], xyz[(drop + 2) % 3]});
    }
    polygon.orientation = normal[drop] > 0 ? 1.0 : normal[drop] < 0 ? -1.0 : 0.0;
    return polygon;
}

// Twice the signed area of the 2D triangle (a, b, c), times the polygon's orientation:
// > 0 where the turn a → b → c goes the polygon's way.
double turn(const Polygon2& polygon, std::size_t a, std::size_t b, std::size_t c) {
    const auto& p = polygon.p;
    return polygon.orientation * ((p[b][0] - p[a][0]) * (p[c][1] - p[a][1]) -
                                  (p[b][1] - p[a][1]) * (p[c][0] - p[a][0]));
}

// The triangles (as corner numbers) of a polygon that is not convex, by ear clipping: a
// corner whose turn goes the polygon's way and whose triangle with its two neighbours holds
// no other remaining corner is cut off, until three are left. A fan would put triangles
// outside such a polygon and cover parts of it twice. An empty result means "fan it": the
// polygon is convex (the fan is then right and is what chapter 01 teaches), has no area, or
// crosses itself so that no ear is left.
std::vector<std::array<std::size_t, 3>> clip_ears(const Polygon2& polygon) {
    const std::size_t n = polygon.p.size();
    if (n < 4 || polygon.orientation == 0) return {};
    bool convex = true;
    for (std::size_t i = 0; i < n; ++i) convex = convex && turn(polygon, (i + n - 1) % n, i, (i + 1) % n) >= 0;
    if (convex) return {};
    std::vector<std::size_t> left(n);
    for (std::size_t i = 0; i < n; ++i) left[i] = i;
    std::vector<std::array<std::size_t, 3>> triangles;
    while (left.size() > 3) {
        const std::size_t m = left.size();
        bool cut = false;
        for (std::size_t k = 0; k < m && !cut; ++k) {
            const std::size_t a = left[(k + m - 1) % m], b = left[k], c = left[(k + 1) % m];
            if (!(turn(polygon, a, b, c) > 0)) continue;
            bool empty = true;
            for (std::size_t q : left)
                if (q != a && q != b && q != c && turn(polygon, a, b, q) >= 0 &&
                    turn(polygon, b, c, q) >= 0 && turn(polygon, c, a, q) >= 0)
                    empty = false;
            if (!empty) continue;
            triangles.push_back({a, b, c});
            left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
            cut = true;
        }
        if (!cut) return {};
    }
    triangles.push_back({left[0], left[1], left[2]});
    return triangles;
}
// [ear_clip]

// Every face of every shape, in file order (tinyobjloader keeps it), cut into a fan (or,
// when it is not convex, into ears).
void copy_faces(const std::vector<tinyobj::shape_t>& shapes, const Checked& checked, Mesh& mesh,
                const std::string& name) {
    std::size_t triangles = 0;
    for (const FaceRecord& face : checked.faces) triangles += static_cast<std::size_t>(std::max(face.corners - 2, 0));
    mesh.triangles.reserve(triangles);  // one allocation, not a doubling vector's 2× at the peak
    std::size_t k = 0;  // the face's number in the file, for its FaceRecord
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t first = 0;  // the face's first corner in shape.mesh.indices
        for (const unsigned char n : shape.mesh.num_face_vertices) {
            if (k >= checked.faces.size() || checked.faces[k].corners != n ||
                first + n > shape.mesh.indices.size())
                disagree(name, k < checked.faces.size() ? checked.faces[k].line : 0,
                         "they see different faces");
            const FaceRecord& face = checked.faces[k];
            const auto corner = [&](std::size_t i) {
                return to_corner(shape.mesh.indices[first + i], mesh, name, face.line);
            };
            // A polygon that is not convex is cut into ears; a convex one is fanned.
            const auto position = [&](std::size_t i) {
                return mesh.positions[static_cast<std::size_t>(corner(i).position)];
            };
            const std::vector<std::array<std::size_t, 3>> ears =
                n > 3 ? clip_ears(project_polygon(n, position)) : std::vector<std::array<std::size_t, 3>>{};
            for (const auto& ear : ears)
                mesh.triangles.push_back({{corner(ear[0]), corner(ear[1]), corner(ear[2])}, face.group});
            if (ears.empty()) {
                // [fan]
                // BEGIN SOLUTION chapter-01
                // The polygon c0 c1 ... c(n-1) becomes the n-2 triangles (c0, ci, ci+1): a fan
                // around its first corner, each triangle wound like the polygon.
                for (std::size_t i = 1; i + 1 < n; ++i)
                    mesh.triangles.push_back({{corner(0), corner(i), corner(i + 1)}, face.group});
                // END SOLUTION
                // [fan]
            }
            first += n;
            ++k;
        }
    }
    if (k != checked.faces.size()) disagree(name, 0, "they count different numbers of faces");
}

// [read_text]
// The bytes of a file, or an Error saying why there are none. The checks come before the
// file is opened: opening a FIFO would block, and reading /dev/zero would never end.
std::string read_text(const fs::path& path, const std::string& name) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) throw Error(name, "no such file");
    if (ec) throw Error(name, "cannot be examined: " + ec.message());
    if (fs::is_directory(status)) throw Error(name, "is a directory, not an OBJ file");
    if (!fs::is_regular_file(status)) throw Error(name, "is not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > max_obj_file_bytes)
        throw Error(name, "is " + std::to_string(size) + " bytes, more than the " +
                              std::to_string(max_obj_file_bytes) + " an OBJ file may have");
    // C stdio, not ifstream: ferror() tells a failed read from the end of the file.
    const std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (!file) throw Error(name, std::string("cannot be opened: ") + std::strerror(errno));
    std::string text;
    if (!ec) text.reserve(static_cast<std::size_t>(size));  // one allocation of the right size
    char buffer[1 << 16];
    std::size_t got = 0;
    while ((got = std::fread(buffer, 1, sizeof buffer, file.get())) > 0) {
        text.append(buffer, got);
        if (text.size() > max_obj_file_bytes) throw Error(name, "is larger than an OBJ file may be");
    }
    if (std::ferror(file.get())) throw Error(name, std::string("cannot be read: ") + std::strerror(errno));
    return text;
}
// [read_text]

// [parse_obj]
// The whole reading of an OBJ text. When the caller hands over the text (`owned`), it is
// freed as soon as tinyobjloader has read it, before the mesh is built beside
// tinyobjloader's arrays: for the 1.1M-triangle bunny that is 44 MB less at the peak.
Mesh parse_text(std::string_view text, const std::string& name, std::string* owned) {
    std::string_view body = text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // a UTF-8 byte order mark
    const Checked checked = validate(body, name);
    const TinyObj obj = run_tinyobjloader(body, name);
    if (owned) std::string().swap(*owned);  // `text` and `body` are not used after this
    Mesh mesh;
    copy_arrays(obj.attrib, checked, mesh, name);
    copy_faces(obj.shapes, checked, mesh, name);
    mesh.groups = checked.groups;
    return mesh;
}
// [parse_obj]

}  // namespace

Mesh parse_obj(const std::string& text, const std::string& name) {
    return parse_text(text, name, nullptr);
}

Mesh load_obj(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::string text = read_text(path, name);
    return parse_text(text, name, &text);
}

}  // namespace motor
