#pragma once
/// \file report.hpp
/// \brief The 2022 report's scene as plain numbers, shared by chapters 02–08: the device,
/// the lights, the projection, the mesh and its normalisation. The cameras are in
/// camera.hpp (report_camera); the materials belong to chapter 06.

#include <array>
#include <string_view>

#include <glm/vec3.hpp>

namespace motor {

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

    /// White light at (2, 2, 2); the blue one at (−2, 0, 1) is the one that toggles.
    std::array<ReportLight, 2> lights{{
        {"white", {1.0f, 1.0f, 1.0f}, {2.0f, 2.0f, 2.0f}, true},
        {"blue", {0.0f, 0.0f, 1.0f}, {-2.0f, 0.0f, 1.0f}, true},
    }};
    glm::vec3 ambient{1.0f, 1.0f, 1.0f};  ///< the ambient light Λ_A: white

    float rotation_step_degrees = 30.0f;  ///< key R turns the object this much about y
    int textured_faces = 72;              ///< bunny triangles that carry the texture (§5.2)

    /// width / height, the aspect ratio of the projection.
    float aspect() const { return static_cast<float>(width) / static_cast<float>(height); }
};

/// The report's scene with Motor's values.
inline ReportScene report_scene() { return {}; }

}  // namespace motor
