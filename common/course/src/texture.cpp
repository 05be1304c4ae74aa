#include "motor/texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/gtx/norm.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {

/// x − floor(x), in [0, 1] (1 only by rounding, for tiny negative x).
float fraction(float x) { return x - std::floor(x); }

/// A texel index in [−1, n] brought into [0, n): tiling.
int wrap_index(int i, int n) {
    // BEGIN SOLUTION chapter-07
    if (i < 0) return i + n;
    if (i >= n) return i - n;
    return i;
    // END SOLUTION
}

/// A texel index brought into [0, n − 1]: the border extends outward.
int clamp_index(int i, int n) { return std::clamp(i, 0, n - 1); }

glm::vec3 sample_nearest(const Texture& t, float u, float v, Wrap wrap) {
    // BEGIN SOLUTION chapter-07
    // Texel column i covers x = u·W ∈ [i, i+1); row j covers y = (1 − v)·H ∈ [j, j+1).
    // Under repeat, 1 − v ≡ −v (mod 1), so the row comes from the fraction of −v.
    if (wrap == Wrap::repeat) {
        const int i = static_cast<int>(fraction(u) * static_cast<float>(t.width));
        const int j = static_cast<int>(fraction(-v) * static_cast<float>(t.height));
        return t.at(i >= t.width ? 0 : i, j >= t.height ? 0 : j);
    }
    const int i = static_cast<int>(std::clamp(u, 0.0f, 1.0f) * static_cast<float>(t.width));
    const int j = static_cast<int>((1.0f - std::clamp(v, 0.0f, 1.0f)) * static_cast<float>(t.height));
    return t.at(std::min(i, t.width - 1), std::min(j, t.height - 1));
    // END SOLUTION
}

glm::vec3 sample_bilinear(const Texture& t, float u, float v, Wrap wrap) {
    // BEGIN SOLUTION chapter-07
    // Continuous texel coordinates in which texel centres are whole numbers; the bounded
    // range ([−½, n − ½]) makes the conversions to int safe whatever uv was.
    const bool repeat = wrap == Wrap::repeat;
    const float fu = repeat ? fraction(u) : std::clamp(u, 0.0f, 1.0f);
    const float fv = repeat ? fraction(-v) : 1.0f - std::clamp(v, 0.0f, 1.0f);
    const float x = fu * static_cast<float>(t.width) - 0.5f;
    const float y = fv * static_cast<float>(t.height) - 0.5f;
    const float x0f = std::floor(x), y0f = std::floor(y);
    const float ax = x - x0f, ay = y - y0f;
    const int x0 = static_cast<int>(x0f), y0 = static_cast<int>(y0f);
    int i0, i1, j0, j1;
    if (repeat) {
        i0 = wrap_index(x0, t.width), i1 = wrap_index(x0 + 1, t.width);
        j0 = wrap_index(y0, t.height), j1 = wrap_index(y0 + 1, t.height);
    } else {
        i0 = clamp_index(x0, t.width), i1 = clamp_index(x0 + 1, t.width);
        j0 = clamp_index(y0, t.height), j1 = clamp_index(y0 + 1, t.height);
    }
    const glm::vec3 top = (1.0f - ax) * t.at(i0, j0) + ax * t.at(i1, j0);
    const glm::vec3 bottom = (1.0f - ax) * t.at(i0, j1) + ax * t.at(i1, j1);
    return (1.0f - ay) * top + ay * bottom;
    // END SOLUTION
}

}  // namespace

// [sample]
glm::vec3 sample(const Texture& texture, glm::vec2 uv, const Sampler& sampler) {
    if (texture.width <= 0 || texture.height <= 0 ||
        texture.texels.size() != static_cast<std::size_t>(texture.width) * texture.height)
        return missing_texel_color;
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return missing_texel_color;
    return sampler.filter == Filter::nearest ? sample_nearest(texture, uv.x, uv.y, sampler.wrap)
                                             : sample_bilinear(texture, uv.x, uv.y, sampler.wrap);
}
// [sample]

Texture texture_from_image(const Image& image) {
    // BEGIN SOLUTION chapter-07
    Texture texture;
    texture.width = image.width;
    texture.height = image.height;
    texture.texels.reserve(image.pixels.size());
    for (const Rgb8& p : image.pixels)
        texture.texels.emplace_back(p.r / 255.0f, p.g / 255.0f, p.b / 255.0f);
    return texture;
    // END SOLUTION
}

Texture load_texture(const std::filesystem::path& path) {
    const Image image = read_image(path, max_texture_texels);
    try {
        return texture_from_image(image);
    } catch (const std::bad_alloc&) {
        // The texels take 12 bytes each, four times the image: said as such, naming the file.
        const double mb = std::ceil(static_cast<double>(image.pixels.size()) * sizeof(glm::vec3) / (1 << 20));
        throw Error(path.string(), "not enough memory to load " + path.string() + " (" +
                                       std::to_string(static_cast<long long>(mb)) + " MB)");
    }
}

glm::vec3 nearest_position(const Mesh& mesh, glm::vec3 point) {
    if (mesh.positions.empty()) throw Error("", "nearest_position: the mesh has no positions");
    if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
        throw Error("", "nearest_position: the point is not finite");
    glm::vec3 best = mesh.positions.front();
    float best_d = std::numeric_limits<float>::infinity();
    for (const glm::vec3& p : mesh.positions) {
        const float d2 = glm::length2(p - point);
        if (d2 < best_d) best_d = d2, best = p;
    }
    return best;
}

// [faces_nearest]
std::vector<int> faces_nearest(const Mesh& mesh, glm::vec3 centre, int count) {
    // BEGIN SOLUTION chapter-07
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !std::isfinite(centre.z))
        throw Error("", "faces_nearest: the centre is not finite");
    const int n = static_cast<int>(mesh.triangles.size());
    count = std::clamp(count, 0, n);
    std::vector<float> distance(mesh.triangles.size());
    for (int t = 0; t < n; ++t) {
        const auto p = triangle_positions(mesh, mesh.triangles[t]);
        const glm::vec3 d = (p[0] + p[1] + p[2]) / 3.0f - centre;
        const float d2 = glm::dot(d, d);
        distance[t] = std::isnan(d2) ? std::numeric_limits<float>::infinity() : d2;  // a strict order
    }
    std::vector<int> order(mesh.triangles.size());
    for (int t = 0; t < n; ++t) order[t] = t;
    std::partial_sort(order.begin(), order.begin() + count, order.end(), [&](int a, int b) {
        return distance[a] < distance[b] || (distance[a] == distance[b] && a < b);
    });
    order.resize(static_cast<std::size_t>(count));
    return order;
    // END SOLUTION
}
// [faces_nearest]

// [generate_planar_uvs]
void generate_planar_uvs(Mesh& mesh, const std::vector<int>& faces) {
    for (int f : faces)
        if (f < 0 || f >= static_cast<int>(mesh.triangles.size()))
            throw Error("", "generate_planar_uvs: face " + std::to_string(f) + " is not in the mesh");
    if (faces.empty()) return;

    // BEGIN SOLUTION chapter-07
    // The plane: the area-weighted mean normal of the faces (the sum of their edge cross
    // products), in double so that a patch of many small faces loses nothing.
    glm::dvec3 sum(0.0);
    for (int f : faces) {
        const auto p = triangle_positions(mesh, mesh.triangles[f]);
        sum += glm::dvec3(glm::cross(p[1] - p[0], p[2] - p[0]));
    }
    const double length = glm::length(sum);
    const glm::dvec3 n = length > 0.0 && std::isfinite(length) ? sum / length : glm::dvec3(0, 0, 1);
    // Texture "up" is world +y, as on the cube's side faces; on a patch facing up or down,
    // where +y is the normal itself, up is −z (facing up) or +z (facing down), as on the cube.
    glm::dvec3 up(0, 1, 0);
    if (std::abs(n.y) > 0.99) up = n.y > 0 ? glm::dvec3(0, 0, -1) : glm::dvec3(0, 0, 1);
    const glm::dvec3 axis_u = glm::normalize(glm::cross(up, n));
    const glm::dvec3 axis_v = glm::cross(n, axis_u);

    // One new uv for each position the faces use, projected onto (axis_u, axis_v).
    std::vector<int> uv_of_position(mesh.positions.size(), -1);
    std::vector<int> used;
    std::vector<glm::dvec2> projected;
    for (int f : faces)
        for (const Corner& c : mesh.triangles[f].corners)
            if (uv_of_position[c.position] < 0) {
                uv_of_position[c.position] = static_cast<int>(used.size());
                used.push_back(c.position);
                const glm::dvec3 p(mesh.positions[c.position]);
                projected.emplace_back(glm::dot(p, axis_u), glm::dot(p, axis_v));
            }
    glm::dvec2 lo(std::numeric_limits<double>::infinity()), hi(-lo);
    for (const glm::dvec2& q : projected) lo = glm::min(lo, q), hi = glm::max(hi, q);
    const glm::dvec2 extent = hi - lo;
    const double side = std::max(extent.x, extent.y);
    const glm::dvec2 margin = 0.5 * (glm::dvec2(side) - extent);  // centres the shorter side

    const int first = static_cast<int>(mesh.uvs.size());
    for (const glm::dvec2& q : projected)
        mesh.uvs.push_back(side > 0.0 ? glm::vec2((q - lo + margin) / side) : glm::vec2(0.5f));
    for (int f : faces)
        for (Corner& c : mesh.triangles[f].corners) c.uv = first + uv_of_position[c.position];
    // END SOLUTION
}
// [generate_planar_uvs]

// ---- procedural images ---------------------------------------------------------------

namespace {

/// A well-mixed 32-bit hash of a lattice point (integer finaliser of MurmurHash3 style).
std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
    std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return h;
}

/// Gradient (Perlin) noise in about [−0.7, 0.7], periodic with `period_x` × `period_y`
/// lattice cells, so that an image covering exactly one period tiles without a seam.
float periodic_noise(float x, float y, int period_x, int period_y, std::uint32_t seed) {
    const float xf = std::floor(x), yf = std::floor(y);
    const float fx = x - xf, fy = y - yf;
    const int x0 = static_cast<int>(xf), y0 = static_cast<int>(yf);
    auto corner = [&](int dx, int dy) {
        const int ix = ((x0 + dx) % period_x + period_x) % period_x;
        const int iy = ((y0 + dy) % period_y + period_y) % period_y;
        const float angle = static_cast<float>(hash(static_cast<std::uint32_t>(ix),
                                                    static_cast<std::uint32_t>(iy), seed)) *
                            (2.0f * std::numbers::pi_v<float> / 4294967296.0f);
        return std::cos(angle) * (fx - static_cast<float>(dx)) + std::sin(angle) * (fy - static_cast<float>(dy));
    };
    auto fade = [](float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); };
    const float sx = fade(fx), sy = fade(fy);
    const float bottom = corner(0, 0) + sx * (corner(1, 0) - corner(0, 0));
    const float top = corner(0, 1) + sx * (corner(1, 1) - corner(0, 1));
    return bottom + sy * (top - bottom);
}

/// Sum of `octaves` noise layers, each twice the frequency and half the amplitude of the
/// last; `absolute` sums |noise| (turbulence, for marble). (x, y) ∈ [0, 1)² is one period.
float fractal_noise(float x, float y, int period_x, int period_y, int octaves, bool absolute,
                    std::uint32_t seed) {
    float sum = 0.0f, amplitude = 1.0f;
    for (int k = 0; k < octaves; ++k) {
        const float n = periodic_noise(x * static_cast<float>(period_x), y * static_cast<float>(period_y),
                                       period_x, period_y, seed + static_cast<std::uint32_t>(k));
        sum += amplitude * (absolute ? std::abs(n) : n);
        amplitude *= 0.5f;
        period_x *= 2;
        period_y *= 2;
    }
    return sum;
}

Rgb8 to_rgb8(glm::vec3 c) { return {to_8bit(c.r), to_8bit(c.g), to_8bit(c.b)}; }

/// An image whose pixel (i, j) is `color((i + ½)/size, (j + ½)/size)`.
template <class Color>
Image procedural_image(int size, Color&& color) {
    if (size <= 0 || size > 4096) throw Error("", "procedural texture size must be 1 to 4096");
    Image image(size, size);
    const float s = static_cast<float>(size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i)
            image.at(i, j) = to_rgb8(color((static_cast<float>(i) + 0.5f) / s, (static_cast<float>(j) + 0.5f) / s));
    return image;
}

}  // namespace

Image checker_image(int size, int squares) {
    if (squares <= 0 || size <= 0 || size % squares != 0)
        throw Error("", "checker_image: size must be a positive multiple of the number of squares");
    const glm::vec3 light{0.93f, 0.90f, 0.80f}, dark{0.16f, 0.22f, 0.40f};
    const int cell = size / squares;
    Image image(size, size);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const int from_bottom = (size - 1 - j) / cell;  // v grows upward
            image.at(i, j) = to_rgb8(((i / cell + from_bottom) % 2 == 0) ? light : dark);
        }
    return image;
}

Image marble_image(int size) {
    const glm::vec3 stone{0.95f, 0.89f, 0.78f}, cloud{0.86f, 0.77f, 0.64f}, vein{0.40f, 0.27f, 0.19f};
    return procedural_image(size, [&](float x, float y) {
        // Marble is a sine bent by turbulence: bands across the tile (a whole number of
        // cycles, so it tiles) whose zero crossings, sharpened, are the veins.
        const float turbulence = fractal_noise(x, y, 3, 3, 6, true, 11u);
        const float phase = 2.0f * std::numbers::pi_v<float> * (x + y) + 3.5f * turbulence;
        const float main_vein = std::pow(1.0f - std::abs(std::sin(phase)), 9.0f);
        const float thin_vein = 0.45f * std::pow(1.0f - std::abs(std::sin(2.0f * phase + 1.3f)), 24.0f);
        const float haze = std::clamp(0.5f + fractal_noise(x, y, 4, 4, 5, false, 47u), 0.0f, 1.0f);
        const glm::vec3 base = stone + (cloud - stone) * haze;
        return base + (vein - base) * std::clamp(main_vein + thin_vein, 0.0f, 1.0f);
    });
}

Image brushed_metal_image(int size) {
    const glm::vec3 silver{0.95f, 0.97f, 1.0f};
    return procedural_image(size, [&](float x, float y) {
        // Streaks: noise 2 cells wide along u and 128 cells tall along v, so each streak
        // is long in u and thin in v; a finer layer adds hairline scratches.
        const float streak = fractal_noise(x, y, 2, 128, 3, false, 71u);
        const float hair = fractal_noise(x, y, 4, 512, 2, false, 83u);
        const float sheen = fractal_noise(x, y, 2, 2, 3, false, 97u);
        return silver * (0.70f + 0.16f * streak + 0.08f * hair + 0.10f * sheen);
    });
}

}  // namespace motor
