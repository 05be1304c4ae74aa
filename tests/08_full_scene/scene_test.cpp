// Scene files: the committed scenes hold the report's and the benchmark's numbers exactly,
// and every mistake in a scene file is reported by its path in the file.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "motor/camera.hpp"
#include "motor/controls.hpp"
#include "motor/error.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/report.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

using motor::test::asset;

motor::Scene load(const std::string& relative, const motor::SceneLoadOptions& options = {}) {
    return motor::load_scene(asset(relative), options);
}

void expect_same_material(const motor::Material& a, const motor::Material& b) {
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.shininess, b.shininess);
}

void expect_same_lighting(const motor::Lighting& a, const motor::Lighting& b) {
    EXPECT_EQ(a.ambient, b.ambient);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_EQ(a.lights[i].name, b.lights[i].name);
        EXPECT_EQ(a.lights[i].position, b.lights[i].position);
        EXPECT_EQ(a.lights[i].color, b.lights[i].color);
        EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity);
        EXPECT_EQ(a.lights[i].on, b.lights[i].on);
    }
}

/// The focal length of a 60° vertical field of view, f = 1/tan(30°), in double.
const double focal_60 = 1.0 / std::tan(3.14159265358979323846 / 6.0);

}  // namespace

// report.json holds the report's numbers as Motor reads them (chapters 02 and 06): the two
// materials, the two lights, and the three cameras exactly as report_camera() gives them.
TEST(SceneFile, ReportSceneHoldsTheReportsNumbers) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/report.json");
    EXPECT_EQ(scene.width, 400);
    EXPECT_EQ(scene.height, 400);
    EXPECT_EQ(scene.background, glm::vec3(0.0f));
    EXPECT_EQ(scene.shading, motor::ShadingMode::phong);
    ASSERT_EQ(scene.materials.size(), 2u);
    expect_same_material(scene.materials[0].material, motor::report_material(1));
    expect_same_material(scene.materials[1].material, motor::report_material(2));
    EXPECT_NE(scene.materials[0].texture, nullptr);
    EXPECT_NE(scene.materials[1].texture, nullptr);
    expect_same_lighting(scene.lighting, motor::report_lighting());
    ASSERT_EQ(scene.cameras.size(), 3u);
    for (int k = 1; k <= 3; ++k) {
        EXPECT_EQ(scene.cameras[k - 1].world_to_camera, motor::report_camera(k)) << "camera " << k;
        const motor::Projection& p = scene.cameras[k - 1].projection;
        EXPECT_EQ(p.kind, motor::ProjectionKind::perspective);
        EXPECT_NEAR(p.focal, focal_60, 1e-6);
        EXPECT_EQ(p.near, 0.1f);
        EXPECT_EQ(p.far, 100.0f);
    }
    ASSERT_EQ(scene.objects.size(), 1u);
    const motor::SceneObject& bunny = scene.objects[0];
    EXPECT_EQ(bunny.mesh.positions.size(), 1839u);
    EXPECT_EQ(bunny.mesh.triangles.size(), 3674u);
    EXPECT_EQ(bunny.material, 1);  // material 2 by default
    EXPECT_EQ(bunny.textured_faces, 72);
    EXPECT_EQ(bunny.rotation, glm::vec3(0.0f));
    EXPECT_EQ(bunny.translation, glm::vec3(0.0f));

    // And with report.hpp, where the report's scene is stated once: every number of the file
    // is one of its numbers.
    const motor::ReportScene r = motor::report_scene();
    EXPECT_EQ(scene.width, r.width);
    EXPECT_EQ(scene.height, r.height);
    EXPECT_EQ(scene.background, r.background);
    EXPECT_EQ(static_cast<int>(scene.cameras.size()), r.camera_count);
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        const motor::Projection& p = scene.cameras[i].projection;
        // Through perspective_fov(), at run time like the scene's: a constant the compiler folds
        // may round tan() differently in the last bit.
        EXPECT_EQ(p.focal, motor::perspective_fov(r.fovy_degrees, 1.0f, r.near, r.far).focal) << "camera " << i + 1;
        EXPECT_EQ(p.near, r.near) << "camera " << i + 1;
        EXPECT_EQ(p.far, r.far) << "camera " << i + 1;
    }
    ASSERT_EQ(scene.materials.size(), r.materials.size());
    for (std::size_t i = 0; i < r.materials.size(); ++i) {
        const motor::SceneMaterial& m = scene.materials[i];
        const motor::ReportMaterial& want = r.materials[i];
        EXPECT_EQ(m.name, want.name);
        EXPECT_EQ(m.material.ambient, glm::vec3(want.ambient));
        EXPECT_EQ(m.material.diffuse, glm::vec3(want.diffuse));
        EXPECT_EQ(m.material.specular, glm::vec3(want.specular));
        EXPECT_EQ(m.material.shininess, want.shininess);
        EXPECT_TRUE(m.texture_path.string().ends_with(std::string(want.texture))) << m.texture_path;
    }
    EXPECT_EQ(bunny.material, r.bunny_material - 1);
    // Cameras 1 and 3 exactly as printed; camera 2 as intended (chapter 02), from the same numbers.
    for (int k : {1, 3}) {
        const motor::ReportCamera& c = r.cameras[static_cast<std::size_t>(k - 1)];
        for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col)
                EXPECT_EQ(scene.cameras[k - 1].world_to_camera[col][row], c.rows[row][col]) << "camera " << k;
            EXPECT_EQ(scene.cameras[k - 1].world_to_camera[3][row], c.translation[row]) << "camera " << k;
        }
    }
    EXPECT_EQ(glm::vec3(scene.cameras[1].world_to_camera[3]), r.camera2_translation);
    EXPECT_NEAR(scene.cameras[1].world_to_camera[2][0], std::sin(glm::radians(double(r.camera2_degrees))), 1e-7);
    EXPECT_EQ(scene.lighting.ambient, r.ambient);
    for (std::size_t i = 0; i < r.lights.size(); ++i) {
        EXPECT_EQ(scene.lighting.lights[i].name, r.lights[i].name);
        EXPECT_EQ(scene.lighting.lights[i].position, r.lights[i].position);
        EXPECT_EQ(scene.lighting.lights[i].color, r.lights[i].color);
        EXPECT_EQ(scene.lighting.lights[i].on, r.lights[i].starts_on);
    }
    EXPECT_EQ(bunny.textured_faces, r.textured_faces);
    EXPECT_EQ(motor::key_turn_degrees, r.rotation_step_degrees);
    EXPECT_EQ(bunny.path.filename(), std::filesystem::path(r.mesh).filename());
}

// The 72 textured faces are chapter 07's patch: the faces nearest to the bunny's vertex
// nearest to camera 1's eye, found here again from the mesh file; every other face has no uv.
TEST(SceneFile, ReportTexturePatchIsTheFacesNearestCameraOne) {
    motor::test::points(2);
    const motor::Scene scene = load("scenes/report.json");
    motor::Mesh bunny = motor::load_obj(asset("meshes/bunny.obj"));
    motor::normalize_to_unit_radius(bunny, 1.0f);
    const glm::vec3 eye = motor::frame_of(motor::report_camera(1)).origin;
    const std::vector<int> expected =
        motor::faces_nearest(bunny, motor::nearest_position(bunny, eye), 72);
    const std::set<int> want(expected.begin(), expected.end());
    std::set<int> got;
    const motor::Mesh& mesh = scene.objects[0].mesh;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (motor::carries_texture(mesh.triangles[t]))
            got.insert(static_cast<int>(t));
        else
            for (const motor::Corner& c : mesh.triangles[t].corners) EXPECT_EQ(c.uv, -1);
    EXPECT_EQ(got, want);
    for (int t : got)
        for (const motor::Corner& c : mesh.triangles[t].corners) {
            const glm::vec2 uv = mesh.uvs[c.uv];
            EXPECT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1);
        }
}

// bench.json is the benchmark scene of DESIGN.md, number for number.
TEST(SceneFile, BenchSceneIsTheDesignScene) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/bench.json");
    ASSERT_EQ(scene.cameras.size(), 1u);
    EXPECT_EQ(scene.cameras[0].world_to_camera,
              glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.5f)));
    const motor::Projection& p = scene.cameras[0].projection;
    EXPECT_EQ(p.kind, motor::ProjectionKind::perspective);
    EXPECT_NEAR(p.focal, focal_60, 1e-6);
    EXPECT_EQ(p.near, 0.1f);
    EXPECT_EQ(p.far, 100.0f);
    EXPECT_EQ(scene.shading, motor::ShadingMode::phong);
    EXPECT_EQ(scene.specular, motor::SpecularModel::phong);
    EXPECT_EQ(scene.cull, motor::CullMode::none);
    EXPECT_EQ(scene.interpolation, motor::Interpolation::perspective);
    EXPECT_EQ(scene.background, glm::vec3(0.0f));
    ASSERT_EQ(scene.materials.size(), 1u);
    const motor::Material m = scene.materials[0].material;
    EXPECT_EQ(m.ambient, glm::vec3(0.23125f));
    EXPECT_EQ(m.diffuse, glm::vec3(0.2775f));
    EXPECT_EQ(m.specular, glm::vec3(0.773911f));
    EXPECT_EQ(m.shininess, 89.6f);
    EXPECT_EQ(scene.materials[0].texture, nullptr);
    EXPECT_EQ(scene.lighting.ambient, glm::vec3(1.0f));
    ASSERT_EQ(scene.lighting.lights.size(), 2u);
    EXPECT_EQ(scene.lighting.lights[0].position, glm::vec3(2, 2, 2));
    EXPECT_EQ(scene.lighting.lights[0].color * scene.lighting.lights[0].intensity,
              glm::vec3(1, 1, 1));
    EXPECT_EQ(scene.lighting.lights[1].position, glm::vec3(-2, 0, 1));
    EXPECT_EQ(scene.lighting.lights[1].color * scene.lighting.lights[1].intensity,
              glm::vec3(0, 0, 1));
    EXPECT_TRUE(scene.lighting.lights[0].on && scene.lighting.lights[1].on);

    // The mesh: bounding-box centre at the origin, farthest vertex at 1 (checked in double),
    // no rotation, area-weighted vertex normals, no textured face.
    ASSERT_EQ(scene.objects.size(), 1u);
    const motor::SceneObject& o = scene.objects[0];
    EXPECT_EQ(o.rotation, glm::vec3(0.0f));
    EXPECT_EQ(o.translation, glm::vec3(0.0f));
    EXPECT_EQ(o.textured_faces, 0);
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const glm::vec3& q : o.mesh.positions)
        lo = glm::min(lo, glm::dvec3(q)), hi = glm::max(hi, glm::dvec3(q));
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double farthest = 0;
    for (const glm::vec3& q : o.mesh.positions)
        farthest = std::max(farthest, glm::length(glm::dvec3(q) - centre));
    EXPECT_NEAR(centre.x, 0.0, 1e-6);
    EXPECT_NEAR(centre.y, 0.0, 1e-6);
    EXPECT_NEAR(centre.z, 0.0, 1e-6);
    EXPECT_NEAR(farthest, 1.0, 1e-6);
    EXPECT_EQ(o.mesh.normals, motor::vertex_normals(o.mesh, motor::NormalWeighting::area));
}

// Gouraud lights each vertex once: the bunny's corners are 1,839 distinct vertices (one
// normal per position); the cube shaded with face normals has 6 faces × 4 corners = 24.
TEST(SceneFile, ShadingVerticesAreTheDistinctPositionNormalPairs) {
    motor::test::points(2);
    const motor::Scene bunny = load("scenes/report.json");
    EXPECT_EQ(bunny.objects[0].vertices.size(), 1839u);
    const motor::Scene cube = load("scenes/cube.json");
    const motor::SceneObject& o = cube.objects[0];
    EXPECT_EQ(o.vertices.size(), 24u);
    std::set<std::pair<int, int>> distinct;
    for (std::size_t t = 0; t < o.mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const motor::Corner& c = o.mesh.triangles[t].corners[k];
            const motor::ShadingVertex& v = o.vertices[o.triangle_vertices[t][k]];
            EXPECT_EQ(v.position, c.position);
            EXPECT_EQ(v.normal, c.normal);
            distinct.insert({c.position, c.normal});
        }
    EXPECT_EQ(distinct.size(), o.vertices.size());
    // Face normals on the cube: each is ±x, ±y or ±z exactly, pointing away from the centre.
    for (const motor::Triangle& t : o.mesh.triangles) {
        const glm::vec3 n = o.mesh.normals[t.corners[0].normal];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
        const auto p = motor::triangle_positions(o.mesh, t);
        EXPECT_GT(glm::dot(n, p[0] + p[1] + p[2]), 0.0f);
    }
    EXPECT_EQ(o.textured_faces, 12);
}

// The keys of report section 8, played in order.
TEST(SceneFile, KeysChangeTheViewInOrder) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/report.json");
    motor::View view = motor::initial_view(scene);
    EXPECT_EQ(view.camera, 0);
    EXPECT_TRUE(view.blue_on);
    motor::press_keys(view, "2RbR3B1r", scene);
    EXPECT_EQ(view.camera, 0);
    EXPECT_EQ(view.turn_y, 90.0f);
    EXPECT_TRUE(view.blue_on);
    motor::press_keys(view, "3B", scene);
    EXPECT_EQ(view.camera, 2);
    EXPECT_FALSE(view.blue_on);
    motor::Scene changed = scene;
    motor::apply_view(changed, view);
    EXPECT_EQ(changed.objects[0].turn_y, 90.0f);
    EXPECT_FALSE(motor::find_light(changed, "blue")->on);
    EXPECT_TRUE(motor::find_light(changed, "white")->on);

    auto message = [&](const std::string& keys, const motor::Scene& s) {
        motor::View v = motor::initial_view(s);
        try {
            motor::press_keys(v, keys, s);
        } catch (const motor::Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("12X3", scene),
              "key 3 of \"12X3\": unknown key 'X' (the keys are 1, 2, 3, R and B)");
    EXPECT_EQ(message(" ", scene),
              "key 1 of \" \": unknown key ' ' (the keys are 1, 2, 3, R and B)");
    const motor::Scene bench = load("scenes/bench.json");
    EXPECT_EQ(message("2", bench),
              bench.file + ": key 1 of \"2\": the scene has no camera 2 (it has 1)");
}

// --mesh: the scene's mesh replaced by another file, everything else as the scene says.
TEST(SceneFile, MeshOverrideReplacesTheMesh) {
    motor::test::points(1);
    const motor::Scene scene = load("scenes/report.json", {"", asset("meshes/cube.obj").string()});
    ASSERT_EQ(scene.objects.size(), 1u);
    EXPECT_EQ(scene.objects[0].mesh.triangles.size(), 12u);
    EXPECT_EQ(scene.objects[0].textured_faces, 12);  // 72 asked for, the cube has 12
    EXPECT_EQ(scene.objects[0].material, 1);
    EXPECT_THROW(load("scenes/report.json", {"", "no/such/mesh.obj"}), motor::Error);
}

namespace {

/// A small valid scene; each bad case changes one thing in it.
const char* base_scene = R"({
  "image": {"width": 64, "height": 48},
  "shading": "gouraud",
  "materials": [{"name": "grey", "ambient": 0.1, "diffuse": [0.5, 0.5, 0.5], "specular": 0.5, "shininess": 16}],
  "meshes": [{"path": "meshes/tetrahedron.obj", "material": "grey", "textured_faces": "none"}],
  "lights": [{"name": "white", "position": [2, 2, 2]}, {"name": "blue", "position": [-2, 0, 1], "color": [0, 0, 1]}],
  "cameras": [{"world_to_camera": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3], [0, 0, 0, 1]], "fov_y": 60}]
})";

/// The message parse_scene gives for `text`, or "no error".
std::string error_of(const std::string& text) {
    try {
        motor::parse_scene(text, "bad.json", asset("scenes"));
    } catch (const motor::Error& e) {
        return e.what();
    }
    return "no error";
}

/// One bad case: at JSON pointer `where`, put `value` (JSON text; "" removes the key).
struct BadCase {
    const char* where;
    const char* value;
    const char* message;
};

std::string with_change(const BadCase& c) {
    nlohmann::json j = nlohmann::json::parse(base_scene);
    const nlohmann::json::json_pointer pointer(c.where);
    if (std::string(c.value).empty())
        j[pointer.parent_pointer()].erase(pointer.back());
    else
        j[pointer] = nlohmann::json::parse(c.value);
    return j.dump(2);
}

}  // namespace

TEST(SceneFile, BaseSceneOfTheErrorTableIsValid) {
    motor::test::points(1);
    EXPECT_EQ(error_of(base_scene), "no error");
    const motor::Scene s = motor::parse_scene(base_scene, "ok.json", asset("scenes"));
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 48);
    EXPECT_EQ(s.shading, motor::ShadingMode::gouraud);
    EXPECT_EQ(s.objects[0].mesh.triangles.size(), 4u);
    EXPECT_EQ(s.lighting.lights[1].color, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.lighting.lights[0].color, glm::vec3(1, 1, 1));  // the default colour
}

// Every mistake names its place in the file, as the reader would look for it.
TEST(SceneFile, EachMistakeIsReportedByItsPath) {
    motor::test::points(4);
    const BadCase cases[] = {
        {"/lights/1/color", "[1, 2]", "bad.json: lights[1].color: expected 3 numbers, got [1,2]"},
        {"/lights/1/color", "\"blue\"",
         "bad.json: lights[1].color: expected 3 numbers, got \"blue\""},
        {"/lights/1/colour", "[0, 0, 1]",
         "bad.json: lights[1].colour: unknown key (known here: name, position, color, intensity, "
         "on)"},
        {"/lights/0/intensity", "-1",
         "bad.json: lights[0].intensity: expected a number from 0 to 1e+06, got -1"},
        {"/lights/0/on", "\"yes\"", "bad.json: lights[0].on: expected true or false, got \"yes\""},
        {"/lights/0/position", "", "bad.json: lights[0]: missing key \"position\""},
        {"/lights/1/name", "\"white\"",
         "bad.json: lights[1].name: \"white\" is already the name of lights[0]"},
        {"/cameras", "[]", "bad.json: cameras: expected at least 1 element"},
        {"/cameras", "", "bad.json: missing key \"cameras\""},
        {"/cameras/0/fov_y", "180",
         "bad.json: cameras[0].fov_y: expected degrees between 0 and 180"},
        {"/cameras/0/near", "0",
         "bad.json: cameras[0].near: expected a number greater than 0, got 0"},
        {"/cameras/0/far", "0.05", "bad.json: cameras[0].far: must be greater than near"},
        {"/cameras/0/world_to_camera/1", "[0, 1, 0]",
         "bad.json: cameras[0].world_to_camera[1]: expected 4 numbers"},
        {"/cameras/0/world_to_camera/3", "[0, 0, 1, 1]",
         "bad.json: cameras[0].world_to_camera[3]: the last row of an affine matrix must be [0, 0, "
         "0, 1]"},
        {"/cameras/0/world_to_camera", "[[0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -3]]",
         "bad.json: cameras[0].world_to_camera: the 3x3 part is singular (its determinant is "
         "0.000000)"},
        {"/cameras/0/world_to_camera/0/3", "1e39",
         "bad.json: cameras[0].world_to_camera[0][3]: expected a finite number, got 1e+39"},
        {"/cameras/0/eye", "[0, 0, 3]",
         "bad.json: cameras[0]: give either world_to_camera or eye/target/up, not both"},
        {"/cameras/0/projection", "\"fisheye\"",
         "bad.json: cameras[0].projection: expected perspective|orthographic, got \"fisheye\""},
        {"/cameras/0/projection", "\"orthographic\"",
         "bad.json: cameras[0].fov_y: only for a perspective camera"},
        {"/materials/0/shininess", "", "bad.json: materials[0]: missing key \"shininess\""},
        {"/materials/0/diffuse", "[0.5, 0.5]",
         "bad.json: materials[0].diffuse: expected 3 numbers or one, got [0.5,0.5]"},
        {"/materials/0/ambient", "-0.5",
         "bad.json: materials[0].ambient: expected numbers >= 0, got -0.5"},
        {"/materials/0/texture", "\"textures/none.png\"", nullptr},  // the path; see below
        {"/materials", "{}", "bad.json: materials: expected a list [...]"},
        {"/meshes/0/material", "\"gold\"",
         "bad.json: meshes[0].material: no material named \"gold\""},
        {"/meshes/0/textured_faces", "[0, 99]",
         "bad.json: meshes[0].textured_faces[1]: expected a whole number from 0 to 3, got 99"},
        {"/meshes/0/textured_faces", "{\"nearest\": [0, 0, 1]}",
         "bad.json: meshes[0].textured_faces: missing key \"count\""},
        {"/meshes/0/textured_faces", "\"some\"",
         "bad.json: meshes[0].textured_faces: expected all|none, got \"some\""},
        {"/meshes/0/rotation", "[0, 1e39, 0]",
         "bad.json: meshes[0].rotation[1]: expected a finite number, got 1e+39"},
        {"/meshes/0/normalize", "\"unit\"",
         "bad.json: meshes[0].normalize: expected none|unit_radius, got \"unit\""},
        {"/meshes/0/radius", "2",
         "bad.json: meshes[0].radius: only with \"normalize\": \"unit_radius\""},
        {"/meshes/0/path", "42", "bad.json: meshes[0].path: expected a string, got 42"},
        {"/shading", "\"toon\"", "bad.json: shading: expected flat|gouraud|phong, got \"toon\""},
        {"/culling", "true", "bad.json: culling: expected none|back, got true"},
        {"/image/width", "0",
         "bad.json: image.width: expected a whole number from 1 to 16384, got 0"},
        {"/image/width", "400.5",
         "bad.json: image.width: expected a whole number from 1 to 16384, got 400.5"},
        {"/background", "[0, 0, -1]", "bad.json: background: expected numbers >= 0, got [0,0,-1]"},
        {"/lightz", "[]",
         "bad.json: lightz: unknown key (known here: description, image, background, ambient, "
         "shading, specular, "
         "culling, interpolation, texture_filter, texture_wrap, materials, meshes, lights, "
         "cameras)"},
    };
    for (const BadCase& c : cases) {
        const std::string got = error_of(with_change(c));
        if (c.message)
            EXPECT_EQ(got, c.message) << c.where << " = " << c.value;
        else
            EXPECT_EQ(
                got.rfind(
                    "bad.json: materials[0].texture: file not found: textures/none.png (looked in ",
                    0),
                0u)
                << got;
    }
}

// What is not a JSON object with the right shape at all.
TEST(SceneFile, TextThatIsNotAScene) {
    motor::test::points(2);
    EXPECT_EQ(error_of("[]"), "bad.json: expected a JSON object {...} at the top of the file");
    EXPECT_EQ(
        error_of(""),
        "bad.json:1: not valid JSON: syntax error while parsing value - unexpected end of input; "
        "expected '[', '{', or a literal");
    EXPECT_EQ(error_of("{\n  \"image\": {\"width\": 400,,\n}"),
              "bad.json:2: not valid JSON: syntax error while parsing object key - unexpected ','; "
              "expected string literal");
    // A number past double's range: JSON has no infinity, and nlohmann refuses to make one
    // (without a place: the line is that of the number it quotes).
    EXPECT_EQ(error_of("{\"background\": [1e999, 0, 0]}"),
              "bad.json:1: not valid JSON: number overflow parsing '1e999'");
    // A key given twice would silently lose its first value.
    EXPECT_EQ(error_of("{\"shading\": \"flat\", \"shading\": \"phong\"}"),
              "bad.json: shading: key given twice");
    EXPECT_EQ(error_of("{\"lights\": [{\"name\": \"a\"}, {\"name\": \"b\", \"color\": [0, 0, 1], "
                       "\"color\": [1, 1, 1]}]}"),
              "bad.json: lights[1].color: key given twice");
}

// The files themselves: a missing scene, a folder, a camera list out of reach, and an error
// inside the mesh file, passed through as the OBJ reader said it.
TEST(SceneFile, FileErrorsPassThrough) {
    motor::test::points(2);
    const auto dir = motor::test::output_dir();
    try {
        motor::load_scene(dir / "none.json");
        ADD_FAILURE() << "no error";
    } catch (const motor::Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "none.json").string() + ": scene file not found");
    }
    EXPECT_THROW(motor::load_scene(dir), motor::Error);

    const auto bad_obj = asset("meshes/bad/nan_vertex.obj");
    std::string obj_message;
    try {
        motor::load_obj(bad_obj);
    } catch (const motor::Error& e) {
        obj_message = e.what();
    }
    ASSERT_FALSE(obj_message.empty());
    nlohmann::json j = nlohmann::json::parse(base_scene);
    j["meshes"][0]["path"] = bad_obj.string();
    // The mesh's own message, after the scene key that named the file.
    EXPECT_EQ(error_of(j.dump()), "bad.json: meshes[0].path: " + obj_message);
    try {
        motor::load_scene(asset("scenes/report.json"), {"", bad_obj.string()});
        ADD_FAILURE() << "no error";
    } catch (const motor::Error& e) {
        EXPECT_EQ(std::string(e.what()), asset("scenes/report.json").string() + ": meshes[0].path: " + obj_message);
    }
}
