#include "motor/obj_validate.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

#include "motor/error.hpp"
#include "motor/obj.hpp"

namespace motor {

namespace {

const char* const kind_singular[3] = {"vertex", "texture coordinate", "normal"};
const char* const kind_plural[3] = {"vertices", "texture coordinates", "normals"};

// "3 vertices", "1 normal", "no texture coordinates".
std::string how_many(int n, ObjElement kind) {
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
// skips them. Any other keyword (an extension such as `vw`, a typing mistake) is skipped with
// a warning, as the widely used loaders do; a first word that is not a keyword at all (`{`,
// `<html>`) is refused, so a text file that is not OBJ is still caught.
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

// A letter, then letters, digits and underscores: what an OBJ statement's keyword looks like.
bool looks_like_keyword(std::string_view word) {
    const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    if (word.empty() || !letter(word[0])) return false;
    for (char c : word)
        if (!letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
    return true;
}

// The harmless defects seen, each counted with the line of its first occurrence.
struct Tally {
    int count = 0;
    int first_line = 0;
    std::string first_word;
    void add(int line, std::string_view word = {}) {
        if (count++ == 0) first_line = line, first_word = std::string(word);
    }
};


// The validation pass: reads every line, refuses the first bad one with its line number,
// and records the groups. Not a second parser of the data: it decides yes or no, and
// tinyobjloader then reads the numbers.
class Validator {
public:
    explicit Validator(const std::string& name) : name_(name) {}

    // Checks one line (1-based number `line`) that starts at byte `offset` of the text.
    void check_line(int line, std::size_t offset, std::string_view text);

    // Everything learned, once the last line is checked.
    ObjCheck finish();

private:
    [[noreturn]] void fail(const std::string& message) const { throw Error(name_, line_, message); }

    double coordinate(std::string_view word) const;
    void element(ObjElement kind);
    void corners(std::size_t at_least, const char* what, std::vector<Corner>* resolved = nullptr);
    int resolve(std::string_view index, std::string_view corner, ObjElement kind) const;
    unsigned corner_form(std::string_view corner, Corner& resolved);
    void face();
    void start_group();
    void use_material();

    const std::string& name_;
    int line_ = 0;
    std::vector<std::string_view> words_;
    ObjCheck checked_;
    std::string group_name_;  // the last `g`/`o` name
    std::string material_;    // the last `usemtl` name
    bool new_run_ = true;     // a `g`, `o` or new `usemtl` came since the last face
    Tally zero_normals_, weights_, undefined_normals_, unknown_;
};

void Validator::check_line(int line, std::size_t offset, std::string_view text) {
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
    if (keyword == "v") element(obj_position);
    else if (keyword == "vt") element(obj_uv);
    else if (keyword == "vn") element(obj_normal);
    else if (keyword == "f") face();
    else if (keyword == "l") corners(2, "a line ('l')");
    else if (keyword == "p") corners(1, "a point ('p')");
    else if (keyword == "g" || keyword == "o") start_group();
    else if (keyword == "usemtl") use_material();
    else if (keyword == "s" && words_.size() != 2) fail("'s' needs one smoothing group (a number or 'off')");
    else if (keyword == "mtllib" && words_.size() < 2) fail("'mtllib' needs a file name");
    else if (is_ignored_keyword(keyword)) return;
    else if (!looks_like_keyword(keyword)) fail(quoted(keyword) + " is not an OBJ statement: is this an OBJ file?");
    else {
        unknown_.add(line, keyword);
        checked_.skipped.push_back(offset + static_cast<std::size_t>(keyword.data() - text.data()));
    }
}

ObjCheck Validator::finish() {
    const auto at = [](const Tally& t) { return " (first on line " + std::to_string(t.first_line) + ")"; };
    if (zero_normals_.count > 0)
        checked_.warnings.push_back(std::to_string(zero_normals_.count) + " normal" +
                                    (zero_normals_.count == 1 ? " is" : "s are") + " (0, 0, 0)" + at(zero_normals_) +
                                    ": the corners that use them get normals computed from the faces");
    if (undefined_normals_.count > 0 && checked_.counts[obj_normal] > 0)
        throw Error(name_, undefined_normals_.first_line,
                    "a face names normals before any 'vn' line: no normals are defined before this line");
    if (undefined_normals_.count > 0) {
        checked_.normals_undefined = true;
        checked_.warnings.push_back(std::to_string(undefined_normals_.count) +
                                    " face corners name normals but the file defines none ('vn')" +
                                    at(undefined_normals_) + ": normals are computed from the faces");
    }
    if (weights_.count > 0)
        checked_.warnings.push_back(std::to_string(weights_.count) + " vertices have a weight w other than 1" +
                                    at(weights_) + ": ignored (w weighs rational curves, not polygons)");
    if (unknown_.count > 0)
        checked_.warnings.push_back(std::to_string(unknown_.count) + " statement" + (unknown_.count == 1 ? "" : "s") +
                                    " Motor does not know skipped (first " + quoted(std::string_view(unknown_.first_word)) +
                                    " on line " + std::to_string(unknown_.first_line) + ")");
    return std::move(checked_);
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
// `v x y z [w]` and `vt u [v [w]]` are the specification's forms (`v x y z r g b` an
// exporters' one); tinyobjloader reads x, y, z and u, v (v = 0 when absent).
void Validator::element(ObjElement kind) {
    std::array<double, 4> xyzw{0.0, 0.0, 0.0, 1.0};
    for (std::size_t i = 1; i < words_.size(); ++i) {
        const double value = coordinate(words_[i]);
        if (i <= 4) xyzw[i - 1] = value;
    }
    const std::size_t n = words_.size() - 1;
    const std::string found = ", found " + std::to_string(n);
    if (kind == obj_position && n != 3 && n != 4 && n != 6)
        fail("'v' needs 3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b)" + found);
    if (kind == obj_uv && (n < 1 || n > 3)) fail("'vt' needs 1 to 3 numbers (u [v [w]])" + found);
    if (kind == obj_normal && n != 3) fail("'vn' needs 3 numbers (x y z)" + found);
    if (kind == obj_position && n == 4 && xyzw[3] != 1.0) weights_.add(line_);
    if (kind == obj_normal) {
        // Exporters write (0, 0, 0) for a normal they could not compute; a face using it
        // gets a computed one instead (obj_tinyobj.cpp), as a face without a normal does.
        const bool zero = xyzw[0] * xyzw[0] + xyzw[1] * xyzw[1] + xyzw[2] * xyzw[2] == 0.0;
        if (zero) zero_normals_.add(line_);
        checked_.zero_normal.push_back(zero);
    }
    ++checked_.counts[kind];
    checked_.lines[kind].push_back(line_);
}

// [resolve]
// One index of a corner: 1 is the first element, -1 the last one defined so far. An index
// must name an element defined on an earlier line (0 never does). tinyobjloader checks none
// of this: it passes an out-of-range index on with a warning, and reads out of bounds.
int Validator::resolve(std::string_view index, std::string_view corner, ObjElement kind) const {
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

// Checks a corner "v", "v/vt", "v//vn" or "v/vt/vn", puts its 0-based indices in `resolved`
// (−1 for a part it does not have) and returns its form: bit 0 set when it has a vt, bit 1
// when it has a vn.
unsigned Validator::corner_form(std::string_view corner, Corner& resolved) {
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
    resolved = Corner{};
    resolved.position = resolve(part[0], corner, obj_position);
    if (!part[1].empty()) resolved.uv = resolve(part[1], corner, obj_uv);
    // Some exporters write v//vn corners in a file without a single `vn`: the normals are
    // dropped (and computed), where a normal index out of the range of those defined stays
    // an error.
    if (!part[2].empty() && checked_.counts[obj_normal] == 0) {
        undefined_normals_.add(line_);
    } else if (!part[2].empty()) {
        resolved.normal = resolve(part[2], corner, obj_normal);
    }
    return (part[1].empty() ? 0u : 1u) | (part[2].empty() ? 0u : 2u);
}

// The corners of an `f`, `l` or `p` statement: at least `at_least`, all of one form; a
// face's, resolved, are appended to `resolved` (the mesh is built from them).
void Validator::corners(std::size_t at_least, const char* what, std::vector<Corner>* resolved) {
    const std::size_t n = words_.size() - 1;
    if (n < at_least)
        fail(std::string(what) + " needs at least " + std::to_string(at_least) + " corners, found " +
             std::to_string(n));
    Corner corner;
    const unsigned form = corner_form(words_[1], corner);
    if (resolved) resolved->push_back(corner);
    for (std::size_t i = 2; i < words_.size(); ++i) {
        if (corner_form(words_[i], corner) != form)
            fail("corner " + quoted(words_[i]) + " is not of the same form as the first corner " +
                 quoted(words_[1]));
        if (resolved) resolved->push_back(corner);
    }
}

// An `f` line: checked corners, then recorded with the group it belongs to.
void Validator::face() {
    corners(3, "a face", &checked_.corners);
    const int n = static_cast<int>(words_.size() - 1);
    if (n > max_obj_face_corners)
        fail("a face has at most " + std::to_string(max_obj_face_corners) +
             " corners here (cutting a concave one costs up to the cube of its corners), found " +
             std::to_string(n));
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

}  // namespace

ObjCheck validate_obj(std::string_view text, const std::string& name) {
    refuse_binary(text, name);
    Validator validator(name);
    std::size_t pos = 0;
    for (int line = 1; pos < text.size(); ++line) {
        const std::size_t start = pos;
        validator.check_line(line, start, next_line(text, pos));
    }
    ObjCheck checked = validator.finish();
    if (checked.faces.empty())
        throw Error(name, "no triangles: the file has " + how_many(checked.counts[obj_position], obj_position) +
                              " and no faces ('f' lines)");
    return checked;
}

}  // namespace motor
