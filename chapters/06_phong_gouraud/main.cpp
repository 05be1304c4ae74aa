// Chapter 06 — The Phong illumination model, and Gouraud and Phong shading. The bunny from
// the report's camera, lit by its white and blue lights, in the report's two materials;
// then the pictures of the classic mistakes, the report's printed equations among them.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/cli.hpp"
#include "motor/enum_names.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/report.hpp"
#include "motor/shading.hpp"
#include "motor/timing.hpp"

namespace fs = std::filesystem;
using namespace motor;

namespace {

/// What every picture of this chapter shares.
struct Setup {
    Mesh mesh;                  ///< normalised, with a normal at every corner
    glm::mat4 world_to_camera;  ///< the report's camera
    Projection projection;      ///< 60° perspective
    int width, height;          ///< device
    int repeat;                 ///< renders per picture; the median time is printed
    CullMode cull;              ///< back faces dropped or not (the same picture on a closed mesh)
};

/// Draws one picture `setup.repeat` times and prints the median time.
Image render(const Setup& setup, const std::string& label, const Material& material,
             const Lighting& lighting, ShadingMode mode, SpecularModel specular) {
    Framebuffer fb(setup.width, setup.height);
    ShadingOptions options;
    options.mode = mode;
    options.specular = specular;
    options.raster.cull = setup.cull;
    std::vector<double> ms;
    for (int i = 0; i < setup.repeat; ++i) {
        Stopwatch clock;
        fb.clear();
        draw_lit_mesh(setup.mesh, material, lighting, setup.world_to_camera, setup.projection, options, fb);
        ms.push_back(clock.ms());
    }
    const Timing t = summarize(ms);
    char detail[96];
    std::snprintf(detail, sizeof detail, "%dx%d, median of %d (min %.3f, max %.3f ms)", setup.width,
                  setup.height, setup.repeat, t.min_ms, t.max_ms);
    report_stage(label, t.median_ms, detail);
    return fb.to_image();
}

/// The mistakes a student makes with eqs. (2)–(5), each drawn per pixel like Phong shading.
enum class Mistake {
    report_eq4,         ///< the report's eq. (4) as printed: (o·l)^ρ
    report_eq5,         ///< the report's eq. (5) as printed: (o·h)^ρ with h = 2(o·l)n − l
    unclamped_diffuse,  ///< n·l used without max(…, 0): lights behind the surface subtract
    not_renormalized,   ///< the interpolated normal used as it is, shorter than 1 inside faces
};

// [mistakes]
/// The illumination model with one mistake in it, made of the course's own terms
/// (shading.hpp): only the mistaken piece is written here, so each picture shows what that
/// one piece changes. The right model is phong_model().
glm::vec3 mistaken_model(Mistake mistake, const ShadingContext& c, const glm::vec3& p, const glm::vec3& n) {
    switch (mistake) {
    case Mistake::not_renormalized:  // the model is right; its normal is the blend as it is
        return shade_point(c, p, n);
    case Mistake::unclamped_diffuse: {
        // The right model, plus what n·l without max(·, 0) adds for each light behind the
        // surface: a negative diffuse term, which takes that light's colour away.
        glm::vec3 color = shade_point(c, p, n);
        for (const LightInCamera& light : c.lights) {
            const float behind = glm::dot(n, light_direction(light.position, p));
            if (behind < 0.0f) color += diffuse_term(c.material, c.albedo, light.radiance, behind);
        }
        return color;
    }
    case Mistake::report_eq4:
    case Mistake::report_eq5: {
        // The right ambient and diffuse terms (the model without its highlight), then the
        // highlight as the report prints it, where the light reaches the surface.
        ShadingContext without_highlight = c;
        without_highlight.material.specular = glm::vec3(0.0f);
        glm::vec3 color = shade_point(without_highlight, p, n);
        const glm::vec3 o = view_direction(p);
        for (const LightInCamera& light : c.lights) {
            const glm::vec3 l = light_direction(light.position, p);
            if (!(glm::dot(n, l) > 0.0f)) continue;
            const float printed = mistake == Mistake::report_eq4
                                      ? glm::dot(o, l)                                // eq. (4): (o·l)^ρ
                                      : glm::dot(o, 2.0f * glm::dot(o, l) * n - l);  // eq. (5): h = 2(o·l)n − l
            if (printed > 0.0f) color += specular_term(c.material, light.radiance, printed);
        }
        return color;
    }
    }
    return shade_point(c, p, n);
}
// [mistakes]

Image render_mistake(const Setup& setup, Mistake mistake, const Material& material, const Lighting& lighting) {
    const ShadingContext context{material, glm::vec3(1.0f), lighting.ambient,
                                 lights_in_camera(lighting, setup.world_to_camera), SpecularModel::phong};
    const std::vector<CameraTriangle> triangles = camera_triangles(setup.mesh, setup.world_to_camera);
    const std::vector<glm::vec4> clip =
        transform_positions(setup.mesh, projection_matrix(setup.projection) * setup.world_to_camera);
    Framebuffer fb(setup.width, setup.height);
    RasterOptions raster;
    raster.cull = setup.cull;
    draw_mesh(setup.mesh, clip, setup.projection.kind, {setup.width, setup.height}, raster,
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const glm::vec3 p = interpolate(triangles[t].position, f.bary);
                  glm::vec3 n = interpolate(triangles[t].normal, f.bary);
                  if (mistake != Mistake::not_renormalized) n = safe_normalize(n);
                  fb.color[fb.index(f.x, f.y)] = mistaken_model(mistake, context, p, n);
              });
    return fb.to_image();
}

}  // namespace

int main(int argc, char** argv) {
    return run_program("chapter-06", "Chapter 06: the Phong model, Gouraud and Phong shading, the classic mistakes.",
                       argc, argv, [](Options& cli) {
        const ReportScene scene = report_scene();
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-06", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", std::string(scene.mesh), "the OBJ to shade");
        const int& camera = cli.integer("camera", 1, 1, scene.camera_count, "the report's camera");
        const auto& [width, height] = cli.size("size", {scene.width, scene.height}, "the image");
        const std::string& weighting = cli.choice("weighting", "area", {"area", "angle"}, "the vertex normals");
        const int& repeat = cli.integer("repeat", 5, 1, 1000, "timed renders per picture; the median is printed");
        const std::string& cull_name = cli.choice("cull", "back", enum_names<CullMode>(), "the faces culled");
        cli.parse();
        const fs::path out = out_name;
        const bool angle = weighting == "angle";
        const CullMode cull = *parse_enum<CullMode>(cull_name);
        std::printf("chapter-06: %s from camera %d, %dx%d, both lights on\n", mesh_name.c_str(), camera,
                    width, height);

        Stopwatch clock;
        Setup setup{load_obj(find_asset(mesh_name, assets)), report_camera(camera),
                    perspective_fov(scene.fovy_degrees, static_cast<float>(width) / static_cast<float>(height),
                                    scene.near, scene.far),
                    width, height, repeat, cull};
        normalize_to_unit_radius(setup.mesh, scene.mesh_radius);
        report_stage("load + normalise", clock.ms(), std::to_string(setup.mesh.triangles.size()) + " triangles");
        clock.restart();
        const bool from_file = every_corner_has_normal(setup.mesh);
        ensure_vertex_normals(setup.mesh, angle ? NormalWeighting::angle : NormalWeighting::area);
        report_stage("vertex normals", clock.ms(),
                     from_file ? "the OBJ's own" : angle ? "angle-weighted" : "area-weighted");

        // [pictures]
        const Lighting both = report_lighting();
        Lighting blue_off = both;
        for (Light& light : blue_off.lights) light.on = light.name != "blue";
        struct Picture {
            std::string file;
            int material;
            const Lighting* lighting;
            ShadingMode mode;
            SpecularModel specular;
        };
        const std::vector<Picture> pictures = {
            {"bunny_gouraud_material1", 1, &both, ShadingMode::gouraud, SpecularModel::phong},
            {"bunny_phong_material1", 1, &both, ShadingMode::phong, SpecularModel::phong},
            {"bunny_gouraud_material2", 2, &both, ShadingMode::gouraud, SpecularModel::phong},
            {"bunny_phong_material2", 2, &both, ShadingMode::phong, SpecularModel::phong},
            {"bunny_blinn_material2", 2, &both, ShadingMode::phong, SpecularModel::blinn_phong},
            {"bunny_flat_material2", 2, &both, ShadingMode::flat, SpecularModel::phong},
            {"bunny_phong_material2_blue_off", 2, &blue_off, ShadingMode::phong, SpecularModel::phong},
        };
        std::vector<std::pair<std::string, Image>> images;
        for (const Picture& p : pictures)
            images.emplace_back(p.file, render(setup, p.file, report_material(p.material), *p.lighting,
                                               p.mode, p.specular));
        // [pictures]

        clock.restart();
        const Material silver = report_material(2);
        images.emplace_back("mistake_report_eq4", render_mistake(setup, Mistake::report_eq4, silver, both));
        images.emplace_back("mistake_report_eq5", render_mistake(setup, Mistake::report_eq5, silver, both));
        images.emplace_back("mistake_unclamped_diffuse",
                            render_mistake(setup, Mistake::unclamped_diffuse, silver, both));
        images.emplace_back("mistake_not_renormalized",
                            render_mistake(setup, Mistake::not_renormalized, silver, both));
        report_stage("classic mistakes", clock.ms(), "4 pictures, material 2");

        clock.restart();
        for (const auto& [name, image] : images) {
            write_png(image, out / (name + ".png"));
            std::printf("  wrote %s\n", (out / (name + ".png")).string().c_str());
        }
        report_stage("write", clock.ms(), std::to_string(images.size()) + " PNG");
    });
}
