#include "motor/obj.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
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
// The whole reading of an OBJ text: the validation pass decides yes or no (with the line of
// the first problem), then tinyobjloader reads the numbers and its arrays become the Mesh.
// When the caller hands over the text (`owned`), it is freed as soon as tinyobjloader has
// read it: for the 1.1M-triangle bunny that is 44 MB less at the peak.
Mesh parse_text(std::string_view text, const std::string& name, std::string* owned) {
    std::string_view body = text;
    if (body.substr(0, 3) == "\xEF\xBB\xBF") body.remove_prefix(3);  // a UTF-8 byte order mark
    const ObjCheck checked = validate_obj(body, name);
    return mesh_from_tinyobj(body, checked, name, owned);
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
