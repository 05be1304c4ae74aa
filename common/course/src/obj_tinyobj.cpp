#include "motor/obj_tinyobj.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <streambuf>
#include <vector>

#include <glm/vec3.hpp>

#include "motor/error.hpp"
#include "motor/triangulate.hpp"

namespace motor {

namespace {

// [tinyobj]
// tinyobjloader reads the accepted text. Two of its options are turned off on purpose:
// triangulation and the .mtl reader (chapter 01 keeps the usemtl names only). Its
// triangulation splits a quad along its shorter diagonal, so the triangles depend on the
// coordinates, and version 2.0.0rc10 (Debian's, built without the Mapbox earcut option) gets
// concave polygons wrong: a clockwise comb of 12 corners comes back as 5 triangles covering
// 7.5 of its 11 units of area, and a spiral of 80 corners as triangles wound both ways that
// cover 131 units of its 18 (tests/01_obj_loading/test_triangulation.cpp has both). Motor
// cuts polygons itself (triangulate.hpp). Its warnings are dropped: after the validation pass the only ones left are
// harmless ("material not found", expected without a .mtl file; "empty group name").
struct TinyObj {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
};

// An input stream's buffer over text already in memory: tinyobjloader reads the file's bytes
// where they are, instead of from a copy (for the 1.1M-triangle bunny, 44 MB less at the peak).
class TextBuffer : public std::streambuf {
public:
    explicit TextBuffer(std::string_view text) {
        // The get area is only read, never written: the const_cast does not lead to a write.
        char* begin = const_cast<char*>(text.data());
        setg(begin, begin, begin + text.size());
    }
};

TinyObj run_tinyobjloader(std::string_view text, const std::string& name) {
    TinyObj obj;
    std::vector<tinyobj::material_t> materials;
    std::string warning, error;
    TextBuffer buffer(text);
    std::istream stream(&buffer);
    if (!tinyobj::LoadObj(&obj.attrib, &obj.shapes, &materials, &warning, &error, &stream,
                          /*readMatFn=*/nullptr, /*triangulate=*/false,
                          /*default_vcols_fallback=*/false))
        throw Error(name, "tinyobjloader refused a file the validation pass accepted: " +
                              error.substr(0, error.find('\n')));
    return obj;
}
// [tinyobj]

// Raised when tinyobjloader's data does not match what the validation pass counted: the
// two disagree about the file, so neither can be trusted with it.
[[noreturn]] void disagree(const std::string& name, int line, const std::string& what) {
    throw Error(name, line, "tinyobjloader and the validation pass disagree: " + what);
}

// One corner as the validation pass resolved it (0-based, -1 where absent), checked once
// more against the arrays so that no later stage can read out of bounds. Its normal index
// goes through `normal_of` (the file's normals without the zero ones, -1 for those), or is
// dropped when the file defines no normals at all.
Corner to_corner(Corner c, const Mesh& mesh, const std::vector<int>& normal_of, const ObjCheck& checked,
                 const std::string& name, int line) {
    const auto inside = [](int i, std::size_t size, bool optional) {
        return (optional && i == -1) || (i >= 0 && static_cast<std::size_t>(i) < size);
    };
    if (checked.normals_undefined) c.normal = -1;
    if (!inside(c.position, mesh.positions.size(), false) || !inside(c.normal, normal_of.size(), true) ||
        !inside(c.uv, mesh.uvs.size(), true))
        disagree(name, line, "a corner index is out of range");
    if (c.normal >= 0) c.normal = normal_of[static_cast<std::size_t>(c.normal)];
    return c;
}

// tinyobjloader has its own number parser, which computes mantissa · 5^e · 2^e: an exponent
// too large for that ("0e9999", exactly 0) gives it NaN or infinity where the validation
// pass read a finite number. Such a value never reaches the mesh.
void refuse_unread(float value, ObjElement kind, std::size_t element, const ObjCheck& checked,
                   const std::string& name) {
    if (std::isfinite(value)) return;
    throw Error(name, checked.lines[kind][element],
                std::string("tinyobjloader reads a number of this line as ") +
                    (std::isnan(value) ? "NaN" : "infinite") +
                    " (its parser overflows on a large exponent); write the number without it");
}

// The numbers tinyobjloader read, as Motor's arrays. Normals are made unit length (OBJ does
// not require it; Mesh promises it); a zero normal has no direction and is left out, and
// `normal_of` says where each of the file's normals went (-1: left out).
void copy_arrays(const tinyobj::attrib_t& attrib, const ObjCheck& checked, Mesh& mesh,
                 std::vector<int>& normal_of, const std::string& name) {
    if (attrib.vertices.size() != 3 * static_cast<std::size_t>(checked.counts[obj_position]) ||
        attrib.texcoords.size() != 2 * static_cast<std::size_t>(checked.counts[obj_uv]) ||
        attrib.normals.size() != 3 * static_cast<std::size_t>(checked.counts[obj_normal]))
        disagree(name, 0, "they count different numbers of v, vt or vn lines");
    mesh.positions.reserve(attrib.vertices.size() / 3);
    mesh.uvs.reserve(attrib.texcoords.size() / 2);
    mesh.normals.reserve(attrib.normals.size() / 3);
    const std::vector<float>& v = attrib.vertices;
    for (std::size_t i = 0; i < v.size(); ++i) refuse_unread(v[i], obj_position, i / 3, checked, name);
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) mesh.positions.emplace_back(v[i], v[i + 1], v[i + 2]);
    const std::vector<float>& t = attrib.texcoords;
    for (std::size_t i = 0; i < t.size(); ++i) refuse_unread(t[i], obj_uv, i / 2, checked, name);
    for (std::size_t i = 0; i + 1 < t.size(); i += 2) mesh.uvs.emplace_back(t[i], t[i + 1]);
    const std::vector<float>& n = attrib.normals;
    for (std::size_t i = 0; i < n.size(); ++i) refuse_unread(n[i], obj_normal, i / 3, checked, name);
    normal_of.assign(n.size() / 3, -1);
    for (std::size_t i = 0; i + 2 < n.size(); i += 3) {
        // In double: the square of a tiny float component would underflow to zero in float.
        const double x = n[i], y = n[i + 1], z = n[i + 2];
        const double length = std::sqrt(x * x + y * y + z * z);
        // Zero as the validation pass read it (and warned), or rounded to zero by tinyobjloader.
        if (!(length > 0.0) || checked.zero_normal[i / 3]) continue;
        normal_of[i / 3] = static_cast<int>(mesh.normals.size());
        mesh.normals.emplace_back(x / length, y / length, z / length);
    }
}

// Every face of every shape, in file order (tinyobjloader keeps it), cut into triangles. The
// corners are the validation pass's (the indices chapter 01 resolves); tinyobjloader's are
// only counted, to be sure both read the same faces.
void copy_faces(const std::vector<tinyobj::shape_t>& shapes, const ObjCheck& checked, Mesh& mesh,
                const std::vector<int>& normal_of, const std::string& name) {
    std::size_t triangles = 0;
    for (const ObjFace& face : checked.faces) triangles += static_cast<std::size_t>(std::max(face.corners - 2, 0));
    mesh.triangles.reserve(triangles);  // one allocation, not a doubling vector's 2× at the peak
    std::vector<Corner> corners;        // one face's, reused
    std::vector<glm::vec3> positions;   // the same corners' positions
    std::vector<PolygonTriangle> cut;   // what triangulate_polygon made of them
    std::size_t k = 0;                  // the face's number in the file, for its ObjFace
    std::size_t next = 0;               // its first corner in checked.corners
    for (const tinyobj::shape_t& shape : shapes) {
        std::size_t first = 0;  // the face's first corner in shape.mesh.indices
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            // tinyobjloader keeps every corner but counts them in one byte: a face of 300
            // corners says 44. The validation pass's count is the true one.
            const std::size_t n = k < checked.faces.size() ? static_cast<std::size_t>(checked.faces[k].corners) : 0;
            if (k >= checked.faces.size() || static_cast<unsigned char>(n) != count ||
                first + n > shape.mesh.indices.size() || next + n > checked.corners.size())
                disagree(name, k < checked.faces.size() ? checked.faces[k].line : 0,
                         "they see different faces");
            const ObjFace& face = checked.faces[k];
            corners.clear();
            positions.clear();
            for (std::size_t i = 0; i < n; ++i) {
                corners.push_back(to_corner(checked.corners[next + i], mesh, normal_of, checked, name, face.line));
                positions.push_back(mesh.positions[static_cast<std::size_t>(corners.back().position)]);
            }
            triangulate_polygon(positions, cut);
            for (const PolygonTriangle& t : cut)
                mesh.triangles.push_back({{corners[t[0]], corners[t[1]], corners[t[2]]}, face.group});
            first += n;
            next += n;
            ++k;
        }
    }
    if (k != checked.faces.size()) disagree(name, 0, "they count different numbers of faces");
}

}  // namespace

Mesh mesh_from_tinyobj(std::string_view text, const ObjCheck& checked, const std::string& name,
                       std::string* owned) {
    const TinyObj obj = run_tinyobjloader(text, name);
    if (owned) std::string().swap(*owned);  // `text` is not used after this
    Mesh mesh;
    std::vector<int> normal_of;
    copy_arrays(obj.attrib, checked, mesh, normal_of, name);
    copy_faces(obj.shapes, checked, mesh, normal_of, name);
    mesh.groups = checked.groups;
    return mesh;
}

}  // namespace motor
