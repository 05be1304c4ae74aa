#pragma once
/// \file assets.hpp
/// \brief Finding the committed assets without depending on the working directory.

#include <filesystem>
#include <string>

namespace motor {

/// The asset folder to use: `override_dir` when not empty (a program's `--assets`), else the
/// environment variable MOTOR_ASSETS when set, else the folder baked in when the project
/// was configured.
std::filesystem::path asset_root(const std::string& override_dir = "");

/// The path of an asset given relative to the asset folder (e.g. "meshes/bunny.obj").
/// A path that exists as given (absolute, or relative to the working directory) is taken
/// as it is. Throws motor::Error listing every path tried when none exists.
std::filesystem::path find_asset(const std::string& relative, const std::string& override_dir = "");

}  // namespace motor
