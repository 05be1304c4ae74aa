#pragma once
/// \file scene.hpp
/// \brief A scene file (JSON, documented key by key in assets/scenes/README.md) read into a
/// Scene: meshes placed in the world, materials, lights, cameras and the render settings.
///
/// Everything a frame needs that does not change from frame to frame is done here, once,
/// at load: meshes read, normalised, given vertex normals and (on their textured faces)
/// uvs; textures read; cameras turned into matrices. The renderer then only reads a Scene.
///
/// Three files share the work: json_reader.hpp reads the JSON and names each value's place
/// in messages, this file is the schema (the keys, their types, ranges and defaults, and
/// what they become), and scene_prepare.hpp makes the meshes ready to draw. The keys of
/// chapter 08's program, which change a loaded Scene, are the controls' (controls.hpp).

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/scene_prepare.hpp"
#include "motor/shading.hpp"
#include "motor/texture.hpp"

namespace motor {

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
    /// The texture, read at load; materials that name the same file share one.
    std::shared_ptr<const Texture> texture;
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

/// The most lights a scene may have: every light is evaluated at every shaded pixel.
inline constexpr std::size_t max_scene_lights = 256;
/// The most materials a scene may have.
inline constexpr std::size_t max_scene_materials = 1024;
/// The most mesh entries a scene may have (each distinct OBJ file is read once).
inline constexpr std::size_t max_scene_meshes = 1024;
/// The most cameras a scene may have.
inline constexpr std::size_t max_scene_cameras = 1024;
/// The most triangles all the mesh entries of a scene may hold together (8 Mi, about 600 MB
/// prepared): each entry keeps its own prepared copy of its mesh.
inline constexpr std::size_t max_scene_triangles = std::size_t{1} << 23;

/// The largest scene file load_scene reads (16 MiB; the committed ones are 3 kB): a wrong
/// path (a mesh, a disk image) is refused before it is read.
inline constexpr std::uintmax_t max_scene_file_bytes = std::uintmax_t{16} << 20;

/// Reads a scene file. Relative paths inside it are looked up beside the scene file first,
/// then in the assets folder. Throws motor::Error naming the file and the key's path in it
/// (e.g. `report.json: lights[1].color: expected 3 numbers`) for an unknown key, a value of
/// the wrong type or out of range, a number too large for a float, a reference to a
/// material that does not exist, no camera, more lights, materials, meshes, cameras or
/// triangles than the caps above; an error in a mesh or texture file is given with the key
/// that named it (`scene.json: meshes[0].path: bunny.obj:12: ...`). Each distinct mesh and
/// texture file is read once, however many entries name it.
Scene load_scene(const std::filesystem::path& file, const SceneLoadOptions& options = {});

/// The same from JSON text already in memory; `name` is used in messages and `folder` is
/// where relative paths are looked up first.
Scene parse_scene(const std::string& text, const std::string& name,
                  const std::filesystem::path& folder, const SceneLoadOptions& options = {});

/// The light called `name`, or null.
Light* find_light(Scene& scene, const std::string& name);

}  // namespace motor
