#include "motor/scene.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>
#include <unordered_map>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/json_reader.hpp"
#include "motor/obj.hpp"

// The schema of a scene file: which keys exist, their types, ranges and defaults, and what
// they become in a Scene. Reading JSON (with each error's path) is json_reader.hpp's part;
// making the meshes ready to draw is scene_prepare.hpp's.

namespace motor {

namespace fs = std::filesystem;

namespace {

// ---- files named in the scene ---------------------------------------------------------

/// A path written in the scene file: beside the scene file first, then in the assets folder.
fs::path resolve(const JsonNode& node, const fs::path& folder, const std::string& assets) {
    const std::string written = node.name();
    const fs::path p(written);
    // A path that is there but cannot be examined (a symbolic link loop, a folder without
    // permission) says why, instead of "not found".
    const auto exists = [&](const fs::path& candidate) {
        std::error_code ec;
        const bool found = fs::exists(candidate, ec);
        if (ec && ec != std::errc::no_such_file_or_directory)
            node.fail(candidate.string() + ": cannot be examined: " + ec.message());
        return found;
    };
    if (p.is_absolute()) {
        if (exists(p)) return p;
        node.fail("file not found: " + written);
    }
    if (exists(folder / p)) return folder / p;
    if (exists(asset_root(assets) / p)) return asset_root(assets) / p;
    node.fail("file not found: " + written + " (looked in " + folder.string() + " and " +
              asset_root(assets).string() + ")");
}

/// The elements of a list of the scene, refused when there are more than `cap` (checked
/// before any is read).
std::vector<JsonNode> capped_elements(const JsonNode& list, std::size_t min_count, std::size_t cap,
                                      const char* what) {
    std::vector<JsonNode> nodes = list.elements(min_count);
    if (nodes.size() > cap)
        list.fail(std::to_string(nodes.size()) + " " + what + ", more than the " + std::to_string(cap) +
                  " a scene may have");
    return nodes;
}

/// The key for the files a scene names: the same file reached by two spellings (beside the
/// scene and through the assets folder, or through a link) is read once.
fs::path file_key(const fs::path& path) {
    std::error_code ec;
    fs::path canonical = fs::canonical(path, ec);
    return ec ? path.lexically_normal() : canonical;
}

/// Runs `load` and puts the scene's key in front of any error it throws: an error in a mesh
/// or texture file said which file but not which entry of the scene named it.
template <class Load>
auto named_by(const JsonNode& key, Load&& load) {
    try {
        return load();
    } catch (const Error& e) {
        key.fail(e.what());
    }
}

// ---- the parts of a scene -------------------------------------------------------------

SceneMaterial read_material(const JsonNode& n, const fs::path& folder, const std::string& assets) {
    n.only_keys({"name", "ambient", "diffuse", "specular", "shininess", "texture"});
    SceneMaterial m;
    m.name = n["name"].name();
    m.material.ambient = n["ambient"].rgb(true);
    m.material.diffuse = n["diffuse"].rgb(true);
    m.material.specular = n["specular"].rgb(true);
    m.material.shininess = n["shininess"].number(0.0f, 1e6f);
    if (n.has("texture"))
        m.texture_path = resolve(n["texture"], folder, assets);  // read after every key
    return m;
}

Light read_light(const JsonNode& n) {
    n.only_keys({"name", "position", "color", "intensity", "on"});
    Light light;
    light.name = n["name"].name();
    light.position = n["position"].vec3();
    if (n.has("color")) light.color = n["color"].rgb(false);
    if (n.has("intensity")) light.intensity = n["intensity"].number(0.0f, 1e6f);
    if (n.has("on")) light.on = n["on"].boolean();
    return light;
}

glm::mat4 read_world_to_camera(const JsonNode& n) {
    const auto rows = n.elements();
    if (rows.size() != 3 && rows.size() != 4) n.fail("expected 3 or 4 rows of 4 numbers");
    glm::mat4 m(1.0f);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto row = rows[r].elements();
        if (row.size() != 4) rows[r].fail("expected 4 numbers");
        for (int c = 0; c < 4; ++c) m[c][r] = row[c].number();  // glm: m[column][row]
    }
    if (rows.size() == 4 && glm::row(m, 3) != glm::vec4(0, 0, 0, 1))
        rows[3].fail("the last row of an affine matrix must be [0, 0, 0, 1]");
    // In double: the determinant of a matrix scaled by 1e20 is 1e60, which a float holds as
    // infinity, and the matrix was called singular.
    const double det = glm::determinant(glm::dmat3(glm::mat3(m)));
    if (!(std::abs(det) >= 1e-6))
        n.fail("the 3x3 part is singular (its determinant is " + std::to_string(det) + ")");
    return m;
}

SceneCamera read_camera(const JsonNode& n, int index) {
    n.only_keys({"name", "world_to_camera", "eye", "target", "up", "projection", "fov_y", "focal",
                 "half_height", "near", "far"});
    SceneCamera camera;
    camera.name = n.has("name") ? n["name"].name() : "camera " + std::to_string(index + 1);
    const bool matrix = n.has("world_to_camera");
    const bool look_at = n.has("eye") || n.has("target") || n.has("up");
    if (matrix && look_at) n.fail("give either world_to_camera or eye/target/up, not both");
    if (matrix) {
        camera.world_to_camera = read_world_to_camera(n["world_to_camera"]);
    } else if (n.has("eye")) {
        const glm::vec3 eye = n["eye"].vec3();
        const glm::vec3 target = n["target"].vec3();
        const glm::vec3 up = n.has("up") ? n["up"].vec3() : glm::vec3(0, 1, 0);
        // In double: the distance of an eye 2e19 from its target squares to infinity in float,
        // and the direction came out zero ("up is parallel", or "missing key up" when the
        // scene had none).
        const glm::dvec3 view = glm::dvec3(target) - glm::dvec3(eye);
        if (!(glm::length(view) > 1e-6)) n["target"].fail("the target is at the eye");
        const glm::dvec3 direction = glm::normalize(view);
        if (!(glm::length(glm::cross(direction, glm::normalize(glm::dvec3(up)))) > 1e-6)) {
            if (n.has("up")) n["up"].fail("up is parallel to the direction of view (or zero)");
            n.fail("the direction of view is vertical, parallel to the default up [0, 1, 0]: give \"up\"");
        }
        if (std::isfinite(glm::length(target - eye))) {
            camera.world_to_camera = world_to_camera(look_at_frame(eye, target, up));
        } else {
            // The frame from the direction alone (a target one unit from the origin, so no
            // length overflows), then moved to the eye.
            CameraFrame frame = look_at_frame(glm::vec3(0.0f), glm::vec3(direction), up);
            frame.origin = eye;
            camera.world_to_camera = world_to_camera(frame);
        }
    } else {
        n.fail("missing key \"world_to_camera\" (or \"eye\" and \"target\")");
    }

    Projection& p = camera.projection;
    p.kind = n.has("projection") ? n["projection"].choice<ProjectionKind>() : ProjectionKind::perspective;
    const bool perspective = p.kind == ProjectionKind::perspective;
    for (const char* key : {"fov_y", "focal"})
        if (!perspective && n.has(key)) n[key].fail("only for a perspective camera");
    if (perspective && n.has("half_height"))
        n["half_height"].fail("only for an orthographic camera");
    if (n.has("fov_y") && n.has("focal")) n["focal"].fail("give fov_y or focal, not both");
    if (n.has("fov_y")) {
        const float fov = n["fov_y"].number_above(0.0f);
        if (!(fov < 180.0f)) n["fov_y"].fail("expected degrees between 0 and 180");
        p.focal = 1.0f / std::tan(glm::radians(fov) / 2.0f);
    } else if (n.has("focal")) {
        p.focal = n["focal"].number_above(0.0f);
    } else {
        p.focal = 1.0f / std::tan(glm::radians(60.0f) / 2.0f);
    }
    if (n.has("half_height")) p.half_height = n["half_height"].number_above(0.0f);
    p.near = n.has("near") ? n["near"].number_above(0.0f) : 0.1f;
    p.far = n.has("far") ? n["far"].number() : 100.0f;
    if (!(p.far > p.near)) n["far"].fail("must be greater than near");
    // Each number may be a fine float while the matrix made of them is not: 2·far·near of a
    // far of 3e38 overflows, and a projection of infinities clips every triangle away, so
    // the picture came out black without a word.
    const glm::mat4 m = projection_matrix(p);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r]))
                n.fail("near, far and " + std::string(perspective ? "the field of view" : "half_height") +
                       " give a projection matrix too large for a float (e.g. far 3e38: 2*far*near overflows);"
                       " use a smaller range");
    return camera;
}

// Which faces carry the texture, as the file says; triangle indices are checked against the
// mesh, which is why this is read after it.
void read_textured_faces(const JsonNode& n, int triangles, MeshPreparation& how) {
    if (n.is_string()) {
        how.textured = n.choice({"all", "none"}) == 1 ? TexturedChoice::none : TexturedChoice::all;
    } else if (n.is_object()) {
        n.only_keys({"nearest", "count"});
        how.textured = TexturedChoice::nearest;
        how.textured_near = n["nearest"].vec3();
        // A count above the mesh's triangles takes them all, so --mesh can swap in a small mesh.
        how.textured_count = n["count"].integer(1, 1 << 30);
    } else if (n.is_array()) {
        how.textured = TexturedChoice::listed;
        for (const JsonNode& e : n.elements(1)) how.textured_list.push_back(e.integer(0, triangles - 1));
    } else {
        n.fail(
            "expected \"all\", \"none\", a list of triangle indices or {\"nearest\": [x, y, z], "
            "\"count\": N}");
    }
}

/// The meshes a scene has read, by file (file_key()): each is read once, whatever number of
/// entries name it, and each entry prepares its own copy.
using MeshCache = std::map<fs::path, Mesh>;

SceneObject read_object(const JsonNode& n, int index, const std::vector<SceneMaterial>& materials,
                        const fs::path& folder, const SceneLoadOptions& options, MeshCache& meshes) {
    n.only_keys({"name", "path", "normalize", "radius", "normals", "recompute_normals", "rotation",
                 "translation", "material", "textured_faces"});
    SceneObject object;
    object.name = n.has("name") ? n["name"].name() : "mesh " + std::to_string(index + 1);
    // The path is checked even when --mesh replaces it, so a scene file stays valid on its own.
    object.path = resolve(n["path"], folder, options.assets);
    if (!options.mesh.empty()) object.path = find_asset(options.mesh, options.assets);

    // Every key is read before the mesh is, so a typing mistake is reported first.
    MeshPreparation how;
    if (n.has("normalize")) how.normalization = n["normalize"].choice<Normalization>();
    if (n.has("radius")) {
        if (how.normalization != Normalization::unit_radius)
            n["radius"].fail("only with \"normalize\": \"unit_radius\"");
        how.radius = n["radius"].number_above(0.0f);
    }
    if (n.has("normals")) how.normals = n["normals"].choice<NormalSource>();
    how.recompute_normals = n.has("recompute_normals") && n["recompute_normals"].boolean();
    if (n.has("recompute_normals") && how.normals == NormalSource::faces)
        n["recompute_normals"].fail("only with \"normals\": \"area\" or \"angle\"");
    if (n.has("rotation")) object.rotation = n["rotation"].vec3();
    if (n.has("translation")) object.translation = n["translation"].vec3();
    if (n.has("material")) {
        const std::string wanted = n["material"].name();
        const auto it = std::find_if(materials.begin(), materials.end(),
                                     [&](const SceneMaterial& m) { return m.name == wanted; });
        if (it == materials.end()) n["material"].fail("no material named \"" + wanted + "\"");
        object.material = static_cast<int>(it - materials.begin());
    }

    const fs::path key = file_key(object.path);
    auto cached = meshes.find(key);
    if (cached == meshes.end())
        cached = meshes.emplace(key, named_by(n["path"], [&] { return load_obj(object.path); })).first;
    object.mesh = cached->second;
    if (n.has("textured_faces"))
        read_textured_faces(n["textured_faces"], static_cast<int>(object.mesh.triangles.size()), how);
    prepare_mesh(object.mesh, how);
    object.textured_faces = static_cast<int>(
        std::count_if(object.mesh.triangles.begin(), object.mesh.triangles.end(), carries_texture));
    build_shading_vertices(object.mesh, object.vertices, object.triangle_vertices);
    return object;
}

/// Names must be unique within a list, since they are how the rest of the file refers to them.
/// A hash of the names seen: comparing each with every earlier one made 100,000 lights take
/// 17 s.
template <class T>
void check_unique_names(const std::vector<JsonNode>& nodes, const std::vector<T>& items) {
    std::unordered_map<std::string, std::size_t> first;
    first.reserve(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const auto [it, added] = first.try_emplace(items[i].name, i);
        if (!added)
            nodes[i]["name"].fail("\"" + items[i].name + "\" is already the name of " + nodes[it->second].path());
    }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& name, const fs::path& folder,
                  const SceneLoadOptions& options) {
    const nlohmann::json json = parse_json(text, name);
    const JsonNode root(json, "", name);
    if (!root.is_object()) root.fail("expected a JSON object {...} at the top of the file");
    root.only_keys({"description", "image", "background", "ambient", "shading", "specular",
                    "culling", "interpolation", "texture_filter", "texture_wrap", "materials",
                    "meshes", "lights", "cameras"});

    Scene scene;
    scene.file = name;
    if (root.has("description")) root["description"].text();
    if (root.has("image")) {
        const JsonNode image = root["image"];
        image.only_keys({"width", "height"});
        scene.width = image["width"].integer(1, 16384);
        scene.height = image["height"].integer(1, 16384);
        if (static_cast<long long>(scene.width) * scene.height > max_render_pixels)
            image.fail(std::to_string(scene.width) + "x" + std::to_string(scene.height) +
                       " is more than the " + std::to_string(max_render_pixels) +
                       " pixels (8192x8192) Motor renders");
    }
    if (root.has("background")) scene.background = root["background"].rgb(false);
    if (root.has("ambient")) scene.lighting.ambient = root["ambient"].rgb(false);
    if (root.has("shading")) scene.shading = root["shading"].choice<ShadingMode>();
    if (root.has("specular")) scene.specular = root["specular"].choice<SpecularModel>();
    if (root.has("culling")) scene.cull = root["culling"].choice<CullMode>();
    if (root.has("interpolation")) scene.interpolation = root["interpolation"].choice<Interpolation>();
    if (root.has("texture_filter")) scene.sampler.filter = root["texture_filter"].choice<Filter>();
    if (root.has("texture_wrap")) scene.sampler.wrap = root["texture_wrap"].choice<Wrap>();

    // The cheap checks first (lights, cameras), so a mistake there is found before any file is
    // read.
    if (root.has("lights")) {
        const auto nodes = capped_elements(root["lights"], 0, max_scene_lights, "lights");
        for (const JsonNode& n : nodes) scene.lighting.lights.push_back(read_light(n));
        check_unique_names(nodes, scene.lighting.lights);
    }
    const auto camera_nodes = capped_elements(root["cameras"], 1, max_scene_cameras, "cameras");
    for (std::size_t i = 0; i < camera_nodes.size(); ++i)
        scene.cameras.push_back(read_camera(camera_nodes[i], static_cast<int>(i)));

    const auto material_nodes = capped_elements(root["materials"], 1, max_scene_materials, "materials");
    for (const JsonNode& n : material_nodes)
        scene.materials.push_back(read_material(n, folder, options.assets));
    check_unique_names(material_nodes, scene.materials);

    const auto mesh_nodes = capped_elements(root["meshes"], 1, max_scene_meshes, "meshes");
    MeshCache meshes;
    std::size_t triangles = 0;
    for (std::size_t i = 0; i < mesh_nodes.size(); ++i) {
        scene.objects.push_back(
            read_object(mesh_nodes[i], static_cast<int>(i), scene.materials, folder, options, meshes));
        // Every entry holds its own prepared copy, so the copies are what is bounded.
        triangles += scene.objects.back().mesh.triangles.size();
        if (triangles > max_scene_triangles)
            mesh_nodes[i].fail("the meshes so far have " + std::to_string(triangles) + " triangles, more than the " +
                               std::to_string(max_scene_triangles) + " a scene may have");
    }

    // Each texture file is read once and shared by every material that names it.
    std::map<fs::path, std::shared_ptr<const Texture>> textures;
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        SceneMaterial& m = scene.materials[i];
        if (m.texture_path.empty()) continue;
        std::shared_ptr<const Texture>& shared = textures[file_key(m.texture_path)];
        if (!shared)
            shared = named_by(material_nodes[i]["texture"],
                              [&] { return std::make_shared<const Texture>(load_texture(m.texture_path)); });
        m.texture = shared;
    }
    return scene;
}

Scene load_scene(const fs::path& file, const SceneLoadOptions& options) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec && status.type() != fs::file_type::not_found)
        throw Error(file.string(), "cannot be examined: " + ec.message());  // a symbolic link loop
    if (!fs::exists(status)) throw Error(file.string(), "scene file not found");
    if (fs::is_directory(status)) throw Error(file.string(), "is a folder, not a scene file");
    // Checked before the file is opened: reading a FIFO blocks for ever, /dev/zero never ends.
    if (!fs::is_regular_file(status)) throw Error(file.string(), "is not a regular file");
    if (const std::uintmax_t size = fs::file_size(file, ec); !ec && size > max_scene_file_bytes)
        throw Error(file.string(), "is " + std::to_string(size) + " bytes, more than the " +
                                       std::to_string(max_scene_file_bytes) + " a scene file may have");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string(), std::string("cannot be read: ") + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw Error(file.string(), std::string("cannot be read: ") + std::strerror(errno));
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    return parse_scene(text.str(), file.string(), folder, options);
}

Light* find_light(Scene& scene, const std::string& name) {
    for (Light& light : scene.lighting.lights)
        if (light.name == name) return &light;
    return nullptr;
}

}  // namespace motor
