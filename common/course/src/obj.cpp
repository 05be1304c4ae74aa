#include "motor/obj.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <memory>
#include <string_view>
#include <system_error>

#include "motor/error.hpp"
#include "motor/obj_tinyobj.hpp"
#include "motor/obj_validate.hpp"

namespace motor {

namespace {

namespace fs = std::filesystem;

// [read_text]
// The bytes of a file, or an Error saying why there are none. The checks come before the
// file is opened: opening a FIFO would block, and reading /dev/zero would never end.
std::string read_text(const fs::path& path, const std::string& name) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (status.type() == fs::file_type::not_found) throw Error(name, "no such file");
    if (ec) throw Error(name, "cannot be examined: " + ec.message());  // a symbolic link loop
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
// The whole reading of an OBJ text: the validation pass decides yes or no (with the line of
// the first problem), then tinyobjloader reads the numbers and its arrays become the Mesh.
// When the caller hands over the text (`owned`), it is freed as soon as tinyobjloader has
// read it: for the 1.1M-triangle bunny that is 44 MB less at the peak.
Mesh parse_text(std::string_view text, const std::string& name, std::string* owned,
                std::vector<std::string>& warnings) {
    std::string_view body = text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // a UTF-8 byte order mark
    ObjCheck checked = validate_obj(body, name);
    warnings = checked.warnings;
    if (checked.skipped.empty()) return mesh_from_tinyobj(body, checked, name, owned);
    // The statements Motor skips are made comments for tinyobjloader, which would otherwise
    // read some of them (`vw` is its own extension, and it refuses a malformed one).
    std::string patched(body);
    if (owned) std::string().swap(*owned);
    for (const std::size_t at : checked.skipped) patched[at] = '#';
    return mesh_from_tinyobj(patched, checked, name, &patched);
}
// [parse_obj]

void print_warnings(const std::string& name, const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) std::cerr << name << ": warning: " << w << '\n';
}

[[noreturn]] void out_of_memory(const std::string& name, std::size_t bytes) {
    const std::size_t mb = std::max<std::size_t>(1, (bytes + (1 << 20) - 1) >> 20);
    throw Error(name, "not enough memory to load " + name + " (" + std::to_string(mb) + " MB)");
}

}  // namespace

Mesh parse_obj(const std::string& text, const std::string& name, std::vector<std::string>& warnings) {
    try {
        return parse_text(text, name, nullptr, warnings);
    } catch (const std::bad_alloc&) {
        out_of_memory(name, text.size());
    }
}

Mesh parse_obj(const std::string& text, const std::string& name) {
    std::vector<std::string> warnings;
    Mesh mesh = parse_obj(text, name, warnings);
    print_warnings(name, warnings);
    return mesh;
}

Mesh load_obj(const std::filesystem::path& path, std::vector<std::string>& warnings) {
    const std::string name = path.string();
    std::size_t size = 0;
    try {
        std::string text = read_text(path, name);
        size = text.size();
        return parse_text(text, name, &text, warnings);
    } catch (const std::bad_alloc&) {
        std::error_code ec;
        if (size == 0) size = static_cast<std::size_t>(fs::file_size(path, ec));
        out_of_memory(name, ec ? 0 : size);
    }
}

Mesh load_obj(const std::filesystem::path& path) {
    std::vector<std::string> warnings;
    Mesh mesh = load_obj(path, warnings);
    print_warnings(path.string(), warnings);
    return mesh;
}

}  // namespace motor
