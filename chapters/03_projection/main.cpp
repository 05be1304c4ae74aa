// Chapter 03: camera space → clip space → device. The normalised bunny through the
// report's three cameras (perspective) and once orthographically, as points and as
// wireframes; what clipping before the divide saves us from; and report Fig. 1, the axes
// of the 400×400 device.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/trigonometric.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/canvas.hpp"
#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/report.hpp"
#include "motor/timing.hpp"
#include "motor/svg.hpp"

namespace {

/// One picture to make: a camera and a projection.
struct Shot {
    std::string name;        ///< file name stem
    glm::mat4 world_to_camera;
    motor::Projection projection;
};

/// What one shot put on the device.
struct ShotCounts {
    int points_in_view = 0;     ///< vertices inside the view volume
    int triangles_whole = 0;    ///< triangles drawn as they are
    int triangles_cut = 0;      ///< triangles cut by the near or far plane
    int triangles_dropped = 0;  ///< triangles entirely outside the near or far plane
};

/// A number with `decimals` decimals.
std::string num(double v, int decimals = 1) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// [points]
/// Every vertex inside the view volume as a small disc, brighter when nearer.
motor::Image draw_points(const std::vector<glm::vec4>& clip, const motor::Viewport& viewport,
                         motor::ProjectionKind kind, ShotCounts& counts) {
    // BEGIN SOLUTION chapter-03
    std::vector<motor::ScreenVertex> seen;
    for (const glm::vec4& c : clip)
        if (motor::in_view_volume(c)) seen.push_back(motor::to_screen(c, viewport, kind));
    counts.points_in_view = static_cast<int>(seen.size());
    float nearest = -1e30f, farthest = 1e30f;
    for (const motor::ScreenVertex& v : seen) {
        nearest = std::max(nearest, v.depth);  // larger depth key = nearer
        farthest = std::min(farthest, v.depth);
    }
    motor::Image image(viewport.width, viewport.height);
    for (const motor::ScreenVertex& v : seen) {
        const float t = nearest > farthest ? (v.depth - farthest) / (nearest - farthest) : 1.0f;
        const auto level = [t](float lo, float hi) { return static_cast<std::uint8_t>(lo + t * (hi - lo)); };
        motor::draw_disc(image, {v.x, v.y}, 1.1f, {level(70, 255), level(50, 215), level(30, 140)});
    }
    return image;
    // END SOLUTION
}
// [points]

// [wireframe]
/// Draws the edges of every triangle that survives clipping. A triangle cut by the near or
/// far plane is drawn as the polygon the cut leaves, so no line ever comes from behind the eye.
void draw_wireframe(motor::Image& image, const motor::Mesh& mesh, const std::vector<glm::vec4>& clip,
                    const motor::Viewport& viewport, motor::ProjectionKind kind, motor::Rgb8 colour,
                    ShotCounts& counts) {
    // BEGIN SOLUTION chapter-03
    for (const motor::Triangle& t : mesh.triangles) {
        const motor::ClippedPolygon polygon =
            motor::clip_triangle({clip[t.corners[0].position], clip[t.corners[1].position],
                                  clip[t.corners[2].position]});
        if (polygon.count == 0) {
            ++counts.triangles_dropped;
            continue;
        }
        const bool cut = polygon.count != 3 || polygon.corners[0].bary != glm::vec3(1, 0, 0) ||
                         polygon.corners[1].bary != glm::vec3(0, 1, 0);
        ++(cut ? counts.triangles_cut : counts.triangles_whole);
        for (int k = 0; k < polygon.count; ++k) {
            const motor::ScreenVertex a = motor::to_screen(polygon.corners[k].clip, viewport, kind);
            const motor::ScreenVertex b =
                motor::to_screen(polygon.corners[(k + 1) % polygon.count].clip, viewport, kind);
            motor::draw_line(image, {a.x, a.y}, {b.x, b.y}, colour);
        }
    }
    // END SOLUTION
}
// [wireframe]

// [naive]
/// The classic mistake, for the figure: every corner divided by its w, no clipping. A
/// corner behind the eye (w < 0) lands mirrored through the centre of the image; the
/// edges that touch one are drawn red.
void draw_wireframe_unclipped(motor::Image& image, const motor::Mesh& mesh,
                              const std::vector<glm::vec4>& clip, const motor::Viewport& viewport,
                              motor::ProjectionKind kind, motor::Rgb8 colour) {
    for (const motor::Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const glm::vec4 a = clip[t.corners[k].position], b = clip[t.corners[(k + 1) % 3].position];
            const bool behind = a.w < 0.0f || b.w < 0.0f;
            const motor::ScreenVertex sa = motor::to_screen(a, viewport, kind);
            const motor::ScreenVertex sb = motor::to_screen(b, viewport, kind);
            motor::draw_line(image, {sa.x, sa.y}, {sb.x, sb.y},
                             behind ? motor::Rgb8{255, 80, 60} : colour);
        }
}
// [naive]

/// A floor of grid x ∈ [−3, 3], z ∈ [−4, 4.8] at height y, reaching behind camera 1 (whose
/// eye is at z = 2). Rows of the grid avoid z = 2, the eye's own plane, where w = 0.
motor::Mesh floor_grid(float y) {
    motor::Mesh floor;
    const int nx = 6, nz = 8;
    for (int k = 0; k <= nz; ++k)
        for (int i = 0; i <= nx; ++i)
            floor.positions.push_back({-3.0f + static_cast<float>(i), y, -4.0f + 1.1f * static_cast<float>(k)});
    floor.groups.push_back({"floor", ""});
    for (int k = 0; k < nz; ++k)
        for (int i = 0; i < nx; ++i) {
            const int a = k * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
            // Counter-clockwise seen from above (+y).
            floor.triangles.push_back({{{{a, -1, -1}, {c, -1, -1}, {b, -1, -1}}}, 0});
            floor.triangles.push_back({{{{b, -1, -1}, {c, -1, -1}, {d, -1, -1}}}, 0});
        }
    return floor;
}

/// Report Fig. 1: the device, its axes, the NDC corners where the viewport puts them,
/// and a zoomed corner showing pixel (0, 0) and its centre.
motor::Svg device_axes_figure(const motor::Viewport& viewport) {
    const double margin = 70, inset_left = 560, zoom = 40;
    motor::Svg svg(860, viewport.height + 2 * margin + 40);
    const double w = viewport.width, h = viewport.height;
    svg.text(margin, 30, "Report Fig. 1: the device, " + std::to_string(viewport.width) + " × " +
                             std::to_string(viewport.height) + " pixels, origin top-left, y down", 16);
    svg.rect(margin, margin, w, h, "#f4f7fb", "#345", 1.5);
    svg.arrow(margin, margin, margin + w + 40, margin, "#c22", 2).text(margin + w + 44, margin + 5, "x", 16, "start", "#c22");
    svg.arrow(margin, margin, margin, margin + h + 40, "#22c", 2).text(margin - 6, margin + h + 56, "y", 16, "middle", "#22c");
    // The NDC corners and centre, sent through the viewport of projection.cpp.
    struct Corner {
        float x, y;
        double dx, dy;
        const char* anchor;
    };
    const Corner corners[] = {{-1, 1, 6, 18, "start"},  {1, 1, -6, 18, "end"}, {-1, -1, 6, -10, "start"},
                              {1, -1, -6, -10, "end"}, {0, 0, 8, -8, "start"}};
    for (const Corner& c : corners) {
        const motor::ScreenVertex d = motor::to_screen({c.x, c.y, 0.0f, 1.0f}, viewport, motor::ProjectionKind::perspective);
        svg.circle(margin + d.x, margin + d.y, 4, "#345");
        svg.text(margin + d.x + c.dx, margin + d.y + c.dy,
                 "NDC (" + num(c.x, 0) + ", " + num(c.y, 0) + ") → (" + num(d.x, 0) + ", " + num(d.y, 0) + ")",
                 12, c.anchor);
    }
    svg.text(margin + w / 2, margin + h + 24, "NDC y = +1 is the top row: the viewport flips y", 12, "middle");
    // The inset: the top-left 4 × 4 pixels, zoomed.
    const double top = margin + 50;
    svg.text(inset_left, top - 12, "the top-left corner, zoomed", 13);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            svg.rect(inset_left + i * zoom, top + j * zoom, zoom, zoom, i == 0 && j == 0 ? "#ffd27f" : "#fff",
                     "#789", 1);
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            svg.circle(inset_left + (i + 0.5) * zoom, top + (j + 0.5) * zoom, 2.5, "#345");
    svg.arrow(inset_left, top, inset_left + 4 * zoom + 24, top, "#c22", 1.5);
    svg.arrow(inset_left, top, inset_left, top + 4 * zoom + 24, "#22c", 1.5);
    for (int i = 0; i <= 4; ++i) svg.text(inset_left + i * zoom, top + 4 * zoom + 16, std::to_string(i), 11, "middle");
    for (int j = 0; j <= 4; ++j) svg.text(inset_left - 6, top + j * zoom + 4, std::to_string(j), 11, "end");
    const double note = top + 4 * zoom + 48;
    svg.text(inset_left, note, "pixel (0, 0) covers [0, 1) × [0, 1)", 12);
    svg.text(inset_left, note + 18, "its centre, where it is sampled: (0.5, 0.5)", 12);
    svg.text(inset_left, note + 36, "pixel (i, j): centre (i + 0.5, j + 0.5)", 12);
    svg.text(inset_left, note + 54, "last pixel (" + std::to_string(viewport.width - 1) + ", " +
                                        std::to_string(viewport.height - 1) + "): centre (" +
                                        num(viewport.width - 0.5) + ", " + num(viewport.height - 0.5) + ")",
             12);
    // A dashed guide from the device's corner to the inset.
    // (the inset's 4 × 4 pixels, at the device's true scale)
    svg.rect(margin, margin, 4, 4, "none", "#c90", 1);
    svg.line(margin + 4, margin, inset_left, top, "#c90", 1, "stroke-dasharray=\"4 3\"");
    svg.line(margin + 4, margin + 4, inset_left, top + 4 * zoom, "#c90", 1, "stroke-dasharray=\"4 3\"");
    return svg;
}

/// The w = 0 problem: the image height y' = f·y/−z of the points of a floor line y = −1,
/// as the line runs from in front of the eye (z < 0) to behind it (z > 0).
motor::Svg w_zero_figure(float focal, float near) {
    motor::Svg svg(760, 440);
    const double left = 80, top = 50, width = 620, height = 320;
    const double z_lo = -3, z_hi = 1.5, y_lo = -6, y_hi = 6;
    const auto px = [&](double z) { return left + (z - z_lo) / (z_hi - z_lo) * width; };
    const auto py = [&](double y) { return top + (y_hi - y) / (y_hi - y_lo) * height; };
    svg.text(left, 30, "A floor line y = −1 seen by an eye at z = 0: image height y' = f·y / −z (f = " +
                           num(focal, 3) + ")", 14);
    svg.rect(px(-near), top, px(z_hi) - px(-near), height, "#fde4e1");  // clipped away
    svg.rect(left, py(1), width, py(-1) - py(1), "#eef6ee");           // the image: |y'| ≤ 1
    svg.rect(left, top, width, height, "none", "#999");
    svg.line(left, py(0), left + width, py(0), "#bbb");
    svg.line(px(0), top, px(0), top + height, "#555", 1.5, "stroke-dasharray=\"5 3\"");
    svg.line(px(-near), top, px(-near), top + height, "#c22", 1.5);
    // The curve, sampled finely on each side of the pole, as short segments (the Svg writer
    // has no path element); a segment leaving the plot is left out. Blue where the point
    // is kept, grey where it is in front of the eye but nearer than the near plane, red
    // behind the eye.
    for (int side = 0; side < 2; ++side) {
        const double a = side == 0 ? z_lo : 1e-3, b = side == 0 ? -1e-3 : z_hi;
        const int steps = 600;
        for (int k = 0; k < steps; ++k) {
            const double z0 = a + (b - a) * k / steps, z1 = a + (b - a) * (k + 1) / steps;
            const double y0 = focal * -1.0 / -z0, y1 = focal * -1.0 / -z1;
            if (y0 < y_lo || y0 > y_hi || y1 < y_lo || y1 > y_hi) continue;
            const char* colour = z1 <= -near ? "#1f77b4" : z1 < 0 ? "#999" : "#d62728";
            svg.line(px(z0), py(y0), px(z1), py(y1), colour, 2);
        }
    }
    svg.text(px(-2.9), py(1) - 6, "the image: −1 ≤ y' ≤ 1", 11, "start", "#393");
    svg.text(px(-near) - 6, top + 16, "near plane z = −" + num(near, 1), 11, "end", "#c22");
    svg.text(px(0) + 6, top + 16, "eye plane z = 0 (w = 0)", 11, "start", "#555");
    svg.text(px(0.75), py(3.4), "behind the eye: y' > 0,", 11, "middle", "#d62728");
    svg.text(px(0.75), py(3.4) + 14, "the floor appears in the sky", 11, "middle", "#d62728");
    svg.text(px(-1.6), py(-2.4), "in front: y' → −∞ as z → 0", 11, "middle", "#1f77b4");
    for (int z = -3; z <= 1; ++z) svg.text(px(z), top + height + 16, num(z, 0), 11, "middle");
    for (int y = -6; y <= 6; y += 2) svg.text(left - 6, py(y) + 4, num(y, 0), 11, "end");
    svg.text(left + width / 2, top + height + 36, "camera-space z of the point (w = −z)", 12, "middle");
    svg.text(left - 50, top + height / 2, "y'", 13, "middle");
    svg.text(left, top + height + 62,
             "Clip before dividing: keep z ≤ −near (z ≥ −w in clip space), cut the edge there, then divide.",
             12);
    return svg;
}

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("chapter-03", "Chapter 03: camera space to clip space to the device, and clipping.",
                              argc, argv, [](motor::Options& cli) {
        const motor::ReportScene scene = motor::report_scene();
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-03", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", std::string(scene.mesh),
                                                "the OBJ, normalised as the bunny is");
        const auto& [width, height] = cli.size("size", {scene.width, scene.height}, "the device; the aspect follows");
        cli.parse();
        const std::filesystem::path out = out_name;

        motor::Stopwatch watch;
        motor::Mesh mesh = motor::load_obj(motor::find_asset(mesh_name, assets));
        motor::normalize_to_unit_radius(mesh, scene.mesh_radius);
        motor::report_stage("load + normalise mesh", watch.ms(),
                            std::to_string(mesh.positions.size()) + " vertices, " +
                                std::to_string(mesh.triangles.size()) + " triangles");

        // [projections]
        const motor::Viewport viewport{width, height};
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const motor::Projection perspective =
            motor::perspective_fov(scene.fovy_degrees, aspect, scene.near, scene.far);
        // The orthographic view volume is as tall as the perspective one at the bunny's
        // centre, 2 units from camera 1: both pictures agree there and differ elsewhere.
        const float distance = 2.0f;
        const motor::Projection orthographic = motor::orthographic(
            distance * std::tan(glm::radians(scene.fovy_degrees) * 0.5f), aspect, scene.near, scene.far);
        // [projections]
        const std::vector<Shot> shots = {
            {"camera1", motor::report_camera(1), perspective},
            {"camera2", motor::report_camera(2), perspective},
            {"camera3", motor::report_camera(3), perspective},
            {"camera2_printed", motor::report_camera(2, motor::Camera2Reading::as_printed), perspective},
            {"ortho", motor::report_camera(1), orthographic},
        };

        const motor::Rgb8 wire_colour{150, 210, 255}, floor_colour{120, 230, 140};
        for (const Shot& shot : shots) {
            watch.restart();
            // [transform]
            const glm::mat4 world_to_clip = motor::projection_matrix(shot.projection) * shot.world_to_camera;
            const std::vector<glm::vec4> clip = motor::transform_positions(mesh, world_to_clip);
            // [transform]
            ShotCounts counts;
            const motor::Image points = draw_points(clip, viewport, shot.projection.kind, counts);
            motor::Image wires(viewport.width, viewport.height);
            draw_wireframe(wires, mesh, clip, viewport, shot.projection.kind, wire_colour, counts);
            motor::report_stage("project " + shot.name, watch.ms(),
                                std::to_string(counts.points_in_view) + " vertices in view; triangles " +
                                    std::to_string(counts.triangles_whole) + " whole, " +
                                    std::to_string(counts.triangles_cut) + " cut, " +
                                    std::to_string(counts.triangles_dropped) + " dropped");
            watch.restart();
            const std::filesystem::path p = out / ("bunny_" + shot.name + "_points.png");
            const std::filesystem::path q = out / ("bunny_" + shot.name + "_wireframe.png");
            motor::write_png(points, p);
            motor::write_png(wires, q);
            motor::report_stage("write", watch.ms(), p.string() + ", " + q.string());
        }

        // The near plane at work: a floor that runs behind camera 1, with and without
        // clipping before the divide, the bunny standing on it.
        watch.restart();
        motor::Mesh floor = floor_grid(motor::bounds(mesh).min.y);
        const glm::mat4 camera1_to_clip = motor::projection_matrix(perspective) * motor::report_camera(1);
        const std::vector<glm::vec4> floor_clip = motor::transform_positions(floor, camera1_to_clip);
        const std::vector<glm::vec4> bunny_clip = motor::transform_positions(mesh, camera1_to_clip);
        ShotCounts floor_counts, bunny_counts;
        motor::Image clipped(viewport.width, viewport.height), naive(viewport.width, viewport.height);
        draw_wireframe(clipped, floor, floor_clip, viewport, perspective.kind, floor_colour, floor_counts);
        draw_wireframe(clipped, mesh, bunny_clip, viewport, perspective.kind, wire_colour, bunny_counts);
        draw_wireframe_unclipped(naive, floor, floor_clip, viewport, perspective.kind, floor_colour);
        draw_wireframe_unclipped(naive, mesh, bunny_clip, viewport, perspective.kind, wire_colour);
        motor::report_stage("floor behind the eye", watch.ms(),
                            "triangles " + std::to_string(floor_counts.triangles_whole) + " whole, " +
                                std::to_string(floor_counts.triangles_cut) + " cut, " +
                                std::to_string(floor_counts.triangles_dropped) + " dropped");
        watch.restart();
        motor::write_png(clipped, out / "near_plane_clipped.png");
        motor::write_png(naive, out / "near_plane_unclipped.png");
        motor::report_stage("write", watch.ms(),
                            (out / "near_plane_clipped.png").string() + ", " +
                                (out / "near_plane_unclipped.png").string());

        watch.restart();
        device_axes_figure(viewport).save(out / "fig1_device_axes.svg");
        w_zero_figure(perspective.focal, perspective.near).save(out / "fig_w_zero.svg");
        motor::report_stage("figures", watch.ms(),
                            (out / "fig1_device_axes.svg").string() + ", " + (out / "fig_w_zero.svg").string());
    });
}
