#pragma once
/// \file scene.hpp
/// \brief A scene file (JSON, documented key by key in assets/scenes/README.md) read into a
/// Scene: meshes placed in the world, materials, lights, cameras and the render settings.
///
/// Everything a frame needs that does not change from frame to frame is done here, once,
/// at load: meshes read, normalised, given vertex normals and (on their textured faces)
/// uvs; textures read; cameras turned into matrices. The renderer then only reads a Scene.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/shading.hpp"
#include "motor/texture.hpp"

namespace motor {

/// How a mesh is resized when it is loaded.
enum class Normalization {
    none,         ///< positions as the file gives them
    unit_radius,  ///< bounding-box centre to the origin, farthest vertex at `radius`
                  ///< (normalize_to_unit_radius)
};

/// Which normals a mesh is shaded with.
enum class NormalSource {
    area,   ///< vertex normals, faces weighted by area (kept from the OBJ when it has them
            ///< everywhere)
    angle,  ///< vertex normals, faces weighted by their angle at the vertex (the same)
    faces,  ///< every corner gets its own face's normal: sharp edges, as a cube wants
};

/// A vertex as the shading stage sees it: one position with one normal. Corners of
/// different triangles that share both are one vertex, lit once in Gouraud shading.
struct ShadingVertex {
    int position = 0;  ///< index into Mesh::positions
    int normal = 0;    ///< index into Mesh::normals
    /// Equality of both indices.
    friend bool operator==(const ShadingVertex&, const ShadingVertex&) = default;
};

/// A mesh placed in the world, ready to draw.
struct SceneObject {
    std::string name;            ///< for what the program prints
    std::filesystem::path path;  ///< the OBJ file it was read from
    Mesh mesh;                 ///< normalised; a normal at every corner; uvs on its textured faces
    glm::vec3 rotation{0.0f};  ///< Euler angles in degrees, R = Rx·Ry·Rz (transform.hpp)
    glm::vec3 translation{0.0f};  ///< world position of the mesh's origin
    float turn_y = 0.0f;          ///< extra turn about the vertical axis, degrees (the R key)
    int material = 0;             ///< index into Scene::materials
    std::vector<ShadingVertex> vertices;                ///< distinct (position, normal) pairs
    std::vector<std::array<int, 3>> triangle_vertices;  ///< per triangle: its corners' vertices
    int textured_faces = 0;  ///< how many triangles carry uvs (carries_texture())
};

/// A material of the scene: the Phong coefficients and, optionally, a texture.
struct SceneMaterial {
    std::string name;                    ///< how meshes refer to it
    Material material;                   ///< κ_A, κ_D, κ_E, ρ
    std::filesystem::path texture_path;  ///< empty when the material has no texture
    std::optional<Texture> texture;      ///< the texture, read at load
};

/// A camera of the scene.
struct SceneCamera {
    std::string name;           ///< for what the program prints
    glm::mat4 world_to_camera;  ///< eq. (1), or from eye/target/up
    Projection projection;      ///< its aspect is set from the image at render time
};

/// Everything a frame is made from, read from a scene file.
struct Scene {
    std::string file;                          ///< the scene file, as named in messages
    int width = 400;                           ///< image width in pixels
    int height = 400;                          ///< image height in pixels
    glm::vec3 background{0.0f};                ///< colour where nothing is drawn
    Lighting lighting;                         ///< ambient light and point lights (world space)
    std::vector<SceneMaterial> materials;      ///< at least one
    std::vector<SceneObject> objects;          ///< at least one
    std::vector<SceneCamera> cameras;          ///< at least one
    ShadingMode shading = ShadingMode::phong;  ///< flat, Gouraud or Phong
    SpecularModel specular = SpecularModel::phong;             ///< the highlight's formula
    CullMode cull = CullMode::none;                            ///< back faces dropped or not
    Interpolation interpolation = Interpolation::perspective;  ///< how attributes are interpolated
    Sampler sampler;                                           ///< how textures are read
};

/// What can change how a scene file is read without editing it.
struct SceneLoadOptions {
    std::string assets;  ///< the assets folder (a program's --assets), "" for the default
    std::string mesh;    ///< when not empty, every mesh of the scene is read from this file instead
};

/// The largest scene file load_scene reads (16 MiB; the committed ones are 3 kB): a wrong
/// path (a mesh, a disk image) is refused before it is read.
inline constexpr std::uintmax_t max_scene_file_bytes = std::uintmax_t{16} << 20;

/// Reads a scene file. Relative paths inside it are looked up beside the scene file first,
/// then in the assets folder. Throws motor::Error naming the file and the key's path in it
/// (e.g. `report.json: lights[1].color: expected 3 numbers`) for an unknown key, a value of
/// the wrong type or out of range, a number too large for a float, a reference to a
/// material that does not exist, no camera; errors from the mesh and texture files pass through.
Scene load_scene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

/// The same from JSON text already in memory; `name` is used in messages and `folder` is
/// where relative paths are looked up first.
Scene parse_scene(const std::string& text, const std::string& name,
                  const std::filesystem::path& folder, const SceneLoadOptions& options = {});

/// The distinct (position, normal) pairs of a mesh whose every corner has a normal, and
/// each triangle's three indices into them.
void build_shading_vertices(const Mesh& mesh, std::vector<ShadingVertex>& vertices,
                            std::vector<std::array<int, 3>>& triangle_vertices);

/// The light called `name`, or null.
Light* find_light(Scene& scene, const std::string& name);

/// What the report's keys change (report section 8): which camera looks, how far the
/// objects have turned about the vertical axis, whether the blue light is on.
struct View {
    int camera = 0;       ///< index into Scene::cameras
    float turn_y = 0.0f;  ///< degrees, added to every object's turn
    bool blue_on = true;  ///< the light named "blue"
};

/// The degrees one press of R turns the objects.
inline constexpr float key_turn_degrees = 30.0f;

/// The view a scene starts in: camera 1, no turn, the blue light as the file says.
View initial_view(const Scene& scene);

/// Plays key presses in order: '1', '2', '3' choose a camera, 'R' (or 'r') turns the
/// objects 30° about y, 'B' (or 'b') toggles the blue light. Throws motor::Error naming any
/// other character, a camera the scene does not have, or B in a scene with no blue light.
void press_keys(View& view, const std::string& keys, const Scene& scene);

/// Sets every object's turn to `view.turn_y` and the light named "blue" on or off (a
/// scene without one is left as it is).
void apply_view(Scene& scene, const View& view);

}  // namespace motor
