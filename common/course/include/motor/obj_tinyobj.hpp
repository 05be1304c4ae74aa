#pragma once
/// \file obj_tinyobj.hpp
/// \brief The OBJ loader's adapter to tinyobjloader (obj.hpp): the library reads a text
/// the validation pass (obj_validate.hpp) accepted, and its arrays become a Mesh.

#include <string>
#include <string_view>

#include "motor/mesh.hpp"
#include "motor/obj_validate.hpp"

namespace motor {

/// Runs tinyobjloader on `text` and builds the Mesh from its arrays: positions, uvs, unit
/// normals, and every face cut into triangles (triangulate.hpp) with its group. `checked`
/// is what validate_obj() found in the same text; where tinyobjloader disagrees with it (a
/// count, an index, a number it reads as NaN), motor::Error names `name` and the line.
/// When `owned` is not null it holds the text, and is freed as soon as tinyobjloader has
/// read it, before the mesh is built beside tinyobjloader's arrays.
Mesh mesh_from_tinyobj(std::string_view text, const ObjCheck& checked, const std::string& name,
                       std::string* owned = nullptr);

}  // namespace motor
