#pragma once
/// \file obj_validate.hpp
/// \brief The validation pass of the OBJ loader (obj.hpp): every line of an OBJ text
/// checked before tinyobjloader reads it, the first bad one refused with its file and line.
///
/// It is not a second parser of the numbers: it decides yes or no, resolves every face
/// corner's indices (the mesh is built from those, and tinyobjloader's are only counted),
/// and keeps what tinyobjloader drops (the line of each element and face, the `usemtl` names).

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "motor/mesh.hpp"

namespace motor {

/// The three kinds of element a face corner points at, in the order of "v/vt/vn".
enum ObjElement : int {
    obj_position = 0,  ///< `v`
    obj_uv = 1,        ///< `vt`
    obj_normal = 2,    ///< `vn`
};

/// One face as the validation pass saw it.
struct ObjFace {
    int line = 0;     ///< 1-based line of the `f` statement
    int corners = 0;  ///< corners before triangulation
    int group = 0;    ///< index into ObjCheck::groups
};

/// What the validation pass knows once it has accepted a whole text.
struct ObjCheck {
    std::array<int, 3> counts{};            ///< `v`, `vt`, `vn` lines (indexed by ObjElement)
    std::array<std::vector<int>, 3> lines;  ///< the line of each `v`, `vt`, `vn`, for messages
    std::vector<ObjFace> faces;             ///< every `f`, in file order
    /// The corners of every face, in file order, as resolve() made them: 0-based indices,
    /// −1 where the corner names no uv or normal. The mesh's corners are these.
    std::vector<Corner> corners;
    std::vector<Group> groups;              ///< the runs of faces, in file order
    std::vector<bool> zero_normal;          ///< per `vn`: true for (0, 0, 0), which has no direction
    bool normals_undefined = false;  ///< faces name normals and the file defines none: dropped
    std::vector<std::size_t> skipped;       ///< byte offset of each statement Motor does not know
    std::vector<std::string> warnings;      ///< one line per kind of harmless defect, with its count
};

/// Checks a whole OBJ text (without its byte order mark): binary data, keywords, numbers
/// (finite as a float), corner forms and indices (1-based or negative, naming an element
/// defined on an earlier line), corner counts (at least 3), and at least one face. Throws
/// motor::Error naming `name` and the line of the first problem.
/// What real exporters write and the widely used loaders accept is accepted, with one line
/// in ObjCheck::warnings per kind: a `vn 0 0 0` (the corners using it get computed normals),
/// faces naming normals in a file that defines none (their normals are computed), a `v`
/// with a weight w other than 1 (ignored), and a statement Motor does not know (skipped).
ObjCheck validate_obj(std::string_view text, const std::string& name);

}  // namespace motor
