#pragma once
/// \file obj.hpp
/// \brief Wavefront OBJ into a Mesh, through tinyobjloader, with every bad input refused.
///
/// Three parts, one file each: the validation pass (obj_validate.hpp) checks every line,
/// tinyobjloader reads the numbers and its arrays become the Mesh (obj_tinyobj.hpp), and
/// each polygon is cut into triangles (triangulate.hpp).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "motor/mesh.hpp"

namespace motor {

/// The largest OBJ file load_obj reads (1 GiB): a bigger one is refused before it is read,
/// so a wrong path (a disk image, a video) cannot exhaust memory.
inline constexpr std::uintmax_t max_obj_file_bytes = std::uintmax_t{1} << 30;

/// The most corners one face may have. tinyobjloader stores a face's corner count in one
/// byte, which the loader corrects from the validation pass's count (real files have faces
/// of more than 255 corners); the cap bounds the cost of cutting one concave polygon into
/// ears, which grows with the cube of its corners at worst.
inline constexpr int max_obj_face_corners = 1024;

/// Reads an OBJ file: positions, optional normals and uvs, faces of any form
/// (`v`, `v/vt`, `v//vn`, `v/vt/vn`, negative indices), polygons cut into triangles wound
/// like them (a convex polygon as a fan, a concave one into ears: triangulate.hpp),
/// groups (`g`, `o`) with their `usemtl` names.
/// Throws motor::Error naming the file, and the line where known, for a missing or
/// unreadable file, a directory, binary data, a malformed line, an index out of range,
/// a NaN or infinite coordinate, a file with no triangles, or too little memory to read it.
/// Harmless defects of real exporters' files (a `vn 0 0 0`, normals named but never defined,
/// statements Motor does not know: obj_validate.hpp) are accepted, and each kind is said in
/// one line `FILE: warning: ...` on stderr.
Mesh load_obj(const std::filesystem::path& path);

/// The same, with the warning lines handed back in `warnings` instead of printed.
Mesh load_obj(const std::filesystem::path& path, std::vector<std::string>& warnings);

/// The same from text already in memory; `name` is used in messages.
Mesh parse_obj(const std::string& text, const std::string& name);

/// The same, with the warning lines handed back in `warnings` instead of printed.
Mesh parse_obj(const std::string& text, const std::string& name, std::vector<std::string>& warnings);

}  // namespace motor
