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

#include "motor/mesh.hpp"

namespace motor {

/// The largest OBJ file load_obj reads (1 GiB): a bigger one is refused before it is read,
/// so a wrong path (a disk image, a video) cannot exhaust memory.
inline constexpr std::uintmax_t max_obj_file_bytes = std::uintmax_t{1} << 30;

/// The most corners one face may have: tinyobjloader stores a face's corner count in one
/// byte, so a larger polygon would come back with a wrong count.
inline constexpr int max_obj_face_corners = 255;

/// Reads an OBJ file: positions, optional normals and uvs, faces of any form
/// (`v`, `v/vt`, `v//vn`, `v/vt/vn`, negative indices), polygons cut into triangles wound
/// like them (a convex polygon as a fan, a concave one into ears: triangulate.hpp),
/// groups (`g`, `o`) with their `usemtl` names.
/// Throws motor::Error naming the file, and the line where known, for a missing or
/// unreadable file, a directory, binary data, a malformed line, an index out of range,
/// a NaN or infinite coordinate, or a file with no triangles.
Mesh load_obj(const std::filesystem::path& path);

/// The same from text already in memory; `name` is used in error messages.
Mesh parse_obj(const std::string& text, const std::string& name);

}  // namespace motor
