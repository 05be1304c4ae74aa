#include "motor/output.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "motor/error.hpp"

namespace motor {

namespace fs = std::filesystem;

bool has_png_extension(const std::string& path) {
    if (path.size() < 4) return false;
    std::string tail = path.substr(path.size() - 4);
    std::transform(tail.begin(), tail.end(), tail.begin(), [](unsigned char c) { return std::tolower(c); });
    return tail == ".png";
}

fs::path png_output(const std::string& out, bool given, const std::string& file_in_folder) {
    if (has_png_extension(out)) return out;
    std::error_code ec;
    if (!given || fs::is_directory(out, ec)) return fs::path(out) / file_in_folder;
    throw Error("", "option --out " + out + ": expected a file name ending in .png (Motor writes PNG images) "
                    "or an existing folder");
}

void refuse_overwriting_inputs(const fs::path& output, const std::vector<InputFile>& inputs) {
    std::error_code ec;
    if (!fs::exists(output, ec)) return;  // a new file is no input
    for (const InputFile& input : inputs) {
        std::error_code same_ec;
        if (fs::equivalent(output, input.path, same_ec) && !same_ec)
            throw Error(output.string(), "is an input of this run (" + input.what + ", " + input.path.string() +
                                             "): refusing to write over it");
    }
}

}  // namespace motor
