#include "motor/error.hpp"

namespace motor {

namespace {
/// "file:line: message", appended piece by piece (GCC 12 warns falsely, -Wrestrict, on
/// the same thing written as a chain of operator+).
std::string locate(const std::string& file, int line, const std::string& message) {
    if (file.empty()) return message;
    std::string where = file;
    if (line > 0) where.append(":").append(std::to_string(line));
    return where.append(": ").append(message);
}
}  // namespace

Error::Error(const std::string& file, const std::string& message)
    : std::runtime_error(locate(file, 0, message)), file_(file) {}

Error::Error(const std::string& file, int line, const std::string& message)
    : std::runtime_error(locate(file, line, message)), file_(file), line_(line) {}

namespace {
/// The path from the project's root (common/..., chapters/...), not the build machine's.
std::string project_path(std::string file) {
    for (const char* root : {"/common/", "/chapters/"}) {
        const auto at = file.rfind(root);
        if (at != std::string::npos) return file.substr(at + 1);
    }
    return file;
}

std::string not_implemented(const std::string& chapter, const char* function, const char* file, int line) {
    std::string message = "chapter " + chapter + " is not implemented yet: write ";
    message.append(function).append("() (").append(project_path(file));
    return message.append(":").append(std::to_string(line)).append(")");
}
}  // namespace

NotImplemented::NotImplemented(const std::string& chapter, const char* function, const char* file, int line)
    : std::logic_error(not_implemented(chapter, function, file, line)), chapter_(chapter) {}

}  // namespace motor
