#pragma once
/// \file output.hpp
/// \brief Where a program's output goes: `--out` checked before anything is rendered, so
/// that a typing mistake can neither make a folder nobody asked for nor write over an input.

#include <filesystem>
#include <string>
#include <vector>

namespace motor {

/// A file a run reads, and what the run calls it in a message ("the scene file",
/// "mesh \"bunny\"", "texture of material \"m1\"").
struct InputFile {
    std::filesystem::path path;  ///< as the run found it
    std::string what;            ///< for the message
};

/// The PNG file a program writes from `--out`: a path ending in `.png` (in any case) is the
/// file itself; an existing folder gets `file_in_folder` inside it. When `given` is false
/// (the program's default folder), the folder is made when the file is written.
/// Throws motor::Error for anything else (`--out x.jpg`, `--out name` where no folder
/// `name` exists): those made a folder with the image inside.
std::filesystem::path png_output(const std::string& out, bool given, const std::string& file_in_folder);

/// True when `path` ends in `.png`, in any case.
bool has_png_extension(const std::string& path);

/// Throws motor::Error, naming the output and the input, when `output` is the same file as
/// one of `inputs` (the same path, a symbolic or a hard link to it): a typing mistake of
/// `--out` destroyed the asset it named. Checked before anything is written.
void refuse_overwriting_inputs(const std::filesystem::path& output, const std::vector<InputFile>& inputs);

}  // namespace motor
