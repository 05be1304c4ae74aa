#pragma once
/// \file report.hpp
/// \brief The 2022 report's scene as plain numbers, stated once and shared by chapters
/// 02–08: the device, the cameras as printed, the projection, the materials, the lights, the
/// mesh and its normalisation.
///
/// Everything else reads them from here: report_camera() (camera.hpp), report_material()
/// and report_lighting() (shading.hpp), and assets/scenes/report.json, which a test of
/// chapter 08 (SceneFile.ReportSceneHoldsTheReportsNumbers) holds to these values number
/// for number.

#include <array>
#include <string_view>

#include <glm/vec3.hpp>

namespace motor {

/// One material of the report (section 5.1). Its RGBA quadruples have alpha 1 and equal R,
/// G, B: grey surfaces, so each coefficient is one number.
struct ReportMaterial {
    std::string_view name;     ///< as the scene file names it
    float ambient;             ///< κ_A
    float diffuse;             ///< κ_D
    float specular;            ///< κ_E
    float shininess;           ///< ρ
    std::string_view texture;  ///< the texture it carries in Figs. 5, 6 and 8, relative to the assets folder
};

/// A world→camera matrix [R | t] as the report prints it (section 3, eq. (1)): the rows of
/// R and the translation t.
struct ReportCamera {
    std::array<glm::vec3, 3> rows;  ///< the rotation's rows
    glm::vec3 translation;          ///< the last column
};

/// One light of the report's scene (report sections 5.1 and 6.3): a coloured point light.
struct ReportLight {
    std::string_view name;  ///< "white" or "blue"
    glm::vec3 color;        ///< linear RGB, each channel 0…1
    glm::vec3 position;     ///< world coordinates
    bool starts_on = true;  ///< the program starts with both lights on (report section 8)
};

/// The report's scene, everything in it that is a plain number. The report prints neither
/// the light positions nor the projection; these are the values Motor fixes (DESIGN.md,
/// "The benchmark scene"), so that every chapter draws the same scene.
struct ReportScene {
    int width = 400;   ///< device width in pixels (report section 3)
    int height = 400;  ///< device height in pixels (report section 3)

    float fovy_degrees = 60.0f;  ///< perspective: vertical field of view
    float near = 0.1f;           ///< perspective: distance of the near plane
    float far = 100.0f;          ///< perspective: distance of the far plane

    std::string_view mesh = "meshes/bunny.obj";  ///< the bunny, relative to the assets folder
    float mesh_radius = 1.0f;  ///< normalize_to_unit_radius(mesh, mesh_radius) before drawing
    int camera_count = 3;      ///< report_camera(1…3)

    /// The three cameras exactly as printed. Camera 2's rotation is 30° about y with cos and
    /// sin rounded to 0.86 and 0.5, and its translation (0, 5, −2) cannot have drawn Fig. 10:
    /// Motor reads "0,5" as the decimal 0.5 (camera2_degrees, camera2_translation).
    std::array<ReportCamera, 3> cameras{{
        {{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, -2}},
        {{{{0.86f, 0, 0.5f}, {0, 1, 0}, {-0.5f, 0, 0.86f}}}, {0, 5, -2}},
        {{{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}}, {0, 0, -2}},
    }};
    float camera2_degrees = 30.0f;  ///< camera 2 as intended: this turn about y, cos and sin exact
    glm::vec3 camera2_translation{0.0f, 0.5f, -2.0f};  ///< camera 2 as intended: "0,5" a decimal comma

    /// Material 1, and material 2 (the "polished silver" of OpenGL's material tables).
    std::array<ReportMaterial, 2> materials{{
        {"material1", 0.0f, 0.50f, 0.70f, 32.0f, "textures/material1.png"},
        {"material2", 0.23125f, 0.2775f, 0.773911f, 89.6f, "textures/material2.png"},
    }};
    int bunny_material = 2;  ///< the bunny's material in Figs. 9 and 10

    /// White light at (2, 2, 2); the blue one at (−2, 0, 1) is the one that toggles.
    std::array<ReportLight, 2> lights{{
        {"white", {1.0f, 1.0f, 1.0f}, {2.0f, 2.0f, 2.0f}, true},
        {"blue", {0.0f, 0.0f, 1.0f}, {-2.0f, 0.0f, 1.0f}, true},
    }};
    glm::vec3 ambient{1.0f, 1.0f, 1.0f};  ///< the ambient light Λ_A: white
    glm::vec3 background{0.0f};           ///< where nothing is drawn: black

    float rotation_step_degrees = 30.0f;  ///< key R turns the object this much about y
    int textured_faces = 72;              ///< bunny triangles that carry the texture (§5.2)

    /// width / height, the aspect ratio of the projection.
    float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
};

/// The report's scene with Motor's values.
inline ReportScene report_scene() { return {}; }

}  // namespace motor
