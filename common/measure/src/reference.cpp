#include "motor/reference.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <glm/ext/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {

using glm::dmat3;
using glm::dmat4;
using glm::dvec2;
using glm::dvec3;
using glm::dvec4;

/// The model matrix of transform.hpp, T · Ry(turn) · Rx · Ry · Rz, built in double.
dmat4 model_matrix_exact(const SceneObject& o) {
    const dmat4 identity(1.0);
    auto rotate = [&](double degrees, dvec3 axis) {
        return glm::rotate(identity, glm::radians(degrees), axis);
    };
    return glm::translate(identity, dvec3(o.translation)) * rotate(o.turn_y, {0, 1, 0}) *
           rotate(o.rotation.x, {1, 0, 0}) * rotate(o.rotation.y, {0, 1, 0}) *
           rotate(o.rotation.z, {0, 0, 1});
}

/// projection_matrix() of projection.hpp, in double.
dmat4 projection_exact(const Projection& p) {
    dmat4 m(0.0);
    const double n = p.near, f = p.far, depth = f - n;
    if (p.kind == ProjectionKind::perspective) {
        m[0][0] = static_cast<double>(p.focal) / p.aspect;
        m[1][1] = p.focal;
        m[2][2] = -(f + n) / depth;
        m[2][3] = -1.0;
        m[3][2] = -2.0 * f * n / depth;
    } else {
        m[0][0] = 1.0 / (static_cast<double>(p.half_height) * p.aspect);
        m[1][1] = 1.0 / p.half_height;
        m[2][2] = -2.0 / depth;
        m[3][2] = -(f + n) / depth;
        m[3][3] = 1.0;
    }
    return m;
}

struct ClipCorner {
    dvec4 clip;
    dvec3 bary;  // weights of the original triangle's corners
};

/// Sutherland–Hodgman against the near (z ≥ −w) and far (z ≤ w) planes, in double.
int clip_polygon(std::array<ClipCorner, 5>& poly, int count) {
    for (int plane = 0; plane < 2; ++plane) {
        auto distance = [plane](const dvec4& c) { return plane == 0 ? c.z + c.w : c.w - c.z; };
        std::array<ClipCorner, 5> out;
        int n = 0;
        for (int i = 0; i < count; ++i) {
            const ClipCorner& a = poly[i];
            const ClipCorner& b = poly[(i + 1) % count];
            const double da = distance(a.clip), db = distance(b.clip);
            if (da >= 0) out[n++] = a;
            if ((da >= 0) != (db >= 0)) {
                const double t = da / (da - db);
                out[n++] = {a.clip + t * (b.clip - a.clip), a.bary + t * (b.bary - a.bary)};
            }
        }
        poly = out;
        count = n;
        if (count < 3) return 0;
    }
    return count;
}

/// The illumination model of shading.hpp, written again in double: the reference shares
/// no arithmetic with the code it checks.
dvec3 phong_exact(const Material& m, const dvec3& albedo, const dvec3& point, const dvec3& n,
                  const dvec3& ambient, const std::vector<std::pair<dvec3, dvec3>>& lights,
                  SpecularModel model) {
    dvec3 color = dvec3(m.ambient) * albedo * ambient;
    if (glm::dot(n, n) == 0) return color;
    const double eye_distance = glm::length(point);
    const dvec3 o = eye_distance > 0 ? -point / eye_distance : dvec3(0);
    for (const auto& [position, radiance] : lights) {
        const dvec3 to_light = position - point;
        const double d = glm::length(to_light);
        if (d == 0) continue;
        const dvec3 l = to_light / d;
        const double n_dot_l = glm::dot(n, l);
        if (n_dot_l <= 0) continue;
        color += dvec3(m.diffuse) * albedo * radiance * n_dot_l;
        double s = 0;
        if (model == SpecularModel::phong) {
            const dvec3 r = 2.0 * n_dot_l * n - l;
            s = glm::dot(o, r);
        } else {
            const dvec3 h = l + o;
            const double hl = glm::length(h);
            s = hl > 0 ? glm::dot(n, h / hl) : 0;
        }
        if (s > 0 && eye_distance > 0) color += dvec3(m.specular) * radiance * std::pow(s, static_cast<double>(m.shininess));
    }
    return color;
}

std::uint8_t to_8bit_exact(double v) {
    if (!(v > 0)) return 0;
    if (v >= 1) return 255;
    return static_cast<std::uint8_t>(std::floor(v * 255.0 + 0.5));
}

/// A device-space corner of a (clipped) triangle.
struct DeviceCorner {
    dvec2 p;
    double depth;  // 1/w for perspective, −z_ndc for orthographic: larger is nearer
    double inv_w;
    dvec3 bary;
};

/// True when a centre exactly on the edge with inward normal `inward` belongs to the
/// triangle: left edges (interior towards +x) and top edges (horizontal, interior below).
bool owns_edge(const dvec2& inward) { return inward.x > 0 || (inward.x == 0 && inward.y > 0); }

}  // namespace

ReferenceImage render_reference(const Scene& scene, int camera, int width, int height) {
    if (camera < 0 || camera >= static_cast<int>(scene.cameras.size()))
        throw Error(scene.file, "camera " + std::to_string(camera + 1) + " does not exist");
    const SceneCamera& cam = scene.cameras[camera];
    Projection projection = cam.projection;
    projection.aspect = static_cast<float>(width) / static_cast<float>(height);
    const dmat4 view(cam.world_to_camera);
    const dmat4 proj = projection_exact(projection);
    const bool perspective = projection.kind == ProjectionKind::perspective;

    std::vector<std::pair<dvec3, dvec3>> lights;
    for (const Light& light : scene.lighting.lights)
        if (light.on)
            lights.emplace_back(dvec3(view * dvec4(dvec3(light.position), 1.0)),
                                dvec3(light.color) * static_cast<double>(light.intensity));

    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    std::vector<dvec3> color(pixels, dvec3(scene.background));
    std::vector<double> depth(pixels, -std::numeric_limits<double>::infinity());

    for (const SceneObject& object : scene.objects) {
        const SceneMaterial& material = scene.materials[object.material];
        const Texture* texture = material.texture ? &*material.texture : nullptr;
        const dmat4 model_view = view * model_matrix_exact(object);
        const dmat3 normal_matrix = glm::transpose(glm::inverse(dmat3(model_view)));
        const Mesh& mesh = object.mesh;
        std::vector<dvec3> position(mesh.positions.size());
        for (std::size_t i = 0; i < position.size(); ++i)
            position[i] = dvec3(model_view * dvec4(dvec3(mesh.positions[i]), 1.0));
        std::vector<dvec3> normal(mesh.normals.size());
        for (std::size_t i = 0; i < normal.size(); ++i) normal[i] = normal_matrix * dvec3(mesh.normals[i]);

        for (const Triangle& t : mesh.triangles) {
            std::array<dvec3, 3> p, n;
            std::array<dvec2, 3> uv{};
            bool textured = texture != nullptr;
            std::array<ClipCorner, 5> poly;
            for (int k = 0; k < 3; ++k) {
                const motor::Corner& c = t.corners[k];
                p[k] = position[c.position];
                n[k] = c.normal >= 0 ? normal[c.normal] : dvec3(0);
                textured = textured && c.uv >= 0;
                if (c.uv >= 0) uv[k] = dvec2(mesh.uvs[c.uv]);
                poly[k] = {proj * dvec4(p[k], 1.0), dvec3(k == 0, k == 1, k == 2)};
            }
            const int count = clip_polygon(poly, 3);
            std::array<DeviceCorner, 5> dc;
            for (int k = 0; k < count; ++k) {
                const double inv_w = 1.0 / poly[k].clip.w;
                const dvec3 ndc = dvec3(poly[k].clip) * inv_w;
                dc[k] = {{(ndc.x + 1) * 0.5 * width, (1 - ndc.y) * 0.5 * height},
                         perspective ? inv_w : -ndc.z, inv_w, poly[k].bary};
            }
            for (int f = 1; f + 1 < count; ++f) {
                const std::array<DeviceCorner, 3> v = {dc[0], dc[f], dc[f + 1]};
                auto edge = [](const dvec2& a, const dvec2& b, const dvec2& q) {
                    return (b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x);
                };
                const double area = edge(v[0].p, v[1].p, v[2].p);
                if (area == 0 || !std::isfinite(area)) continue;
                if (scene.cull == CullMode::back && area > 0) continue;
                const double sign = area > 0 ? 1.0 : -1.0;
                std::array<bool, 3> owns;
                for (int k = 0; k < 3; ++k) {
                    const dvec2& a = v[(k + 1) % 3].p;
                    const dvec2& b = v[(k + 2) % 3].p;
                    owns[k] = owns_edge(sign * dvec2(-(b.y - a.y), b.x - a.x));
                }
                double x_lo = std::min({v[0].p.x, v[1].p.x, v[2].p.x}), x_hi = std::max({v[0].p.x, v[1].p.x, v[2].p.x});
                double y_lo = std::min({v[0].p.y, v[1].p.y, v[2].p.y}), y_hi = std::max({v[0].p.y, v[1].p.y, v[2].p.y});
                const int x0 = static_cast<int>(std::max(0.0, std::floor(x_lo)));
                const int x1 = static_cast<int>(std::min<double>(width - 1, std::ceil(x_hi)));
                const int y0 = static_cast<int>(std::max(0.0, std::floor(y_lo)));
                const int y1 = static_cast<int>(std::min<double>(height - 1, std::ceil(y_hi)));
                for (int y = y0; y <= y1; ++y)
                    for (int x = x0; x <= x1; ++x) {
                        const dvec2 q(x + 0.5, y + 0.5);
                        // e[k] is the edge opposite corner k: its weight, times the area.
                        const std::array<double, 3> e = {sign * edge(v[1].p, v[2].p, q),
                                                         sign * edge(v[2].p, v[0].p, q),
                                                         sign * edge(v[0].p, v[1].p, q)};
                        bool inside = true;
                        for (int k = 0; k < 3; ++k) inside = inside && (e[k] > 0 || (e[k] == 0 && owns[k]));
                        if (!inside) continue;
                        const dvec3 lambda = dvec3(e[0], e[1], e[2]) / (sign * area);
                        const double z = lambda.x * v[0].depth + lambda.y * v[1].depth + lambda.z * v[2].depth;
                        const std::size_t i = static_cast<std::size_t>(y) * width + x;
                        if (!(z > depth[i])) continue;
                        depth[i] = z;
                        const dvec3 mu = dvec3(lambda.x * v[0].inv_w, lambda.y * v[1].inv_w, lambda.z * v[2].inv_w);
                        const dvec3 local = mu / (mu.x + mu.y + mu.z);
                        const dvec3 b = local.x * v[0].bary + local.y * v[1].bary + local.z * v[2].bary;
                        const dvec3 point = b.x * p[0] + b.y * p[1] + b.z * p[2];
                        dvec3 normal_here = b.x * n[0] + b.y * n[1] + b.z * n[2];
                        const double length = glm::length(normal_here);
                        normal_here = length > 0 ? normal_here / length : dvec3(0);
                        dvec3 albedo(1.0);
                        if (textured) {
                            const dvec2 st = b.x * uv[0] + b.y * uv[1] + b.z * uv[2];
                            albedo = dvec3(sample(*texture, glm::vec2(st), scene.sampler));
                        }
                        color[i] = phong_exact(material.material, albedo, point, normal_here,
                                               dvec3(scene.lighting.ambient), lights, scene.specular);
                    }
            }
        }
    }

    ReferenceImage out;
    out.image = Image(width, height);
    out.covered.assign(pixels, false);
    for (std::size_t i = 0; i < pixels; ++i) {
        out.image.pixels[i] = {to_8bit_exact(color[i].r), to_8bit_exact(color[i].g), to_8bit_exact(color[i].b)};
        out.covered[i] = depth[i] != -std::numeric_limits<double>::infinity();
        out.pixels_covered += out.covered[i];
    }
    return out;
}

}  // namespace motor
