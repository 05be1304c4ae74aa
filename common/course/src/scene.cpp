#include "motor/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_access.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <nlohmann/json.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/obj.hpp"

namespace motor {

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

// ---- reading JSON values, each error naming its path in the file ---------------------

/// A JSON value together with where it is in the file ("lights[1].color"), so that every
/// complaint about it can say so.
class Node {
public:
    Node(const Json& value, std::string path, const std::string& file)
        : value_(value), path_(std::move(path)), file_(file) {}

    /// Throws the error "file: path: message".
    [[noreturn]] void fail(const std::string& message) const {
        throw Error(file_, path_.empty() ? message : path_ + ": " + message);
    }

    const std::string& path() const { return path_; }

    bool has(const char* key) const { return value_.is_object() && value_.contains(key); }

    /// The member `key`, which must be there.
    Node operator[](const char* key) const {
        expect_object();
        if (!value_.contains(key)) fail(std::string("missing key \"") + key + "\"");
        return {value_.at(key), path_.empty() ? key : path_ + "." + key, file_};
    }

    /// An object whose keys are all among `known`; anything else is a typing mistake.
    void only_keys(std::initializer_list<const char*> known) const {
        expect_object();
        for (const auto& item : value_.items()) {
            // Not a structured binding: clang 14 cannot capture one in the lambda below.
            const std::string& key = item.key();
            if (std::find_if(known.begin(), known.end(), [&](const char* k) { return key == k; }) !=
                known.end())
                continue;
            std::string list;
            for (const char* k : known) list.append(list.empty() ? "" : ", ").append(k);
            Node(value_, path_.empty() ? key : path_ + "." + key, file_)
                .fail("unknown key (known here: " + list + ")");
        }
    }

    /// The elements of an array, at least `min_count` of them.
    std::vector<Node> elements(std::size_t min_count = 0) const {
        if (!value_.is_array()) fail("expected a list [...]");
        if (value_.size() < min_count)
            fail("expected at least " + std::to_string(min_count) + " element" +
                 (min_count == 1 ? "" : "s"));
        std::vector<Node> out;
        for (std::size_t i = 0; i < value_.size(); ++i)
            out.emplace_back(value_[i], path_ + "[" + std::to_string(i) + "]", file_);
        return out;
    }

    bool is_array() const { return value_.is_array(); }
    bool is_string() const { return value_.is_string(); }
    bool is_object() const { return value_.is_object(); }

    /// A number that is finite as a float (JSON's 1e39 is a fine double but an infinite float).
    float number() const {
        if (!value_.is_number()) fail("expected a number, got " + shown());
        const double d = value_.get<double>();
        const float f = static_cast<float>(d);
        if (!std::isfinite(d) || !std::isfinite(f))
            fail("expected a finite number, got " + shown());
        return f;
    }

    /// A number in [lo, hi].
    float number(float lo, float hi) const {
        const float f = number();
        if (f < lo || f > hi)
            fail("expected a number from " + fmt(lo) + " to " + fmt(hi) + ", got " + shown());
        return f;
    }

    /// A number greater than `lo`.
    float number_above(float lo) const {
        const float f = number();
        if (!(f > lo)) fail("expected a number greater than " + fmt(lo) + ", got " + shown());
        return f;
    }

    /// A whole number in [lo, hi].
    int integer(long long lo, long long hi) const {
        const bool whole = value_.is_number_integer() ||
                           (value_.is_number_float() && std::isfinite(value_.get<double>()) &&
                            value_.get<double>() == std::floor(value_.get<double>()));
        const double d = value_.is_number() ? value_.get<double>() : 0.0;
        if (!whole || d < static_cast<double>(lo) || d > static_cast<double>(hi))
            fail("expected a whole number from " + std::to_string(lo) + " to " +
                 std::to_string(hi) + ", got " + shown());
        return static_cast<int>(d);
    }

    bool boolean() const {
        if (!value_.is_boolean()) fail("expected true or false, got " + shown());
        return value_.get<bool>();
    }

    std::string text() const {
        if (!value_.is_string()) fail("expected a string, got " + shown());
        return value_.get<std::string>();
    }

    /// A string that is not empty.
    std::string name() const {
        std::string s = text();
        if (s.empty()) fail("expected a name, got an empty string");
        return s;
    }

    /// One of `choices`, returned as its position in the list.
    int choice(std::initializer_list<const char*> choices) const {
        const std::string s = value_.is_string() ? value_.get<std::string>() : "";
        int i = 0;
        for (const char* c : choices) {
            if (value_.is_string() && s == c) return i;
            ++i;
        }
        std::string list;
        for (const char* c : choices) list.append(list.empty() ? "" : "|").append(c);
        fail("expected " + list + ", got " + shown());
    }

    /// Exactly three numbers.
    glm::vec3 vec3() const {
        if (!value_.is_array() || value_.size() != 3) fail("expected 3 numbers, got " + shown());
        const auto e = elements();
        return {e[0].number(), e[1].number(), e[2].number()};
    }

    /// Three numbers from 0 to 10⁶ (an RGB colour or coefficient); `one_allowed` also takes a single
    /// number for a grey (R = G = B).
    glm::vec3 rgb(bool one_allowed) const {
        glm::vec3 v;
        if (one_allowed && value_.is_number()) {
            v = glm::vec3(number());
        } else if (value_.is_array() && value_.size() == 3 && value_[0].is_number() &&
                   value_[1].is_number() && value_[2].is_number()) {
            v = vec3();
        } else {
            fail(std::string(one_allowed ? "expected 3 numbers or one" : "expected 3 numbers") +
                 ", got " + shown());
        }
        if (v.r < 0.0f || v.g < 0.0f || v.b < 0.0f) fail("expected numbers >= 0, got " + shown());
        // Capped like intensity and shininess, so that no product of the illumination model
        // (coefficient × colour × intensity, summed over the lights) can overflow a float:
        // an infinity there meets a zero (a black texel, a vanished highlight) and makes NaN.
        if (v.r > 1e6f || v.g > 1e6f || v.b > 1e6f) fail("expected numbers up to 1e6, got " + shown());
        return v;
    }

private:
    void expect_object() const {
        if (!value_.is_object()) fail("expected an object {...}, got " + shown());
    }

    /// The value as the file wrote it, cut short when long.
    std::string shown() const {
        std::string s = value_.dump();
        if (s.size() > 40) s = s.substr(0, 37) + "...";
        return s;
    }

    static std::string fmt(float v) {
        std::ostringstream out;
        out << v;
        return out.str();
    }

    const Json& value_;
    std::string path_;
    const std::string& file_;
};

/// How deep lists and objects may nest. A scene file needs 5 levels (cameras[0].world_to_camera
/// rows); nlohmann's dump(), which error messages use, recurses once per level, so a file
/// of 100,000 '[' overflowed the stack before this limit (found by probing past the fuzzer's
/// input size: tests/fuzz/README.md).
constexpr int max_json_depth = 64;

/// Parses JSON text, refusing what nlohmann would silently accept: a key given twice in one
/// object (the first value would be lost without a word), and nesting deeper than
/// max_json_depth.
Json parse_json(const std::string& text, const std::string& file) {
    struct Frame {
        bool array = false;
        int index = -1;
        std::string key;
        std::set<std::string> keys;
    };
    std::vector<Frame> frames;
    std::string duplicate;  // path of the first repeated key
    auto path_of = [&](const std::string& last) {
        std::string path;
        for (std::size_t i = 0; i + 1 < frames.size(); ++i)
            path += frames[i].array ? "[" + std::to_string(frames[i].index) + "]"
                                    : (path.empty() ? "" : ".") + frames[i].key;
        return path + (path.empty() ? "" : ".") + last;
    };
    const Json::parser_callback_t watch = [&](int, Json::parse_event_t event, Json& parsed) {
        using E = Json::parse_event_t;
        const bool in_array = !frames.empty() && frames.back().array;
        switch (event) {
            case E::object_start:
            case E::array_start:
                if (in_array) ++frames.back().index;
                if (frames.size() >= static_cast<std::size_t>(max_json_depth))
                    throw Error(file, "lists and objects nested more than " +
                                          std::to_string(max_json_depth) + " deep");
                frames.push_back({event == E::array_start, -1, "", {}});
                break;
            case E::object_end:
            case E::array_end:
                if (!frames.empty()) frames.pop_back();
                break;
            case E::key: {
                const std::string key = parsed.get<std::string>();
                frames.back().key = key;
                if (!frames.back().keys.insert(key).second && duplicate.empty())
                    duplicate = path_of(key);
                break;
            }
            case E::value:
                if (in_array) ++frames.back().index;
                break;
        }
        return true;
    };
    try {
        Json j = Json::parse(text, watch);
        if (!duplicate.empty()) throw Error(file, duplicate + ": key given twice");
        return j;
    } catch (const Json::parse_error& e) {
        // nlohmann's text starts "[json.exception.parse_error.101] parse error at line L,
        // column C: "; the line goes into the error's place, the rest is kept.
        std::string message = e.what();
        if (const auto colon = message.find(": "); colon != std::string::npos)
            message = message.substr(colon + 2);
        const std::size_t end = std::min<std::size_t>(e.byte, text.size());
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + end, '\n'));
        throw Error(file, line, "not valid JSON: " + message);
    } catch (const Json::exception& e) {
        // A number too large even for a double (1e999): nlohmann refuses it here.
        std::string message = e.what();
        if (const auto bracket = message.find("] "); bracket != std::string::npos)
            message = message.substr(bracket + 2);
        throw Error(file, "not valid JSON: " + message);
    }
}

// ---- files named in the scene ---------------------------------------------------------

/// A path written in the scene file: beside the scene file first, then in the assets folder.
fs::path resolve(const Node& node, const fs::path& folder, const std::string& assets) {
    const std::string written = node.name();
    const fs::path p(written);
    std::error_code ec;
    if (p.is_absolute()) {
        if (fs::exists(p, ec)) return p;
        node.fail("file not found: " + written);
    }
    if (fs::exists(folder / p, ec)) return folder / p;
    if (fs::exists(asset_root(assets) / p, ec)) return asset_root(assets) / p;
    node.fail("file not found: " + written + " (looked in " + folder.string() + " and " +
              asset_root(assets).string() + ")");
}

// ---- the parts of a scene -------------------------------------------------------------

SceneMaterial read_material(const Node& n, const fs::path& folder, const std::string& assets) {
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

Light read_light(const Node& n) {
    n.only_keys({"name", "position", "color", "intensity", "on"});
    Light light;
    light.name = n["name"].name();
    light.position = n["position"].vec3();
    if (n.has("color")) light.color = n["color"].rgb(false);
    if (n.has("intensity")) light.intensity = n["intensity"].number(0.0f, 1e6f);
    if (n.has("on")) light.on = n["on"].boolean();
    return light;
}

glm::mat4 read_world_to_camera(const Node& n) {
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
    const float det = glm::determinant(glm::mat3(m));
    if (!std::isfinite(det) || std::abs(det) < 1e-6f)
        n.fail("the 3x3 part is singular (its determinant is " + std::to_string(det) + ")");
    return m;
}

SceneCamera read_camera(const Node& n, int index) {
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
        const glm::vec3 view = target - eye;
        if (!(glm::length(view) > 1e-6f)) n["target"].fail("the target is at the eye");
        if (!(glm::length(glm::cross(glm::normalize(view), up)) > 1e-6f))
            n["up"].fail("up is parallel to the direction of view (or zero)");
        camera.world_to_camera = world_to_camera(look_at_frame(eye, target, up));
    } else {
        n.fail("missing key \"world_to_camera\" (or \"eye\" and \"target\")");
    }

    Projection& p = camera.projection;
    p.kind = n.has("projection") && n["projection"].choice({"perspective", "orthographic"}) == 1
                 ? ProjectionKind::orthographic
                 : ProjectionKind::perspective;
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

/// Gives every corner its own face's normal, so each face is shaded as the plane it is.
/// Faces with the same normal share one entry (a cube's two triangles of one side), so
/// their common corners stay one vertex.
void use_face_normals(Mesh& mesh) {
    const std::vector<glm::vec3> per_face = face_normals(mesh);
    mesh.normals.clear();
    std::map<std::array<float, 3>, int> index_of;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 n = per_face[t];
        const auto [it, added] =
            index_of.try_emplace({n.x, n.y, n.z}, static_cast<int>(mesh.normals.size()));
        if (added) mesh.normals.push_back(n);
        for (Corner& c : mesh.triangles[t].corners) c.normal = it->second;
    }
}

/// Chooses the faces that carry the texture: they keep (or get planar) uvs; every other
/// face loses its uvs, so the renderer never samples it.
void choose_textured_faces(const Node& n, Mesh& mesh) {
    const int count = static_cast<int>(mesh.triangles.size());
    std::vector<int> faces;
    if (n.is_string()) {
        if (n.choice({"all", "none"}) == 1) {
            for (Triangle& t : mesh.triangles)
                for (Corner& c : t.corners) c.uv = -1;
            return;
        }
        for (int t = 0; t < count; ++t) faces.push_back(t);
    } else if (n.is_object()) {
        n.only_keys({"nearest", "count"});
        // A count above the mesh's triangles takes them all, so --mesh can swap in a small mesh.
        faces = faces_nearest(mesh, n["nearest"].vec3(), n["count"].integer(1, 1 << 30));
    } else if (n.is_array()) {
        for (const Node& e : n.elements(1)) faces.push_back(e.integer(0, count - 1));
    } else {
        n.fail(
            "expected \"all\", \"none\", a list of triangle indices or {\"nearest\": [x, y, z], "
            "\"count\": N}");
    }

    std::vector<char> chosen(mesh.triangles.size(), 0);
    for (int f : faces) chosen[static_cast<std::size_t>(f)] = 1;
    bool all_have_uvs = true;
    for (int f : faces) all_have_uvs = all_have_uvs && carries_texture(mesh.triangles[f]);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (!chosen[t])
            for (Corner& c : mesh.triangles[t].corners) c.uv = -1;
    if (!all_have_uvs) generate_planar_uvs(mesh, faces);
}

SceneObject read_object(const Node& n, int index, const std::vector<SceneMaterial>& materials,
                        const fs::path& folder, const SceneLoadOptions& options) {
    n.only_keys({"name", "path", "normalize", "radius", "normals", "recompute_normals", "rotation",
                 "translation", "material", "textured_faces"});
    SceneObject object;
    object.name = n.has("name") ? n["name"].name() : "mesh " + std::to_string(index + 1);
    // The path is checked even when --mesh replaces it, so a scene file stays valid on its own.
    object.path = resolve(n["path"], folder, options.assets);
    if (!options.mesh.empty()) object.path = find_asset(options.mesh, options.assets);

    // Every key is read before the mesh is, so a typing mistake is reported first.
    const bool unit = n.has("normalize") && n["normalize"].choice({"none", "unit_radius"}) == 1;
    float radius = 1.0f;
    if (n.has("radius")) {
        if (!unit) n["radius"].fail("only with \"normalize\": \"unit_radius\"");
        radius = n["radius"].number_above(0.0f);
    }
    const int normals = n.has("normals") ? n["normals"].choice({"area", "angle", "faces"}) : 0;
    const bool recompute = n.has("recompute_normals") && n["recompute_normals"].boolean();
    if (n.has("recompute_normals") && normals == 2)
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

    object.mesh = load_obj(object.path);
    if (unit) normalize_to_unit_radius(object.mesh, radius);
    if (normals == 2)
        use_face_normals(object.mesh);
    else
        ensure_vertex_normals(
            object.mesh, normals == 1 ? NormalWeighting::angle : NormalWeighting::area, recompute);
    if (n.has("textured_faces")) choose_textured_faces(n["textured_faces"], object.mesh);
    object.textured_faces = static_cast<int>(
        std::count_if(object.mesh.triangles.begin(), object.mesh.triangles.end(), carries_texture));
    build_shading_vertices(object.mesh, object.vertices, object.triangle_vertices);
    return object;
}

/// Names must be unique within a list, since they are how the rest of the file refers to them.
template <class T>
void check_unique_names(const std::vector<Node>& nodes, const std::vector<T>& items) {
    for (std::size_t i = 0; i < items.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (items[i].name == items[j].name)
                nodes[i]["name"].fail("\"" + items[i].name + "\" is already the name of " +
                                      nodes[j].path());
}

}  // namespace

void build_shading_vertices(const Mesh& mesh, std::vector<ShadingVertex>& vertices,
                            std::vector<std::array<int, 3>>& triangle_vertices) {
    // BEGIN SOLUTION chapter-08
    vertices.clear();
    triangle_vertices.assign(mesh.triangles.size(), {0, 0, 0});
    // Usually a position has one normal; a map finds the rare other pairs (a cube's corners).
    std::vector<int> first(mesh.positions.size(), -1);  // the first vertex made for a position
    std::map<std::pair<int, int>, int> others;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Corner& c = mesh.triangles[t].corners[k];
            const ShadingVertex v{c.position, c.normal};
            int& f = first[static_cast<std::size_t>(c.position)];
            int id;
            if (f < 0) {
                f = id = static_cast<int>(vertices.size());
                vertices.push_back(v);
            } else if (vertices[static_cast<std::size_t>(f)] == v) {
                id = f;
            } else {
                const auto [it, added] =
                    others.try_emplace({v.position, v.normal}, static_cast<int>(vertices.size()));
                if (added) vertices.push_back(v);
                id = it->second;
            }
            triangle_vertices[t][k] = id;
        }
    // END SOLUTION
}

Scene parse_scene(const std::string& text, const std::string& name, const fs::path& folder,
                  const SceneLoadOptions& options) {
    const Json json = parse_json(text, name);
    const Node root(json, "", name);
    if (!root.is_object()) root.fail("expected a JSON object {...} at the top of the file");
    root.only_keys({"description", "image", "background", "ambient", "shading", "specular",
                    "culling", "interpolation", "texture_filter", "texture_wrap", "materials",
                    "meshes", "lights", "cameras"});

    Scene scene;
    scene.file = name;
    if (root.has("description")) root["description"].text();
    if (root.has("image")) {
        const Node image = root["image"];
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
    if (root.has("shading")) {
        constexpr ShadingMode modes[] = {ShadingMode::flat, ShadingMode::gouraud,
                                         ShadingMode::phong};
        scene.shading = modes[root["shading"].choice({"flat", "gouraud", "phong"})];
    }
    if (root.has("specular"))
        scene.specular = root["specular"].choice({"phong", "blinn_phong"}) == 1
                             ? SpecularModel::blinn_phong
                             : SpecularModel::phong;
    if (root.has("culling"))
        scene.cull =
            root["culling"].choice({"none", "back"}) == 1 ? CullMode::back : CullMode::none;
    if (root.has("interpolation"))
        scene.interpolation = root["interpolation"].choice({"perspective", "affine"}) == 1
                                  ? Interpolation::affine
                                  : Interpolation::perspective;
    if (root.has("texture_filter"))
        scene.sampler.filter = root["texture_filter"].choice({"nearest", "bilinear"}) == 1
                                   ? Filter::bilinear
                                   : Filter::nearest;
    if (root.has("texture_wrap"))
        scene.sampler.wrap =
            root["texture_wrap"].choice({"repeat", "clamp"}) == 1 ? Wrap::clamp : Wrap::repeat;

    // The cheap checks first (lights, cameras), so a mistake there is found before any file is
    // read.
    if (root.has("lights")) {
        const auto nodes = root["lights"].elements();
        for (const Node& n : nodes) scene.lighting.lights.push_back(read_light(n));
        check_unique_names(nodes, scene.lighting.lights);
    }
    const auto camera_nodes = root["cameras"].elements(1);
    for (std::size_t i = 0; i < camera_nodes.size(); ++i)
        scene.cameras.push_back(read_camera(camera_nodes[i], static_cast<int>(i)));

    const auto material_nodes = root["materials"].elements(1);
    for (const Node& n : material_nodes)
        scene.materials.push_back(read_material(n, folder, options.assets));
    check_unique_names(material_nodes, scene.materials);

    const auto mesh_nodes = root["meshes"].elements(1);
    for (std::size_t i = 0; i < mesh_nodes.size(); ++i)
        scene.objects.push_back(
            read_object(mesh_nodes[i], static_cast<int>(i), scene.materials, folder, options));

    for (SceneMaterial& m : scene.materials)
        if (!m.texture_path.empty()) m.texture = load_texture(m.texture_path);
    return scene;
}

Scene load_scene(const fs::path& file, const SceneLoadOptions& options) {
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (!fs::exists(status)) throw Error(file.string(), "scene file not found");
    if (fs::is_directory(status)) throw Error(file.string(), "is a folder, not a scene file");
    // Checked before the file is opened: reading a FIFO blocks for ever, /dev/zero never ends.
    if (!fs::is_regular_file(status)) throw Error(file.string(), "is not a regular file");
    if (const std::uintmax_t size = fs::file_size(file, ec); !ec && size > max_scene_file_bytes)
        throw Error(file.string(), "is " + std::to_string(size) + " bytes, more than the " +
                                       std::to_string(max_scene_file_bytes) + " a scene file may have");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string(), "cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    return parse_scene(text.str(), file.string(), folder, options);
}

Light* find_light(Scene& scene, const std::string& name) {
    for (Light& light : scene.lighting.lights)
        if (light.name == name) return &light;
    return nullptr;
}

View initial_view(const Scene& scene) {
    View view;
    for (const Light& light : scene.lighting.lights)
        if (light.name == "blue") view.blue_on = light.on;
    return view;
}

// [press_keys]
void press_keys(View& view, const std::string& keys, const Scene& scene) {
    // BEGIN SOLUTION chapter-08
    const int cameras = static_cast<int>(scene.cameras.size());
    const bool has_blue = std::any_of(scene.lighting.lights.begin(), scene.lighting.lights.end(),
                                      [](const Light& l) { return l.name == "blue"; });
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const char key = keys[i];
        const std::string where = "key " + std::to_string(i + 1) + " of \"" + keys + "\"";
        if (key >= '1' && key <= '3') {
            const int camera = key - '1';
            if (camera >= cameras)
                throw Error(scene.file, where + ": the scene has no camera " + std::string(1, key) +
                                            " (it has " + std::to_string(cameras) + ")");
            view.camera = camera;
        } else if (key == 'R' || key == 'r') {
            // The angle is kept and the matrix rebuilt from it, so presses do not pile up
            // rounding errors in the vertices (the report turned its vertex array in place).
            view.turn_y += key_turn_degrees;
        } else if (key == 'B' || key == 'b') {
            if (!has_blue)
                throw Error(scene.file, where + ": the scene has no light named \"blue\"");
            view.blue_on = !view.blue_on;
        } else {
            const std::string shown = key >= 32 && key < 127 ? "'" + std::string(1, key) + "'"
                                                             : "byte " + std::to_string(key & 0xff);
            throw Error("", where + ": unknown key " + shown + " (the keys are 1, 2, 3, R and B)");
        }
    }
    // END SOLUTION
}

void apply_view(Scene& scene, const View& view) {
    // BEGIN SOLUTION chapter-08
    for (SceneObject& object : scene.objects) object.turn_y = view.turn_y;
    if (Light* blue = find_light(scene, "blue")) blue->on = view.blue_on;
    // END SOLUTION
}
// [press_keys]

}  // namespace motor
