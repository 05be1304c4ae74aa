// Scene files: the committed scenes hold the report's and the benchmark's numbers exactly,
// and every mistake in a scene file is reported by its path in the file.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>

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

/// The check: material `a` (`what`, as the scene file gives it) is `b`, coefficient for coefficient.
void expect_same_material(const motor::Material& a, const motor::Material& b, const std::string& what) {
    EXPECT_EQ(a.ambient, b.ambient) << what << ": κ_A should be " << b.ambient << ", seen " << a.ambient;
    EXPECT_EQ(a.diffuse, b.diffuse) << what << ": κ_D should be " << b.diffuse << ", seen " << a.diffuse;
    EXPECT_EQ(a.specular, b.specular) << what << ": κ_E should be " << b.specular << ", seen " << a.specular;
    EXPECT_EQ(a.shininess, b.shininess) << what << ": ρ should be " << b.shininess << ", seen " << a.shininess;
}

/// The check: lighting `a` (the scene file's) is `b` (the report's), light for light.
void expect_same_lighting(const motor::Lighting& a, const motor::Lighting& b) {
    EXPECT_EQ(a.ambient, b.ambient) << "the scene's ambient light Λ_A should be " << b.ambient << ", seen "
                                    << a.ambient;
    ASSERT_EQ(a.lights.size(), b.lights.size()) << "the scene should have the report's " << b.lights.size()
                                                << " lights, seen " << a.lights.size();
    for (std::size_t i = 0; i < a.lights.size(); ++i) {
        const std::string light = "light " + std::to_string(i + 1) + " (\"" + b.lights[i].name + "\")";
        EXPECT_EQ(a.lights[i].name, b.lights[i].name) << light << ": its name, seen \"" << a.lights[i].name << "\"";
        EXPECT_EQ(a.lights[i].position, b.lights[i].position)
            << light << ": its world position should be " << b.lights[i].position << ", seen " << a.lights[i].position;
        EXPECT_EQ(a.lights[i].color, b.lights[i].color)
            << light << ": its colour should be " << b.lights[i].color << ", seen " << a.lights[i].color;
        EXPECT_EQ(a.lights[i].intensity, b.lights[i].intensity)
            << light << ": its intensity should be " << b.lights[i].intensity << ", seen " << a.lights[i].intensity;
        EXPECT_EQ(a.lights[i].on, b.lights[i].on) << light << ": on should be " << b.lights[i].on;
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
    EXPECT_EQ(scene.width, 400)
        << "report.json: the image is 400 pixels wide, seen " << scene.width;
    EXPECT_EQ(scene.height, 400)
        << "report.json: the image is 400 pixels high, seen " << scene.height;
    EXPECT_EQ(scene.background, glm::vec3(0.0f))
        << "report.json: the background is black, seen " << scene.background;
    EXPECT_EQ(scene.shading, motor::ShadingMode::phong)
        << "report.json: the shading is phong";
    ASSERT_EQ(scene.materials.size(), 2u)
        << "report.json: the report has two materials, seen " << scene.materials.size();
    expect_same_material(scene.materials[0].material, motor::report_material(1), "report.json's material 1");
    expect_same_material(scene.materials[1].material, motor::report_material(2), "report.json's material 2");
    EXPECT_NE(scene.materials[0].texture, nullptr)
        << "report.json: material 1 has a texture (material1.png), none was loaded";
    EXPECT_NE(scene.materials[1].texture, nullptr)
        << "report.json: material 2 has a texture (material2.png), none was loaded";
    expect_same_lighting(scene.lighting, motor::report_lighting());
    ASSERT_EQ(scene.cameras.size(), 3u)
        << "report.json: the report has three cameras, seen " << scene.cameras.size();
    for (int k = 1; k <= 3; ++k) {
        EXPECT_EQ(scene.cameras[k - 1].world_to_camera, motor::report_camera(k))
            << "report.json: camera " << k << " should be report_camera(" << k << ") exactly (chapter 02)";
        const motor::Projection& p = scene.cameras[k - 1].projection;
        EXPECT_EQ(p.kind, motor::ProjectionKind::perspective)
            << "report.json: camera " << k << " has a perspective projection";
        EXPECT_NEAR(p.focal, focal_60, 1e-6)
            << "report.json: camera " << k << ": a 60° field of view has focal length 1/tan 30° = 1.732051, seen " << p.focal;
        EXPECT_EQ(p.near, 0.1f)
            << "report.json: camera " << k << ": near plane 0.1, seen " << p.near;
        EXPECT_EQ(p.far, 100.0f)
            << "report.json: camera " << k << ": far plane 100, seen " << p.far;
    }
    ASSERT_EQ(scene.objects.size(), 1u)
        << "report.json: one object, the bunny; seen " << scene.objects.size();
    const motor::SceneObject& bunny = scene.objects[0];
    EXPECT_EQ(bunny.mesh.positions.size(), 1839u)
        << "report.json: the bunny has 1839 positions, seen " << bunny.mesh.positions.size();
    EXPECT_EQ(bunny.mesh.triangles.size(), 3674u)
        << "report.json: the bunny has 3674 triangles, seen " << bunny.mesh.triangles.size();
    EXPECT_EQ(bunny.material, 1)
        << "report.json: the bunny has material 2 (index 1), seen index " << bunny.material;  // material 2 by default
    EXPECT_EQ(bunny.textured_faces, 72)
        << "report.json: 72 of the bunny's faces are textured, seen " << bunny.textured_faces;
    EXPECT_EQ(bunny.rotation, glm::vec3(0.0f))
        << "report.json: the bunny is not rotated, seen " << bunny.rotation;
    EXPECT_EQ(bunny.translation, glm::vec3(0.0f))
        << "report.json: the bunny is not moved, seen " << bunny.translation;

    // And with report.hpp, where the report's scene is stated once: every number of the file
    // is one of its numbers.
    const motor::ReportScene r = motor::report_scene();
    EXPECT_EQ(scene.width, r.width)
        << "report.json: its width should be report_scene()'s " << r.width;
    EXPECT_EQ(scene.height, r.height)
        << "report.json: its height should be report_scene()'s " << r.height;
    EXPECT_EQ(scene.background, r.background)
        << "report.json: its background should be report_scene()'s " << r.background;
    EXPECT_EQ(static_cast<int>(scene.cameras.size()), r.camera_count)
        << "report.json: report_scene() has " << r.camera_count << " cameras";
    for (std::size_t i = 0; i < scene.cameras.size(); ++i) {
        const motor::Projection& p = scene.cameras[i].projection;
        // Through perspective_fov(), at run time like the scene's: a constant the compiler folds
        // may round tan() differently in the last bit.
        EXPECT_EQ(p.focal, motor::perspective_fov(r.fovy_degrees, 1.0f, r.near, r.far).focal)
            << "report.json: camera " << i + 1 << "'s focal length should be perspective_fov(" << r.fovy_degrees
            << "°)'s, seen " << p.focal;
        EXPECT_EQ(p.near, r.near) << "report.json: camera " << i + 1 << "'s near plane should be " << r.near
                                  << ", seen " << p.near;
        EXPECT_EQ(p.far, r.far) << "report.json: camera " << i + 1 << "'s far plane should be " << r.far << ", seen "
                                << p.far;
    }
    ASSERT_EQ(scene.materials.size(), r.materials.size())
        << "report.json: report_scene() has " << r.materials.size() << " materials";
    for (std::size_t i = 0; i < r.materials.size(); ++i) {
        const motor::SceneMaterial& m = scene.materials[i];
        const motor::ReportMaterial& want = r.materials[i];
        EXPECT_EQ(m.name, want.name)
            << "report.json: material " << i + 1 << " is named \"" << want.name << "\", seen \"" << m.name << "\"";
        EXPECT_EQ(m.material.ambient, glm::vec3(want.ambient))
            << "report.json: material " << i + 1 << ": κ_A " << want.ambient << ", seen " << m.material.ambient;
        EXPECT_EQ(m.material.diffuse, glm::vec3(want.diffuse))
            << "report.json: material " << i + 1 << ": κ_D " << want.diffuse << ", seen " << m.material.diffuse;
        EXPECT_EQ(m.material.specular, glm::vec3(want.specular))
            << "report.json: material " << i + 1 << ": κ_E " << want.specular << ", seen " << m.material.specular;
        EXPECT_EQ(m.material.shininess, want.shininess)
            << "report.json: material " << i + 1 << ": ρ " << want.shininess << ", seen " << m.material.shininess;
        EXPECT_TRUE(m.texture_path.string().ends_with(std::string(want.texture))) << m.texture_path;
    }
    EXPECT_EQ(bunny.material, r.bunny_material - 1)
        << "report.json: the bunny has the report's material " << r.bunny_material << ", seen index " << bunny.material;
    // Cameras 1 and 3 exactly as printed; camera 2 as intended (chapter 02), from the same numbers.
    for (int k : {1, 3}) {
        const motor::ReportCamera& c = r.cameras[static_cast<std::size_t>(k - 1)];
        for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col)
                EXPECT_EQ(scene.cameras[k - 1].world_to_camera[col][row], c.rows[row][col])
                    << "report.json: camera " << k << ", row " << row << " column " << col << " should be the printed "
                    << c.rows[row][col] << " (GLM stores m[column][row])";
            EXPECT_EQ(scene.cameras[k - 1].world_to_camera[3][row], c.translation[row])
                << "report.json: camera " << k << "'s translation, row " << row << ", should be the printed "
                << c.translation[row];
        }
    }
    EXPECT_EQ(glm::vec3(scene.cameras[1].world_to_camera[3]), r.camera2_translation)
        << "report.json: camera 2's translation should be " << r.camera2_translation << ", seen " << glm::vec3(scene.cameras[1].world_to_camera[3]);
    EXPECT_NEAR(scene.cameras[1].world_to_camera[2][0], std::sin(glm::radians(double(r.camera2_degrees))), 1e-7)
        << "report.json: camera 2 as intended (chapter 02) turns by " << r.camera2_degrees << "°: its entry [2][0] is the sine of that";
    EXPECT_EQ(scene.lighting.ambient, r.ambient)
        << "report.json: the ambient light should be " << r.ambient << ", seen " << scene.lighting.ambient;
    for (std::size_t i = 0; i < r.lights.size(); ++i) {
        EXPECT_EQ(scene.lighting.lights[i].name, r.lights[i].name)
            << "report.json: light " << i + 1 << " is named \"" << r.lights[i].name << "\"";
        EXPECT_EQ(scene.lighting.lights[i].position, r.lights[i].position)
            << "report.json: light " << i + 1 << " is at " << r.lights[i].position << ", seen " << scene.lighting.lights[i].position;
        EXPECT_EQ(scene.lighting.lights[i].color, r.lights[i].color)
            << "report.json: light " << i + 1 << " has the colour " << r.lights[i].color << ", seen " << scene.lighting.lights[i].color;
        EXPECT_EQ(scene.lighting.lights[i].on, r.lights[i].starts_on)
            << "report.json: light " << i + 1 << " starts " << (r.lights[i].starts_on ? "on" : "off");
    }
    EXPECT_EQ(bunny.textured_faces, r.textured_faces)
        << "report.json: " << r.textured_faces << " textured faces, seen " << bunny.textured_faces;
    EXPECT_EQ(motor::key_turn_degrees, r.rotation_step_degrees)
        << "a press of R turns by " << r.rotation_step_degrees << "°, seen " << motor::key_turn_degrees;
    EXPECT_EQ(bunny.path.filename(), std::filesystem::path(r.mesh).filename())
        << "report.json: the mesh is " << r.mesh << ", seen " << bunny.path;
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
            for (const motor::Corner& c : mesh.triangles[t].corners) EXPECT_EQ(c.uv, -1)
                << "face " << t << " is not in the patch: its corners keep uv index -1, seen " << c.uv;
    EXPECT_EQ(got, want)
        << "report.json: the textured faces should be chapter 07's patch, the 72 faces nearest the vertex nearest camera 1's eye (faces_nearest(), nearest_position())";
    for (int t : got)
        for (const motor::Corner& c : mesh.triangles[t].corners) {
            const glm::vec2 uv = mesh.uvs[c.uv];
            EXPECT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1)
                << "report.json: face " << t << " has the uv " << uv << ", outside the unit square [0, 1]²";
        }
}

// bench.json is the benchmark scene of DESIGN.md, number for number.
TEST(SceneFile, BenchSceneIsTheDesignScene) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/bench.json");
    ASSERT_EQ(scene.cameras.size(), 1u)
        << "bench.json (the benchmark scene of DESIGN.md): one camera, seen " << scene.cameras.size();
    EXPECT_EQ(scene.cameras[0].world_to_camera,
              glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2.5f)))
        << "bench.json (the benchmark scene of DESIGN.md): the camera is the translation (0, 0, -2.5), seen " << scene.cameras[0].world_to_camera;
    const motor::Projection& p = scene.cameras[0].projection;
    EXPECT_EQ(p.kind, motor::ProjectionKind::perspective)
        << "bench.json (the benchmark scene of DESIGN.md): a perspective projection";
    EXPECT_NEAR(p.focal, focal_60, 1e-6)
        << "bench.json (the benchmark scene of DESIGN.md): a 60° field of view, focal length 1.732051, seen " << p.focal;
    EXPECT_EQ(p.near, 0.1f)
        << "bench.json (the benchmark scene of DESIGN.md): near plane 0.1, seen " << p.near;
    EXPECT_EQ(p.far, 100.0f)
        << "bench.json (the benchmark scene of DESIGN.md): far plane 100, seen " << p.far;
    EXPECT_EQ(scene.shading, motor::ShadingMode::phong)
        << "bench.json (the benchmark scene of DESIGN.md): Phong shading";
    EXPECT_EQ(scene.specular, motor::SpecularModel::phong)
        << "bench.json (the benchmark scene of DESIGN.md): the Phong highlight (not Blinn)";
    EXPECT_EQ(scene.cull, motor::CullMode::none)
        << "bench.json (the benchmark scene of DESIGN.md): no culling";
    EXPECT_EQ(scene.interpolation, motor::Interpolation::perspective)
        << "bench.json (the benchmark scene of DESIGN.md): perspective-correct interpolation";
    EXPECT_EQ(scene.background, glm::vec3(0.0f))
        << "bench.json (the benchmark scene of DESIGN.md): a black background, seen " << scene.background;
    ASSERT_EQ(scene.materials.size(), 1u)
        << "bench.json (the benchmark scene of DESIGN.md): one material, seen " << scene.materials.size();
    const motor::Material m = scene.materials[0].material;
    EXPECT_EQ(m.ambient, glm::vec3(0.23125f))
        << "bench.json (the benchmark scene of DESIGN.md): material 2's κ_A 0.23125, seen " << m.ambient;
    EXPECT_EQ(m.diffuse, glm::vec3(0.2775f))
        << "bench.json (the benchmark scene of DESIGN.md): material 2's κ_D 0.2775, seen " << m.diffuse;
    EXPECT_EQ(m.specular, glm::vec3(0.773911f))
        << "bench.json (the benchmark scene of DESIGN.md): material 2's κ_E 0.773911, seen " << m.specular;
    EXPECT_EQ(m.shininess, 89.6f)
        << "bench.json (the benchmark scene of DESIGN.md): material 2's ρ 89.6, seen " << m.shininess;
    EXPECT_EQ(scene.materials[0].texture, nullptr)
        << "bench.json (the benchmark scene of DESIGN.md): no texture";
    EXPECT_EQ(scene.lighting.ambient, glm::vec3(1.0f))
        << "bench.json (the benchmark scene of DESIGN.md): ambient light (1, 1, 1), seen " << scene.lighting.ambient;
    ASSERT_EQ(scene.lighting.lights.size(), 2u)
        << "bench.json (the benchmark scene of DESIGN.md): two lights, seen " << scene.lighting.lights.size();
    EXPECT_EQ(scene.lighting.lights[0].position, glm::vec3(2, 2, 2))
        << "bench.json (the benchmark scene of DESIGN.md): light 1 at (2, 2, 2), seen " << scene.lighting.lights[0].position;
    EXPECT_EQ(scene.lighting.lights[0].color * scene.lighting.lights[0].intensity,
              glm::vec3(1, 1, 1))
        << "bench.json (the benchmark scene of DESIGN.md): light 1 is white, radiance (1, 1, 1)";
    EXPECT_EQ(scene.lighting.lights[1].position, glm::vec3(-2, 0, 1))
        << "bench.json (the benchmark scene of DESIGN.md): light 2 at (-2, 0, 1), seen " << scene.lighting.lights[1].position;
    EXPECT_EQ(scene.lighting.lights[1].color * scene.lighting.lights[1].intensity,
              glm::vec3(0, 0, 1))
        << "bench.json (the benchmark scene of DESIGN.md): light 2 is blue, radiance (0, 0, 1)";
    EXPECT_TRUE(scene.lighting.lights[0].on && scene.lighting.lights[1].on)
        << "bench.json (the benchmark scene of DESIGN.md): both lights on";

    // The mesh: bounding-box centre at the origin, farthest vertex at 1 (checked in double),
    // no rotation, area-weighted vertex normals, no textured face.
    ASSERT_EQ(scene.objects.size(), 1u)
        << "bench.json (the benchmark scene of DESIGN.md): one object, seen " << scene.objects.size();
    const motor::SceneObject& o = scene.objects[0];
    EXPECT_EQ(o.rotation, glm::vec3(0.0f))
        << "bench.json (the benchmark scene of DESIGN.md): the bunny is not rotated, seen " << o.rotation;
    EXPECT_EQ(o.translation, glm::vec3(0.0f))
        << "bench.json (the benchmark scene of DESIGN.md): the bunny is not moved, seen " << o.translation;
    EXPECT_EQ(o.textured_faces, 0)
        << "bench.json (the benchmark scene of DESIGN.md): no textured face, seen " << o.textured_faces;
    glm::dvec3 lo(1e30), hi(-1e30);
    for (const glm::vec3& q : o.mesh.positions)
        lo = glm::min(lo, glm::dvec3(q)), hi = glm::max(hi, glm::dvec3(q));
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double farthest = 0;
    for (const glm::vec3& q : o.mesh.positions)
        farthest = std::max(farthest, glm::length(glm::dvec3(q) - centre));
    EXPECT_NEAR(centre.x, 0.0, 1e-6)
        << "bench.json (the benchmark scene of DESIGN.md): the bunny's bounding-box centre is the origin, seen " << centre;
    EXPECT_NEAR(centre.y, 0.0, 1e-6)
        << "bench.json (the benchmark scene of DESIGN.md): the bunny's bounding-box centre is the origin, seen " << centre;
    EXPECT_NEAR(centre.z, 0.0, 1e-6)
        << "bench.json (the benchmark scene of DESIGN.md): the bunny's bounding-box centre is the origin, seen " << centre;
    EXPECT_NEAR(farthest, 1.0, 1e-6)
        << "bench.json (the benchmark scene of DESIGN.md): the bunny's farthest vertex is 1 from the centre (unit radius), seen " << farthest;
    EXPECT_EQ(o.mesh.normals, motor::vertex_normals(o.mesh, motor::NormalWeighting::area))
        << "bench.json (the benchmark scene of DESIGN.md): the bunny's normals are its area-weighted vertex normals (chapter 05)";
}

// Gouraud lights each vertex once: the bunny's corners are 1,839 distinct vertices (one
// normal per position); the cube shaded with face normals has 6 faces × 4 corners = 24.
TEST(SceneFile, ShadingVerticesAreTheDistinctPositionNormalPairs) {
    motor::test::points(2);
    const motor::Scene bunny = load("scenes/report.json");
    EXPECT_EQ(bunny.objects[0].vertices.size(), 1839u)
        << "report.json: Gouraud lights each of the bunny's 1839 (position, normal) pairs once, seen " << bunny.objects[0].vertices.size() << " shading vertices";
    const motor::Scene cube = load("scenes/cube.json");
    const motor::SceneObject& o = cube.objects[0];
    EXPECT_EQ(o.vertices.size(), 24u)
        << "cube.json: the cube with face normals has 6 faces × 4 corners = 24 (position, normal) pairs, seen " << o.vertices.size() << " shading vertices";
    std::set<std::pair<int, int>> distinct;
    for (std::size_t t = 0; t < o.mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const motor::Corner& c = o.mesh.triangles[t].corners[k];
            const motor::ShadingVertex& v = o.vertices[o.triangle_vertices[t][k]];
            EXPECT_EQ(v.position, c.position)
                << "cube, triangle " << t << " corner " << k << ": its shading vertex should have the corner's position index " << c.position << ", seen " << v.position;
            EXPECT_EQ(v.normal, c.normal)
                << "cube, triangle " << t << " corner " << k << ": its shading vertex should have the corner's normal index " << c.normal << ", seen " << v.normal;
            distinct.insert({c.position, c.normal});
        }
    EXPECT_EQ(distinct.size(), o.vertices.size())
        << "cube: " << distinct.size() << " distinct (position, normal) pairs, but " << o.vertices.size() << " shading vertices: one vertex per distinct pair, no more";
    // Face normals on the cube: each is ±x, ±y or ±z exactly, pointing away from the centre.
    for (const motor::Triangle& t : o.mesh.triangles) {
        const glm::vec3 n = o.mesh.normals[t.corners[0].normal];
        EXPECT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f)
            << "cube.json: a face normal of the cube is ±x, ±y or ±z exactly, seen " << n;
        const auto p = motor::triangle_positions(o.mesh, t);
        EXPECT_GT(glm::dot(n, p[0] + p[1] + p[2]), 0.0f)
            << "cube.json: the face normal " << n << " points into the cube, expected outward";
    }
    EXPECT_EQ(o.textured_faces, 12)
        << "cube.json: all 12 faces are textured, seen " << o.textured_faces;
}

// The keys of report section 8, played in order.
TEST(SceneFile, KeysChangeTheViewInOrder) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/report.json");
    motor::View view = motor::initial_view(scene);
    EXPECT_EQ(view.camera, 0)
        << "initial_view(): camera 1 (index 0), seen index " << view.camera;
    EXPECT_TRUE(view.blue_on)
        << "initial_view(): the blue light on";
    motor::press_keys(view, "2RbR3B1r", scene);
    EXPECT_EQ(view.camera, 0)
        << "after 2RbR3B1r: key 1 last picked camera 1 (index 0), seen index " << view.camera;
    EXPECT_EQ(view.turn_y, 90.0f)
        << "after 2RbR3B1r: R, R and r are three presses of 30°, turn_y 90, seen " << view.turn_y << " (r is R too: keys in either case)";
    EXPECT_TRUE(view.blue_on)
        << "after 2RbR3B1r: b then B toggled the blue light off and on again";
    motor::press_keys(view, "3B", scene);
    EXPECT_EQ(view.camera, 2)
        << "after 3: camera 3 (index 2), seen index " << view.camera;
    EXPECT_FALSE(view.blue_on)
        << "after B: the blue light off";
    motor::Scene changed = scene;
    motor::apply_view(changed, view);
    EXPECT_EQ(changed.objects[0].turn_y, 90.0f)
        << "apply_view() hands the view's turn_y (90) to every object, seen " << changed.objects[0].turn_y;
    EXPECT_FALSE(motor::find_light(changed, "blue")->on)
        << "apply_view() hands view.blue_on (off) to the light named \"blue\"";
    EXPECT_TRUE(motor::find_light(changed, "white")->on)
        << "apply_view() leaves the white light on: only the one named \"blue\" follows B";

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
              "key 3 of \"12X3\": unknown key 'X' (the keys are 1, 2, 3, R and B)")
        << "press_keys(\"12X3\"): X is not a key; the error names it and its place";
    EXPECT_EQ(message(" ", scene),
              "key 1 of \" \": unknown key ' ' (the keys are 1, 2, 3, R and B)")
        << "press_keys(\" \"): a space is not a key";
    const motor::Scene bench = load("scenes/bench.json");
    EXPECT_EQ(message("2", bench),
              bench.file + ": key 1 of \"2\": the scene has no camera 2 (it has 1)")
        << "bench.json has one camera: key 2 is an error naming the scene file";
}

// --mesh: the scene's mesh replaced by another file, everything else as the scene says.
TEST(SceneFile, MeshOverrideReplacesTheMesh) {
    motor::test::points(1);
    const motor::Scene scene = load("scenes/report.json", {"", asset("meshes/cube.obj").string()});
    ASSERT_EQ(scene.objects.size(), 1u)
        << "report.json with --mesh meshes/cube.obj: one object, seen " << scene.objects.size();
    EXPECT_EQ(scene.objects[0].mesh.triangles.size(), 12u)
        << "--mesh meshes/cube.obj replaces the bunny by the cube's 12 triangles, seen " << scene.objects[0].mesh.triangles.size();
    EXPECT_EQ(scene.objects[0].textured_faces, 12)
        << "--mesh meshes/cube.obj: 72 textured faces asked for, the cube has 12; seen " << scene.objects[0].textured_faces;  // 72 asked for, the cube has 12
    EXPECT_EQ(scene.objects[0].material, 1)
        << "--mesh meshes/cube.obj keeps the scene's material 2 (index 1), seen index " << scene.objects[0].material;
    EXPECT_THROW(load("scenes/report.json", {"", "no/such/mesh.obj"}), motor::Error)
        << "--mesh no/such/mesh.obj: load_scene() must throw motor::Error";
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
    EXPECT_EQ(error_of(base_scene), "no error")
        << "the small valid scene of the error table must load without an error";
    const motor::Scene s = motor::parse_scene(base_scene, "ok.json", asset("scenes"));
    EXPECT_EQ(s.width, 64)
        << "the valid scene's image is 64 x 48, seen width " << s.width;
    EXPECT_EQ(s.height, 48)
        << "the valid scene's image is 64 x 48, seen height " << s.height;
    EXPECT_EQ(s.shading, motor::ShadingMode::gouraud)
        << "the valid scene says \"shading\": \"gouraud\"";
    EXPECT_EQ(s.objects[0].mesh.triangles.size(), 4u)
        << "the valid scene's mesh is the tetrahedron, 4 triangles; seen " << s.objects[0].mesh.triangles.size();
    EXPECT_EQ(s.lighting.lights[1].color, glm::vec3(0, 0, 1))
        << "the valid scene's light \"blue\" has the colour (0, 0, 1), seen " << s.lighting.lights[1].color;
    EXPECT_EQ(s.lighting.lights[0].color, glm::vec3(1, 1, 1))
        << "a light without a colour is white, (1, 1, 1); seen " << s.lighting.lights[0].color;  // the default colour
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
            EXPECT_EQ(got, c.message) << "the valid scene with " << c.where << " set to " << c.value
                                      << " should be refused with a message naming that place";
        else
            EXPECT_EQ(
                got.rfind(
                    "bad.json: materials[0].texture: file not found: textures/none.png (looked in ",
                    0),
                0u)
                << "a material's texture file that does not exist: the error names the file; it said: " << got;
    }
}

// What is not a JSON object with the right shape at all.
TEST(SceneFile, TextThatIsNotAScene) {
    motor::test::points(2);
    EXPECT_EQ(error_of("[]"), "bad.json: expected a JSON object {...} at the top of the file")
        << "a scene file that is a JSON list, not an object";
    EXPECT_EQ(
        error_of(""),
        "bad.json:1: not valid JSON: syntax error while parsing value - unexpected end of input; "
        "expected '[', '{', or a literal")
        << "an empty scene file";
    EXPECT_EQ(error_of("{\n  \"image\": {\"width\": 400,,\n}"),
              "bad.json:2: not valid JSON: syntax error while parsing object key - unexpected ','; "
              "expected string literal")
        << "a scene file with a stray comma on line 2: the error names the line";
    // A number past double's range: JSON has no infinity, and nlohmann refuses to make one
    // (without a place: the line is that of the number it quotes).
    EXPECT_EQ(error_of("{\"background\": [1e999, 0, 0]}"),
              "bad.json:1: not valid JSON: number overflow parsing '1e999'")
        << "a number past double's range in the scene file";
    // A key given twice would silently lose its first value.
    EXPECT_EQ(error_of("{\"shading\": \"flat\", \"shading\": \"phong\"}"),
              "bad.json: shading: key given twice")
        << "a key given twice would lose its first value silently: it is an error";
    EXPECT_EQ(error_of("{\"lights\": [{\"name\": \"a\"}, {\"name\": \"b\", \"color\": [0, 0, 1], "
                       "\"color\": [1, 1, 1]}]}"),
              "bad.json: lights[1].color: key given twice")
        << "a light's colour given twice";
}

// The files themselves: a missing scene, a folder, a camera list out of reach, and an error
// inside the mesh file, passed through as the OBJ reader said it.
TEST(SceneFile, FileErrorsPassThrough) {
    motor::test::points(2);
    const auto dir = motor::test::output_dir();
    try {
        motor::load_scene(dir / "none.json");
        ADD_FAILURE() << "load_scene() of a file that does not exist should throw motor::Error; it did not";
    } catch (const motor::Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "none.json").string() + ": scene file not found")
            << "a scene file that does not exist";
    }
    EXPECT_THROW(motor::load_scene(dir), motor::Error)
        << "a folder given as the scene file: load_scene() must throw motor::Error";

    const auto bad_obj = asset("meshes/bad/nan_vertex.obj");
    std::string obj_message;
    try {
        motor::load_obj(bad_obj);
    } catch (const motor::Error& e) {
        obj_message = e.what();
    }
    ASSERT_FALSE(obj_message.empty())
        << "the test's own premise: meshes/bad/nan_vertex.obj is refused by load_obj()";
    nlohmann::json j = nlohmann::json::parse(base_scene);
    j["meshes"][0]["path"] = bad_obj.string();
    // The mesh's own message, after the scene key that named the file.
    EXPECT_EQ(error_of(j.dump()), "bad.json: meshes[0].path: " + obj_message)
        << "a bad mesh file named by the scene: the OBJ reader's message after the scene key that names the file";
    try {
        motor::load_scene(asset("scenes/report.json"), {"", bad_obj.string()});
        ADD_FAILURE() << "--mesh with a bad mesh file: load_scene() should throw motor::Error; it did not";
    } catch (const motor::Error& e) {
        EXPECT_EQ(std::string(e.what()), asset("scenes/report.json").string() + ": meshes[0].path: " + obj_message)
            << "--mesh with a bad mesh file: the OBJ reader's message after the scene key";
    }
}
