#include "motor/assets.hpp"

#include <cstdlib>
#include <system_error>
#include <vector>

#include "motor/error.hpp"

#ifndef MOTOR_ASSETS_DIR
#error "MOTOR_ASSETS_DIR must be defined by the build (the folder of the committed assets)"
#endif

namespace motor {

namespace fs = std::filesystem;

std::filesystem::path asset_root(const std::string& override_dir) {
    if (!override_dir.empty()) return override_dir;
    if (const char* env = std::getenv("MOTOR_ASSETS"); env && *env) return env;
    return MOTOR_ASSETS_DIR;
}

std::filesystem::path find_asset(const std::string& relative, const std::string& override_dir) {
    std::vector<fs::path> tried;
    std::error_code ec;
    auto try_path = [&](const fs::path& p) {
        tried.push_back(p);
        const bool found = fs::exists(p, ec);
        // There but not to be examined (a symbolic link loop, a folder without permission):
        // that is the reason to give, not "not found".
        if (ec && ec != std::errc::no_such_file_or_directory)
            throw Error(p.string(), "cannot be examined: " + ec.message());
        return found;
    };
    if (try_path(relative)) return relative;
    if (fs::path(relative).is_relative() && try_path(asset_root(override_dir) / relative))
        return asset_root(override_dir) / relative;
    std::string list;
    for (const fs::path& p : tried) list += (list.empty() ? "" : ", ") + p.string();
    throw Error(relative, "asset not found (tried " + list +
                              "; set --assets DIR or MOTOR_ASSETS to the assets folder)");
}

}  // namespace motor
