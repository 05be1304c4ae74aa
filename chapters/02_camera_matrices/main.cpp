// Chapter 02: the world→camera matrices of report eq. (1), the report's three cameras
// (both readings of camera 2), and report Fig. 3, the scene seen from above, drawn from
// the actual numbers.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/cli.hpp"
#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "motor/report.hpp"
#include "motor/timing.hpp"
#include "motor/svg.hpp"

namespace {

/// A number with `decimals` decimals, never "-0.00".
std::string num(double v, int decimals = 2) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
    return s;
}

std::string triple(const glm::vec3& v, int decimals = 2) {
    // Appended piece by piece: the same as a chain of operator+ sets off a false -Wrestrict
    // in GCC 12.
    std::string text = "(";
    text.append(num(v.x, decimals)).append(", ").append(num(v.y, decimals)).append(", ");
    return text.append(num(v.z, decimals)).append(")");
}

void print_matrix(const glm::mat4& m) {
    for (int row = 0; row < 4; ++row) {
        std::printf("      [");
        for (int col = 0; col < 4; ++col) std::printf(" %8s", num(m[col][row], 4).c_str());
        std::printf(" ]\n");
    }
}

/// One camera as the chapter shows it.
struct ShownCamera {
    std::string name;    ///< label
    glm::mat4 matrix;    ///< world→camera
    glm::vec3 eye;       ///< eye in the world
    glm::vec3 forward;   ///< unit view direction in the world
    glm::vec3 up;        ///< the camera's up axis in the world
    glm::vec3 right;     ///< the camera's right axis in the world
    std::string colour;  ///< SVG colour
    bool hollow;         ///< drawn unfilled (the printed camera 2)
};

ShownCamera show(const std::string& name, const glm::mat4& m, const std::string& colour, bool hollow) {
    const motor::CameraFrame frame = motor::frame_of(m);
    return {name, m, motor::eye_position(m), motor::view_direction(m), glm::normalize(frame.up),
            glm::normalize(frame.right), colour, hollow};
}

/// A panel of the figure: world coordinates (a, b) on two axes to page pixels, at one
/// scale for both axes so that angles on the page are angles in the world.
struct Panel {
    double left, top;  ///< the panel's top-left corner on the page
    double a_lo, a_hi, b_lo, b_hi;  ///< world range shown across and up the page
    double scale;      ///< page pixels per world unit
    double width() const { return (a_hi - a_lo) * scale; }
    double height() const { return (b_hi - b_lo) * scale; }
    double page_x(double a) const { return left + (a - a_lo) * scale; }
    double page_y(double b) const { return top + (b_hi - b) * scale; }  // b grows up the page
};

/// Where a marker's label goes, relative to the marker.
struct Label {
    double dx, dy;
    const char* anchor;
};

/// Which world axes a panel shows: page x = world[axis_a]·sign_a, page up = world[axis_b]·sign_b.
struct View {
    int axis_a;
    float sign_a;
    int axis_b;
    float sign_b;
    double a(const glm::vec3& p) const { return sign_a * p[axis_a]; }
    double b(const glm::vec3& p) const { return sign_b * p[axis_b]; }
};

void draw_panel(motor::Svg& svg, const Panel& panel, const View& view, const std::string& title,
                const std::string& axis_a_name, const std::string& axis_b_name,
                const motor::Mesh& mesh, const std::vector<ShownCamera>& cameras,
                const motor::ReportScene& scene, bool wedge_is_horizontal) {
    const double px = panel.scale;
    svg.rect(panel.left, panel.top, panel.width(), panel.height(), "#fbfbfb", "#999", 1);
    // A grid line every world unit.
    for (double g = std::ceil(panel.a_lo); g <= panel.a_hi; g += 1.0)
        svg.line(panel.page_x(g), panel.top, panel.page_x(g), panel.top + panel.height(), "#e6e6e6", 1);
    for (double g = std::ceil(panel.b_lo); g <= panel.b_hi; g += 1.0)
        svg.line(panel.left, panel.page_y(g), panel.left + panel.width(), panel.page_y(g), "#e6e6e6", 1);
    svg.text(panel.left, panel.top - 10, title, 14);
    // World axes through the origin, one unit long.
    const double ox = panel.page_x(0), oy = panel.page_y(0);
    svg.arrow(ox, oy, ox + px, oy, "#444", 1.2).text(ox + px + 4, oy + 4, axis_a_name, 11);
    svg.arrow(ox, oy, ox, oy - px, "#444", 1.2).text(ox + 4, oy - px - 4, axis_b_name, 11);

    // The bunny's footprint: every vertex, and the normalised bounding box.
    for (const glm::vec3& p : mesh.positions)
        svg.circle(panel.page_x(view.a(p)), panel.page_y(view.b(p)), 0.7, "#b08060");
    const motor::Bounds box = motor::bounds(mesh);
    const double a0 = view.a(box.min), a1 = view.a(box.max), b0 = view.b(box.min), b1 = view.b(box.max);
    svg.polygon(num(panel.page_x(a0), 1) + "," + num(panel.page_y(b0), 1) + " " +
                    num(panel.page_x(a1), 1) + "," + num(panel.page_y(b0), 1) + " " +
                    num(panel.page_x(a1), 1) + "," + num(panel.page_y(b1), 1) + " " +
                    num(panel.page_x(a0), 1) + "," + num(panel.page_y(b1), 1),
                "none", "#b08060", 1);

    // The cameras: eye, view direction, and the 60° field of view as a wedge.
    const float half = glm::radians(scene.fovy_degrees) * 0.5f;
    const float reach = 1.6f;  // wedge length in world units
    for (const ShownCamera& c : cameras) {
        const glm::vec3 side = wedge_is_horizontal ? c.right : c.up;
        const glm::vec3 e1 = c.eye + reach * (std::cos(half) * c.forward + std::sin(half) * side);
        const glm::vec3 e2 = c.eye + reach * (std::cos(half) * c.forward - std::sin(half) * side);
        const double ex = panel.page_x(view.a(c.eye)), ey = panel.page_y(view.b(c.eye));
        svg.polygon(num(ex, 1) + "," + num(ey, 1) + " " + num(panel.page_x(view.a(e1)), 1) + "," +
                        num(panel.page_y(view.b(e1)), 1) + " " + num(panel.page_x(view.a(e2)), 1) +
                        "," + num(panel.page_y(view.b(e2)), 1),
                    c.hollow ? "none" : c.colour + "18", c.colour, 1);
        const glm::vec3 tip = c.eye + 0.8f * c.forward;
        svg.arrow(ex, ey, panel.page_x(view.a(tip)), panel.page_y(view.b(tip)), c.colour, 2);
        svg.circle(ex, ey, 5, c.hollow ? "#fff" : c.colour, c.colour);
    }
    // The lights.
    for (const motor::ReportLight& light : scene.lights) {
        const glm::vec3 rgb = light.color * 255.0f;
        const std::string fill = "rgb(" + num(rgb.r, 0) + "," + num(rgb.g, 0) + "," + num(rgb.b, 0) + ")";
        svg.circle(panel.page_x(view.a(light.position)), panel.page_y(view.b(light.position)), 7, fill,
                   "#c90");
    }
}

/// Short tags beside the camera and light markers of one panel ("1", "2", ... "white").
void tag_panel(motor::Svg& svg, const Panel& panel, const View& view,
               const std::vector<ShownCamera>& cameras, const std::vector<std::string>& camera_tags,
               const std::vector<Label>& camera_places, const motor::ReportScene& scene,
               const std::vector<Label>& light_places) {
    for (std::size_t i = 0; i < cameras.size(); ++i) {
        const Label& l = camera_places[i];
        svg.text(panel.page_x(view.a(cameras[i].eye)) + l.dx, panel.page_y(view.b(cameras[i].eye)) + l.dy,
                 camera_tags[i], 12, l.anchor, cameras[i].colour);
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const motor::ReportLight& light = scene.lights[i];
        const Label& l = light_places[i];
        svg.text(panel.page_x(view.a(light.position)) + l.dx, panel.page_y(view.b(light.position)) + l.dy,
                 std::string(light.name), 12, l.anchor, "#963");
    }
}

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("chapter-02", "Chapter 02: the world-to-camera matrices of eq. (1) and Fig. 3.",
                              argc, argv, [](motor::Options& cli) {
        const motor::ReportScene scene = motor::report_scene();
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-02", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", std::string(scene.mesh), "the OBJ drawn in Fig. 3");
        cli.parse();
        const std::filesystem::path out = out_name;

        motor::Stopwatch watch;
        motor::Mesh mesh = motor::load_obj(motor::find_asset(mesh_name, assets));
        motor::normalize_to_unit_radius(mesh, scene.mesh_radius);
        motor::report_stage("load + normalise mesh", watch.ms(),
                            std::to_string(mesh.positions.size()) + " vertices");

        watch.restart();
        // [camera2_from_frame]
        // Camera 2 rebuilt from its frame: an eye at (−1, −0.5, √3), 2 units from the y
        // axis, turned 30° about y, looking at the point of the y axis at its own height.
        const glm::vec3 eye2(-1.0f, -0.5f, std::sqrt(3.0f));
        const glm::mat4 camera2 = motor::look_at(eye2, {0.0f, -0.5f, 0.0f}, {0.0f, 1.0f, 0.0f});
        // [camera2_from_frame]
        const std::vector<ShownCamera> cameras = {
            show("camera 1", motor::report_camera(1), "#1f77b4", false),
            show("camera 2", motor::report_camera(2), "#2ca02c", false),
            show("camera 2 as printed", motor::report_camera(2, motor::Camera2Reading::as_printed),
                 "#d62728", true),
            show("camera 3", motor::report_camera(3), "#9467bd", false),
        };
        motor::report_stage("cameras", watch.ms(), std::to_string(cameras.size()) + " matrices");

        std::printf("\nWorld→camera matrices, eq. (1) [[M_cᵀ, M_cᵀ·o_w], [0, 1]]:\n");
        for (const ShownCamera& c : cameras) {
            std::printf("\n  %s\n", c.name.c_str());
            print_matrix(c.matrix);
            std::printf("    eye (world)            %s\n", triple(c.eye, 4).c_str());
            std::printf("    view direction (world) %s\n", triple(c.forward, 4).c_str());
            std::printf("    orthonormality error   %s\n",
                        num(motor::orthonormality_error(motor::frame_of(c.matrix)), 6).c_str());
        }
        float largest = 0.0f;
        const glm::mat4 intended = motor::report_camera(2);
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row)
                largest = std::max(largest, std::abs(camera2[col][row] - intended[col][row]));
        std::printf("\n  camera 2 from look_at(eye %s, target (0, -0.5, 0), up y): largest difference"
                    " from report_camera(2) %.2g\n",
                    triple(eye2, 4).c_str(), static_cast<double>(largest));
        const float printed_c = 0.86f, printed_s = 0.5f;
        std::printf("  printed camera 2 rotation: 0.86² + 0.5² = %.4f (a rotation needs 1);"
                    " cos 30° = %.4f\n",
                    static_cast<double>(printed_c * printed_c + printed_s * printed_s),
                    std::cos(glm::radians(30.0)));

        watch.restart();
        // The figure: the scene from above (left) and from the side (right).
        motor::Svg svg(830, 700);
        svg.text(20, 28, "Report Fig. 3: the scene, from the numbers of camera.hpp and report.hpp", 16);
        const Panel top{30, 80, -3.0, 3.0, -3.0, 3.0, 60.0};
        const Panel side{440, 80, -3.0, 3.0, -6.0, 3.0, 43.0};
        // Seen from above (+y): x to the right, −z up the page (z grows down the page).
        const View from_above{0, 1.0f, 2, -1.0f};
        // Seen from −x: z to the right, y up the page.
        const View from_side{2, 1.0f, 1, 1.0f};
        draw_panel(svg, top, from_above, "from above (looking down −y): x right, −z up", "x", "−z",
                   mesh, cameras, scene, true);
        draw_panel(svg, side, from_side, "from the side (looking along +x): z right, y up", "z", "y",
                   mesh, cameras, scene, false);
        // Tags, in the order of `cameras` (1, 2, 2 as printed, 3) and of the lights.
        const std::vector<std::string> tags = {"1", "2", "2 as printed", "3"};
        tag_panel(svg, top, from_above, cameras, tags,
                  {{9, 16, "start"}, {-9, -6, "end"}, {-9, 16, "end"}, {9, -6, "start"}}, scene,
                  {{0, -12, "middle"}, {0, -12, "middle"}});
        tag_panel(svg, side, from_side, cameras, tags,
                  {{9, 16, "start"}, {9, 16, "start"}, {9, 16, "start"}, {-9, 16, "end"}}, scene,
                  {{0, -12, "middle"}, {0, -12, "end"}});
        // The legend: every marker's numbers.
        double y = 500;
        for (const ShownCamera& c : cameras) {
            svg.circle(36, y - 4, 5, c.hollow ? "#fff" : c.colour, c.colour);
            svg.text(48, y, c.name + " " + triple(c.eye) + ", looking along " + triple(c.forward), 12,
                     "start", c.colour);
            y += 18;
        }
        for (const motor::ReportLight& light : scene.lights) {
            const glm::vec3 rgb = light.color * 255.0f;
            svg.circle(36, y - 4, 6, "rgb(" + num(rgb.r, 0) + "," + num(rgb.g, 0) + "," + num(rgb.b, 0) + ")", "#c90");
            svg.text(48, y, std::string(light.name) + " light " + triple(light.position, 0) + ", colour " +
                                triple(light.color, 0), 12, "start", "#963");
            y += 18;
        }
        svg.text(30, y + 14,
                 "Wedges: the 60° field of view, across (left) and up-down (right). Camera 2 as printed, "
                 "translation (0, 5, −2),",
                 12);
        svg.text(30, y + 32,
                 "is 5 units below the bunny (unfilled wedge, lower right) and sees none of it; read as "
                 "(0, 0.5, −2) it looks at the bunny",
                 12);
        svg.text(30, y + 50,
                 "from half a unit below its centre. Dots: the normalised bunny's vertices; box: its "
                 "bounding box. Grid: 1 unit.",
                 12);
        const std::filesystem::path figure = out / "fig3_scene_layout.svg";
        svg.save(figure);
        motor::report_stage("figure 3", watch.ms(), figure.string());
    });
}
