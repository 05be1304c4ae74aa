// mistakes: the pictures of the classic mistakes (make mistakes), one PNG a mistake, each
// the right picture (left) beside the mistaken one (right), written to
// OUT/chapter-NN/mistake_*.png for the chapters' pages. Each mistake is made here on
// purpose, in a few lines, next to the library's right way; the graded suites test for
// each (tests/NN_name/classic_mistakes_test.cpp).
//
// Usage: mistakes [--assets DIR] [--out DIR]   (default out/, i.e. out/chapter-NN/)

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/canvas.hpp"
#include "motor/cli.hpp"
#include "motor/controls.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "motor/timing.hpp"
#include "motor/texture.hpp"
#include "motor/transform.hpp"

namespace {

namespace fs = std::filesystem;
using namespace motor;

constexpr int size = 400;

/// Two pictures side by side, 8 px of grey between them.
Image pair(const Image& right_way, const Image& mistake) {
    Image out(right_way.width + 8 + mistake.width, std::max(right_way.height, mistake.height), {64, 64, 64});
    for (int y = 0; y < right_way.height; ++y)
        for (int x = 0; x < right_way.width; ++x) out.at(x, y) = right_way.at(x, y);
    for (int y = 0; y < mistake.height; ++y)
        for (int x = 0; x < mistake.width; ++x) out.at(right_way.width + 8 + x, y) = mistake.at(x, y);
    return out;
}

void save(const Image& image, const fs::path& out, const std::string& chapter, const std::string& name) {
    const fs::path path = out / ("chapter-" + chapter) / ("mistake_" + name + ".png");
    fs::create_directories(path.parent_path());
    write_png(image, path);
    std::printf("  wrote %s\n", path.string().c_str());
}

Mesh bunny(const std::string& assets) {
    Mesh mesh = load_obj(find_asset("meshes/bunny.obj", assets));
    normalize_to_unit_radius(mesh, 1.0f);
    ensure_vertex_normals(mesh, NormalWeighting::area, false);
    return mesh;
}

/// The bunny seen through `world_to_clip`, lit by a white light at the eye with `normals`
/// (one per face), depth-tested with `nearer(key, stored)`.
template <class Nearer>
Image lit_faces(const Mesh& mesh, const glm::mat4& world_to_camera, const std::vector<glm::vec3>& normals, Nearer nearer,
                float clear_to = -std::numeric_limits<float>::infinity()) {
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * world_to_camera;
    const glm::mat3 to_camera_normal = normal_matrix(world_to_camera);
    std::vector<glm::vec3> colour(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto p = triangle_positions(mesh, mesh.triangles[t]);
        const glm::vec3 centre = glm::vec3(world_to_camera * glm::vec4((p[0] + p[1] + p[2]) / 3.0f, 1.0f));
        const glm::vec3 n = to_camera_normal * normals[t];  // not renormalised: a mistake may live in its length
        colour[t] = glm::vec3(0.08f) + 0.85f * std::max(glm::dot(n, glm::normalize(-centre)), 0.0f) * glm::vec3(1.0f, 0.9f, 0.75f);
    }
    Framebuffer fb(size, size);
    std::fill(fb.depth.begin(), fb.depth.end(), clear_to);
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  float& stored = fb.depth[fb.index(f.x, f.y)];
                  if (!nearer(f.depth, stored)) return;
                  stored = f.depth;
                  fb.color[fb.index(f.x, f.y)] = colour[static_cast<std::size_t>(t)];
              });
    return fb.to_image();
}

bool right_depth(float key, float stored) { return key > stored; }

std::vector<glm::vec3> unit_face_normals(const Mesh& mesh) { return face_normals(mesh); }

glm::mat4 transposed_block(glm::mat4 m) {
    const glm::mat4 copy = m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = copy[r][c];
    m[3] = glm::vec4(glm::mat3(m) * -frame_of(copy).origin, 1.0f);
    return m;
}

/// Chapter 01's front view: drop z, fit the unit disc, y up.
glm::vec2 front(const glm::vec3& p) { return {200.0f + 180.0f * p.x, 200.0f - 180.0f * p.y}; }

Image wireframe(const Mesh& mesh, int shift) {
    Image image(size, size, {16, 16, 24});
    const int n = static_cast<int>(mesh.positions.size());
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = (t.corners[k].position + shift) % n, b = (t.corners[(k + 1) % 3].position + shift) % n;
            draw_line(image, front(mesh.positions[a]), front(mesh.positions[b]), {235, 235, 235});
        }
    return image;
}

/// Chapter 03's points: every vertex in view as a dot, projected by `project`.
template <class Project>
Image points(const Mesh& mesh, const glm::mat4& world_to_camera, Project project) {
    Image image(size, size, {16, 16, 24});
    const float f = perspective_fov(60.0f, 1.0f, 0.1f, 100.0f).focal;
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 c(world_to_camera * glm::vec4(p, 1.0f));
        const glm::vec2 ndc = project(c, f);
        draw_disc(image, {(ndc.x + 1.0f) * 0.5f * size, (1.0f - ndc.y) * 0.5f * size}, 1.1f, {255, 215, 140});
    }
    return image;
}

/// The mesh written as an OBJ with relative indices, each face right after the last vertex
/// it uses (as a streaming exporter writes it); `defined[f]` receives how many vertices
/// were defined before face line f.
std::string relative_obj(const Mesh& mesh, std::vector<int>& defined) {
    std::vector<std::vector<std::size_t>> after(mesh.positions.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& c = mesh.triangles[t].corners;
        after[static_cast<std::size_t>(std::max({c[0].position, c[1].position, c[2].position}))].push_back(t);
    }
    std::string text;
    char line[128];
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", double(p.x), double(p.y), double(p.z));
        text += line;
        const int count = static_cast<int>(i) + 1;
        for (const std::size_t t : after[i]) {
            const auto& c = mesh.triangles[t].corners;
            std::snprintf(line, sizeof line, "f %d %d %d\n", c[0].position - count, c[1].position - count,
                          c[2].position - count);
            text += line;
            defined.push_back(count);
        }
    }
    return text;
}

/// A 64 × 64 texture that shows which way is up: a blue F on cream, a red band along the
/// top of the image (v = 1).
Texture f_texture() {
    Image image(64, 64, {235, 225, 200});
    const auto fill = [&](int x0, int y0, int x1, int y1, Rgb8 c) {
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) image.at(x, y) = c;
    };
    fill(0, 0, 64, 6, {200, 40, 40});
    fill(18, 14, 28, 54, {40, 60, 140});
    fill(18, 14, 48, 23, {40, 60, 140});
    fill(18, 30, 42, 38, {40, 60, 140});
    return texture_from_image(image);
}

/// The cube of cube.obj tilted towards the eye and turned, every face textured with the F,
/// each face a little darker the more it turns away.
Image f_cube(const Mesh& cube) {
    const glm::mat4 view = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.4f)) * rotation_x(25.0f) * rotation_y(-35.0f);
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * view;
    const std::vector<glm::vec3> normals = face_normals(cube);
    Framebuffer fb(size, size);
    fb.clear({0.07f, 0.07f, 0.09f});
    draw_textured_mesh(cube, transform_positions(cube, to_clip), ProjectionKind::perspective, {}, f_texture(),
                       Sampler{Filter::bilinear, Wrap::clamp}, glm::vec3(0.5f), fb, nullptr,
                       [&](int t, const Fragment&, glm::vec3 albedo) {
                           const glm::vec3 n = glm::mat3(view) * normals[static_cast<std::size_t>(t)];
                           return albedo * (0.45f + 0.55f * std::max(n.z, 0.0f));
                       });
    return fb.to_image();
}

void chapter01(const Mesh& mesh, const std::string& assets, const fs::path& out) {
    save(pair(wireframe(mesh, 0), wireframe(mesh, 1)), out, "01", "obj_off_by_one");
    // Relative indices read back by the loader (right), or counted back from the end of
    // the file (the mistake): a face written after `defined` vertices shifts by n − defined.
    std::vector<int> defined;
    const Mesh relative = parse_obj(relative_obj(mesh, defined), "relative.obj");
    Mesh from_the_end = relative;
    const int n = static_cast<int>(mesh.positions.size());
    for (std::size_t t = 0; t < from_the_end.triangles.size(); ++t)
        for (Corner& c : from_the_end.triangles[t].corners) c.position += n - defined[t];
    save(pair(wireframe(relative, 0), wireframe(from_the_end, 0)), out, "01", "obj_negative_from_the_end");
    // The uvs as the loader stores them (right), or flipped once more to 1 − v (the mistake):
    // the sampler's own flip then turns every face's texture upside down.
    const Mesh cube = load_obj(find_asset("meshes/cube.obj", assets));
    Mesh flipped = cube;
    for (glm::vec2& uv : flipped.uvs) uv.y = 1.0f - uv.y;
    save(pair(f_cube(cube), f_cube(flipped)), out, "01", "obj_uv_flipped");
}

/// Camera space from above: every vertex at its camera (x, z), 45 px a unit, the eye a
/// white disc in the middle looking up the picture (−z up), its 60° field of view two lines.
Image plan(const Mesh& mesh, const glm::mat4& world_to_camera) {
    Image image(size, size, {16, 16, 24});
    const glm::vec2 eye(200.0f, 200.0f);
    const float reach = 200.0f * std::tan(glm::radians(30.0f));
    draw_line(image, eye, eye + glm::vec2(-reach, -200.0f), {110, 110, 140});
    draw_line(image, eye, eye + glm::vec2(reach, -200.0f), {110, 110, 140});
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 c(world_to_camera * glm::vec4(p, 1.0f));
        draw_disc(image, eye + 45.0f * glm::vec2(c.x, c.z), 1.1f, {255, 215, 140});
    }
    draw_disc(image, eye, 5.0f, {255, 255, 255});
    return image;
}

void chapter02(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 two = report_camera(2);
    const auto normals = unit_face_normals(mesh);
    save(pair(lit_faces(mesh, two, normals, right_depth), lit_faces(mesh, transposed_block(two), normals, right_depth)), out,
         "02", "camera_transposed");
    // A camera turned and moved: camera 2 seen from farther off to the side.
    const glm::mat4 side = look_at(glm::vec3(2.5f, 0.8f, 2.5f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    glm::mat4 unrotated = side;
    unrotated[3] = glm::vec4(-frame_of(side).origin, 1.0f);
    save(pair(lit_faces(mesh, side, normals, right_depth), lit_faces(mesh, unrotated, normals, right_depth)), out, "02",
         "translation_not_rotated");
    // The eye's sign: M_cᵀ·e instead of M_cᵀ·(−e). Drawn from above in camera space, where
    // the empty picture comes from.
    glm::mat4 eye_sign = side;
    eye_sign[3] = glm::vec4(glm::mat3(side) * frame_of(side).origin, 1.0f);
    save(pair(plan(mesh, side), plan(mesh, eye_sign)), out, "02", "eye_wrong_sign");
    // m[row][3] for m[3][row]: the translation in the bottom row, where it feeds w and
    // no longer moves x, y, z.
    glm::mat4 bottom_row = side;
    for (int row = 0; row < 3; ++row) {
        bottom_row[row][3] = side[3][row];
        bottom_row[3][row] = 0.0f;
    }
    save(pair(plan(mesh, side), plan(mesh, bottom_row)), out, "02", "translation_in_bottom_row");
    // right = back × up instead of up × back: a left-handed frame, the world mirrored.
    CameraFrame mirrored = frame_of(side);
    mirrored.right = glm::normalize(glm::cross(mirrored.back, glm::vec3(0, 1, 0)));
    save(pair(lit_faces(mesh, side, normals, right_depth), lit_faces(mesh, world_to_camera(mirrored), normals, right_depth)),
         out, "02", "look_at_left_handed");
}

/// A square floor (y = −2.5, side 10, turned 35° about y, two triangles) seen from the
/// origin, coloured in bands half a unit of depth deep, the depth read back from the key: the
/// library's 1/z (right), or −z interpolated across each triangle as if it were affine on
/// the screen.
Image depth_bands(bool z_as_key) {
    std::array<glm::vec3, 4> p;
    for (int k = 0; k < 4; ++k) {
        const float a = glm::radians(35.0f + 90.0f * float(k));
        p[static_cast<std::size_t>(k)] = glm::vec3(7.07f * std::sin(a), -2.5f, -9.0f + 7.07f * std::cos(a));
    }
    const int triangles[2][3] = {{0, 2, 1}, {0, 3, 2}};
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f));
    RasterOptions options;
    options.interpolation = Interpolation::affine;  // screen weights, for the mistaken key
    Framebuffer fb(size, size);
    fb.clear({0.07f, 0.07f, 0.09f});
    EdgeBuffer edges;
    for (const auto& t : triangles) {
        std::array<glm::vec4, 3> clip;
        for (int k = 0; k < 3; ++k) clip[k] = to_clip * glm::vec4(p[static_cast<std::size_t>(t[k])], 1.0f);
        draw_triangle(clip, ProjectionKind::perspective, Viewport{size, size}, options, edges, [&](const Fragment& f) {
            const float depth = z_as_key ? f.bary.x * clip[0].w + f.bary.y * clip[1].w + f.bary.z * clip[2].w : 1.0f / f.depth;
            const float shade = 1.0f - 0.05f * depth;
            fb.color[fb.index(f.x, f.y)] =
                shade * (int(std::floor(2.0f * depth)) % 2 == 0 ? glm::vec3(0.95f, 0.75f, 0.35f) : glm::vec3(0.3f, 0.4f, 0.75f));
        });
    }
    return fb.to_image();
}

void chapter03(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 one = report_camera(1);
    const auto right = [](glm::vec3 c, float f) { return project_point(c, f); };
    const auto by_z = [](glm::vec3 c, float f) { return glm::vec2(c.x * f / c.z, c.y * f / c.z); };
    const auto no_flip = [](glm::vec3 c, float f) { return glm::vec2(1.0f, -1.0f) * project_point(c, f); };
    save(pair(points(mesh, one, right), points(mesh, one, by_z)), out, "03", "divide_by_z");
    save(pair(points(mesh, one, right), points(mesh, one, no_flip)), out, "03", "y_not_flipped");
    save(pair(depth_bands(false), depth_bands(true)), out, "03", "depth_key_z");
}

/// A fan of 16 triangles on a 50 × 50 device, its hub and every rim corner on a pixel
/// centre, and every spoke in a direction (2:0, 2:1, 1:1, …) that runs through a row of
/// further pixel centres: the centres a fill rule must give to exactly one side.
std::vector<std::array<glm::vec2, 3>> centre_fan() {
    const glm::vec2 hub(25.5f, 25.5f);
    const int rim[16][2] = {{20, 0},  {18, 9},   {14, 14},  {9, 18},   {0, 20},  {-8, 16},  {-14, 14}, {-18, 9},
                            {-20, 0}, {-18, -9}, {-14, -14}, {-9, -18}, {0, -20}, {8, -16}, {14, -14}, {18, -9}};
    std::vector<std::array<glm::vec2, 3>> fan;
    for (int k = 0; k < 16; ++k) {
        const int* a = rim[k];
        const int* b = rim[(k + 1) % 16];
        fan.push_back({hub, hub + glm::vec2(a[0], a[1]), hub + glm::vec2(b[0], b[1])});
    }
    return fan;
}

/// How many triangles cover each pixel of the fan: through the library's scan converter
/// (right), or with every centre on an edge counted in (`inclusive`, e ≥ 0) or out (e > 0).
std::vector<int> fan_hits(const std::vector<std::array<glm::vec2, 3>>& fan, bool library, bool inclusive) {
    const int n = 50;
    std::vector<int> hits(n * n, 0);
    EdgeBuffer edges;
    for (const auto& t : fan) {
        if (library) {
            const std::array<ScreenVertex, 3> v{ScreenVertex{t[0].x, t[0].y, 1, 1}, ScreenVertex{t[1].x, t[1].y, 1, 1},
                                                ScreenVertex{t[2].x, t[2].y, 1, 1}};
            scan_triangle(v, {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}, Viewport{n, n}, {}, edges,
                          [&](const Fragment& f) { ++hits[static_cast<std::size_t>(f.y * n + f.x)]; });
            continue;
        }
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {  // the mistake: the edge functions' sign alone, no tie rule
                const glm::vec2 p(x + 0.5f, y + 0.5f);
                bool in = true;  // these triangles have a positive signed_double_area: e > 0 inside
                for (int k = 0; k < 3; ++k) {
                    const glm::vec2 a = t[k], b = t[(k + 1) % 3];
                    const float e = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
                    in = in && (inclusive ? e >= 0.0f : e > 0.0f);
                }
                if (in) ++hits[static_cast<std::size_t>(y * n + x)];
            }
    }
    return hits;
}

/// Each of the 50 × 50 pixels drawn 8 × 8, coloured by its count as in chapter 04's figures:
/// white none, blue once, orange twice, red three or more, black a gap (a pixel the right
/// fill covers that this one leaves empty); the triangles' edges as dark lines.
Image zoomed_hits(const std::vector<int>& hits, const std::vector<int>& right,
                  const std::vector<std::array<glm::vec2, 3>>& fan) {
    const int n = 50, zoom = 8;
    Image image(n * zoom, n * zoom);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::size_t i = static_cast<std::size_t>(y * n + x);
            const int h = hits[i];
            const Rgb8 c = h == 0 ? (right[i] > 0 ? Rgb8{0, 0, 0} : Rgb8{235, 235, 235})
                           : h == 1 ? Rgb8{150, 190, 240}
                           : h == 2 ? Rgb8{250, 160, 40}
                                    : Rgb8{210, 30, 40};
            for (int v = 0; v < zoom; ++v)
                for (int u = 0; u < zoom; ++u) {
                    const bool border = u == 0 || v == 0;
                    image.at(x * zoom + u, y * zoom + v) =
                        border ? Rgb8{static_cast<unsigned char>(c.r * 3 / 4), static_cast<unsigned char>(c.g * 3 / 4),
                                      static_cast<unsigned char>(c.b * 3 / 4)}
                               : c;
                }
        }
    // The spokes stop short of the hub, so that its own pixel's colour shows.
    for (const auto& t : fan)
        for (int k = 0; k < 3; ++k) {
            glm::vec2 a = t[k] * float(zoom), b = t[(k + 1) % 3] * float(zoom);
            if (t[k] == t[0]) a += 7.0f * glm::normalize(b - a);
            if (t[(k + 1) % 3] == t[0]) b += 7.0f * glm::normalize(a - b);
            draw_line(image, a, b, {30, 30, 70});
        }
    return image;
}

/// A floor (y = −1, z from −1.2 to −30, two triangles) and a wall leaning across it, seen
/// from the origin; the depth key the library's 1/z (right), or z = w blended with the
/// screen's weights and then inverted (the mistake). The colours come from the
/// perspective-correct weights in both, so only the depth differs.
Image floor_and_wall(bool z_on_the_screen) {
    const std::array<glm::vec3, 7> p{glm::vec3(-5, -1, -1.2f), glm::vec3(5, -1, -1.2f), glm::vec3(5, -1, -30),
                                     glm::vec3(-5, -1, -30),   glm::vec3(-4, -3, -3),   glm::vec3(4, -3, -14),
                                     glm::vec3(0, 3, -8)};
    const int triangles[3][3] = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}};
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f));
    RasterOptions options;
    if (z_on_the_screen) options.interpolation = Interpolation::affine;
    Framebuffer fb(size, size);
    fb.clear({0.07f, 0.07f, 0.09f});
    EdgeBuffer edges;
    for (int t = 0; t < 3; ++t) {
        std::array<glm::vec4, 3> clip;
        std::array<glm::vec3, 3> world;
        for (int k = 0; k < 3; ++k) {
            world[k] = p[static_cast<std::size_t>(triangles[t][k])];
            clip[k] = to_clip * glm::vec4(world[k], 1.0f);
        }
        draw_triangle(clip, ProjectionKind::perspective, Viewport{size, size}, options, edges, [&](const Fragment& f) {
            float key = f.depth;
            glm::vec3 b = f.bary;
            if (z_on_the_screen) {
                key = 1.0f / (b.x * clip[0].w + b.y * clip[1].w + b.z * clip[2].w);
                b = glm::vec3(b.x / clip[0].w, b.y / clip[1].w, b.z / clip[2].w);
                b /= b.x + b.y + b.z;
            }
            if (!fb.depth_test(f.x, f.y, key)) return;
            const glm::vec3 q = b.x * world[0] + b.y * world[1] + b.z * world[2];
            glm::vec3 c(0.95f, 0.55f, 0.15f);
            if (t < 2) c = (int(std::floor(q.x)) + int(std::floor(q.z))) % 2 == 0 ? glm::vec3(0.85f) : glm::vec3(0.25f, 0.35f, 0.6f);
            fb.color[fb.index(f.x, f.y)] = c;
        });
    }
    return fb.to_image();
}

void chapter04(const Mesh& mesh, const fs::path& out) {
    const auto fan = centre_fan();
    const std::vector<int> right = fan_hits(fan, true, false);
    save(pair(zoomed_hits(right, right, fan), zoomed_hits(fan_hits(fan, false, true), right, fan)), out, "04",
         "fill_rule_double_hits");
    save(pair(zoomed_hits(right, right, fan), zoomed_hits(fan_hits(fan, false, false), right, fan)), out, "04",
         "fill_rule_gaps");
    save(pair(floor_and_wall(false), floor_and_wall(true)), out, "04", "z_interpolated_on_the_screen");
    const glm::mat4 one = report_camera(1);
    const auto normals = unit_face_normals(mesh);
    const auto wrong_way = [](float key, float stored) { return stored == -std::numeric_limits<float>::infinity() || key < stored; };
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, normals, wrong_way)), out, "04",
         "depth_compared_wrong_way");
    // Cleared to 1, the far value of OpenGL's "less" convention, with Motor's "greater" on
    // 1/z: only what is nearer than z = −1 ever draws. A camera 1.5 units from the bunny's
    // centre shows which part that is.
    glm::mat4 close = glm::mat4(1.0f);
    close[3] = glm::vec4(0.0f, 0.0f, -1.5f, 1.0f);
    save(pair(lit_faces(mesh, close, normals, right_depth), lit_faces(mesh, close, normals, right_depth, 1.0f)), out, "04",
         "depth_cleared_wrong");
}

/// The mesh seen through `world_to_camera`, lit by a white light at the eye at its vertices
/// with `normals` (one per position, used as they are: a mistake may live in their length),
/// the colours blended across each triangle, depth-tested.
Image lit_vertices(const Mesh& mesh, const glm::mat4& world_to_camera, const std::vector<glm::vec3>& normals) {
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * world_to_camera;
    const glm::mat3 to_camera_normal = normal_matrix(world_to_camera);
    std::vector<glm::vec3> colour(mesh.positions.size());
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        const glm::vec3 c(world_to_camera * glm::vec4(mesh.positions[v], 1.0f));
        const float lit = std::max(glm::dot(to_camera_normal * normals[v], glm::normalize(-c)), 0.0f);
        colour[v] = glm::vec3(0.08f) + 0.85f * lit * glm::vec3(1.0f, 0.9f, 0.75f);
    }
    Framebuffer fb(size, size);
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const auto& c = mesh.triangles[static_cast<std::size_t>(t)].corners;
                  fb.color[fb.index(f.x, f.y)] = interpolate({colour[static_cast<std::size_t>(c[0].position)],
                                                              colour[static_cast<std::size_t>(c[1].position)],
                                                              colour[static_cast<std::size_t>(c[2].position)]},
                                                             f.bary);
              });
    return fb.to_image();
}

/// A slab 2.4 wide and deep, 0.3 thick, each of its 6 faces two triangles, corners shared:
/// at every corner a big top face meets two thin sides.
Mesh slab() {
    Mesh m;
    m.groups.push_back({});
    for (int k = 0; k < 8; ++k)
        m.positions.emplace_back(k & 1 ? 1.2f : -1.2f, k & 2 ? 0.15f : -0.15f, k & 4 ? 1.2f : -1.2f);
    const int quads[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
    for (const auto& q : quads) {
        m.triangles.push_back({{Corner{q[0]}, Corner{q[1]}, Corner{q[2]}}, 0});
        m.triangles.push_back({{Corner{q[0]}, Corner{q[2]}, Corner{q[3]}}, 0});
    }
    return m;
}

void chapter05(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 one = report_camera(1);
    const auto normals = unit_face_normals(mesh);
    std::vector<glm::vec3> inward, unnormalised;
    for (const Triangle& t : mesh.triangles) {
        const auto p = triangle_positions(mesh, t);
        inward.push_back(glm::normalize(glm::cross(p[2] - p[0], p[1] - p[0])));
        unnormalised.push_back(glm::cross(p[1] - p[0], p[2] - p[0]) * 400.0f);  // length 2·area, scaled to show
    }
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, inward, right_depth)), out, "05",
         "cross_product_swapped");
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, unnormalised, right_depth)), out, "05",
         "normals_not_normalised");
    // Vertex normals: the area-weighted sum normalised (right), or left at its length (the
    // mistake), scaled so that the mean length is 1.
    const std::vector<glm::vec3> area = vertex_normals(mesh, NormalWeighting::area);
    std::vector<glm::vec3> sums(mesh.positions.size(), glm::vec3(0.0f));
    for (const Triangle& t : mesh.triangles) {
        const auto p = triangle_positions(mesh, t);
        for (const Corner& c : t.corners) sums[static_cast<std::size_t>(c.position)] += glm::cross(p[1] - p[0], p[2] - p[0]);
    }
    float mean = 0.0f;
    for (const glm::vec3& n : sums) mean += glm::length(n) / float(sums.size());
    for (glm::vec3& n : sums) n /= mean;
    save(pair(lit_vertices(mesh, one, area), lit_vertices(mesh, one, sums)), out, "05", "vertex_normal_not_normalised");
    // Area weighting (right), or each face normal made unit before the sum (the mistake).
    const Mesh box = slab();
    const glm::mat4 above = look_at(glm::vec3(1.6f, 2.2f, 3.0f), glm::vec3(0.0f, -0.2f, 0.0f), glm::vec3(0, 1, 0));
    std::vector<glm::vec3> equal(box.positions.size(), glm::vec3(0.0f));
    for (const Triangle& t : box.triangles)
        for (const Corner& c : t.corners) equal[static_cast<std::size_t>(c.position)] += face_normal(triangle_positions(box, t));
    for (glm::vec3& n : equal) n = glm::normalize(n);
    save(pair(lit_vertices(box, above, vertex_normals(box, NormalWeighting::area)), lit_vertices(box, above, equal)), out,
         "05", "face_normals_normalised_before_sum");
}

/// Per-pixel Phong with material 1 (ρ = 32, even), white light at (2, 2, 2) only, and the
/// specular term either right or with neither max(·, 0) nor the n·l > 0 condition.
Image phong_bunny(const Mesh& mesh, bool clamp) {
    const glm::mat4 view = report_camera(1);
    const Material m = report_material(1);
    Lighting lighting = report_lighting();
    lighting.lights.resize(1);
    const std::vector<LightInCamera> lights = lights_in_camera(lighting, view);
    const std::vector<CameraTriangle> corners = camera_triangles(mesh, view);
    Framebuffer fb(size, size);
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * view;
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const CameraTriangle& c = corners[static_cast<std::size_t>(t)];
                  const glm::vec3 p = interpolate(c.position, f.bary), n = safe_normalize(interpolate(c.normal, f.bary));
                  glm::vec3 colour = phong_model(m, glm::vec3(1.0f), p, n, lighting.ambient, lights, SpecularModel::phong);
                  if (!clamp) {
                      // The mistake adds cosine^ρ wherever the right model adds nothing: where the
                      // cosine is negative (ρ = 32 is even, so it lights up) or the light is behind.
                      const glm::vec3 l = light_direction(lights[0].position, p), o = view_direction(p);
                      const float n_dot_l = glm::dot(n, l);
                      const float cosine = specular_cosine(SpecularModel::phong, n, l, o, n_dot_l);
                      if (!(n_dot_l > 0.0f && cosine > 0.0f)) colour += specular_term(m, lights[0].radiance, cosine);
                  }
                  fb.color[fb.index(f.x, f.y)] = colour;
              });
    return fb.to_image();
}

/// A coarse unit sphere, `slices` × `stacks` quads (fans at the poles), its exact normals
/// at the vertices: big triangles, where Gouraud and Phong differ most.
Mesh coarse_sphere(int slices, int stacks) {
    Mesh sphere;
    sphere.groups.push_back({});
    for (int j = 0; j <= stacks; ++j)
        for (int i = 0; i <= slices; ++i) {
            const float theta = 3.14159265f * float(j) / float(stacks), phi = 6.2831853f * float(i) / float(slices);
            sphere.positions.emplace_back(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
            sphere.normals.push_back(sphere.positions.back());
        }
    const auto corner = [&](int i, int j) {
        const int k = j * (slices + 1) + i;
        return Corner{k, k, -1};
    };
    for (int j = 0; j < stacks; ++j)
        for (int i = 0; i < slices; ++i) {
            if (j > 0) sphere.triangles.push_back({{corner(i, j), corner(i, j + 1), corner(i + 1, j)}, 0});
            if (j + 1 < stacks) sphere.triangles.push_back({{corner(i + 1, j), corner(i, j + 1), corner(i + 1, j + 1)}, 0});
        }
    return sphere;
}

/// The coarse sphere with material 1 and the white light, shaded in `mode`.
Image shaded_sphere(ShadingMode mode) {
    Lighting lighting = report_lighting();
    lighting.lights.resize(1);
    ShadingOptions options;
    options.mode = mode;
    Framebuffer fb(size, size);
    draw_lit_mesh(coarse_sphere(12, 8), report_material(1), lighting, look_at(glm::vec3(0, 0.4f, 2.6f), glm::vec3(0.0f), glm::vec3(0, 1, 0)),
                  perspective_fov(60.0f, 1.0f, 0.1f, 100.0f), options, fb);
    return fb.to_image();
}

void chapter06(const Mesh& mesh, const fs::path& out) {
    save(pair(phong_bunny(mesh, true), phong_bunny(mesh, false)), out, "06", "specular_negative_dot");
    // Phong asked for (left); the swap hands back Gouraud's picture (right).
    save(pair(shaded_sphere(ShadingMode::phong), shaded_sphere(ShadingMode::gouraud)), out, "06", "gouraud_for_phong");
}

/// The report's scene, camera 1, unlit: the albedo of each pixel, the texture sampled on
/// the faces that carry uvs (right) or on every face (the mistake: magenta where no uv).
Image albedo(const Scene& scene, bool every_face) {
    const SceneObject& object = scene.objects.front();
    const SceneMaterial& material = scene.materials[static_cast<std::size_t>(object.material)];
    const Mesh& mesh = object.mesh;
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * report_camera(1);
    Framebuffer fb(size, size);
    const Texture texture = material.texture ? *material.texture : Texture{};
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
                  glm::vec3 c(0.55f);
                  if (carries_texture(tri))
                      c = sample(texture, interpolate_uv(triangle_uvs(mesh, tri), f.bary), scene.sampler);
                  else if (every_face)
                      c = sample(texture, glm::vec2(std::nanf("")), scene.sampler);
                  fb.color[fb.index(f.x, f.y)] = c;
              });
    return fb.to_image();
}

void chapter07(const std::string& assets, const fs::path& out) {
    const Scene scene = load_scene(find_asset("scenes/report.json", assets), {assets, ""});
    save(pair(albedo(scene, false), albedo(scene, true)), out, "07", "texture_on_every_face");
}

void chapter08(const std::string& assets, const fs::path& out) {
    Scene scene = load_scene(find_asset("scenes/report.json", assets), {assets, ""});
    View view = initial_view(scene);
    const auto draw = [&]() {
        Framebuffer frame(scene.width, scene.height);
        render(scene, view.camera, render_options(scene), frame);
        return frame.to_image();
    };
    apply_view(scene, view);
    const Image on = draw();
    press_keys(view, "B", scene);
    apply_view(scene, view);
    save(pair(draw(), on), out, "08", "blue_toggle_ignored");
}

}  // namespace

int main(int argc, char** argv) {
    return run_program("mistakes", argc, argv, [](Args& args) {
        const std::string assets = args.text("assets", "");
        const fs::path out = args.text("out", "out");
        args.finish();
        Stopwatch clock;
        const Mesh mesh = bunny(assets);
        chapter01(mesh, assets, out);
        chapter02(mesh, out);
        chapter03(mesh, out);
        chapter04(mesh, out);
        chapter05(mesh, out);
        chapter06(mesh, out);
        chapter07(assets, out);
        chapter08(assets, out);
        report_stage("classic mistakes", clock.ms(), "24 pictures, each the right way (left) and the mistake (right)");
    });
}
