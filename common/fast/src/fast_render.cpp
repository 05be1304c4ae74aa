#include "motor/fast_render.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "motor/error.hpp"
#include "motor/fast_math.hpp"
#include "motor/normals.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/shading.hpp"
#include "motor/stopwatch.hpp"
#include "motor/texture.hpp"
#include "motor/transform.hpp"

namespace motor {

namespace {

/// The camera-space position and clip coordinates of a mesh position, as render.cpp's
/// object_in_camera() computes them: glm's mat4 · vec4, twice.
inline glm::vec4 clip_of(const glm::mat4& model_to_camera, const glm::mat4& camera_to_clip, float x, float y,
                         float z) {
    return camera_to_clip * (model_to_camera * glm::vec4(x, y, z, 1.0f));
}

/// light_point() with the square roots and powers of `math`.
LitColor light_point_with(MathMode math, const ShadingContext& c, const glm::vec3& point, const glm::vec3& n) {
    switch (math) {
        case MathMode::fast_pow: return light_point<FastPowMath>(c, point, n);
        case MathMode::fast: return light_point<FastMath>(c, point, n);
        case MathMode::exact: break;
    }
    return light_point<StandardMath>(c, point, n);
}

// ---- per frame ----------------------------------------------------------------------------

/// A camera-space vector padded to 16 bytes, so that the vertex loops store whole vectors
/// and the shading pass reads a corner in one load.
struct Vec4 {
    float x, y, z, w;
};

/// One object's vertices in one frame, each computed once.
struct ObjectFrame {
    MathMode math = MathMode::exact;  ///< the square roots and powers its lighting takes (FastOptions::math)
    glm::mat4 model_to_camera{1.0f};
    glm::mat4 camera_to_clip{1.0f};
    /// What the triangle stage reads of a vertex, in one 16-byte record: the device position
    /// on the sub-pixel grid, the depth key, and how many of the fast path's conditions hold.
    struct ScreenPoint {
        std::int32_t gx, gy;
        float depth;
        std::int32_t fast;
    };
    std::vector<ScreenPoint> screen;        ///< per position
    std::vector<float> inv_w;               ///< per position: 1/w (the depth key itself in perspective)
    std::vector<Vec4> camera;               ///< per position: camera space
    std::vector<Vec4> normal;               ///< per normal: camera space, unit
    std::vector<LitColor> lit;              ///< Gouraud: per shading vertex
    bool visible = true;                    ///< not culled by its bounding sphere
    bool cull_back = false;                 ///< closed and entirely in front: back faces may go
    bool back_is_positive = true;           ///< which sign of the screen area a back face has
    long long slow_vertices = 0;            ///< vertices off the fixed-point path
    long long first_triangle = 0;           ///< index of its first triangle in the frame's sequence
};

constexpr std::int32_t edge_walk = -1, covered_mask = -2;

/// A drawn triangle, as one tile scans and shades it: copied into the bin of every tile it
/// reaches, so that a tile reads its triangles front to back from one array and finds them
/// again there, still in cache, when it shades its pixels. Two cache lines.
struct DrawnTri {
    DrawnTri() {}  // left uninitialised: every field is written when a triangle is set up
    std::int32_t x[3], y[3];  ///< corners on the grid (the fixed-point path)
    std::int32_t c0, c1;      ///< columns [c0, c1) that can hold a covered centre
    std::int32_t r0, r1;      ///< rows [r0, r1)
    /// How its pixels are found: edge_walk (edge functions row by row), covered_mask (a
    /// small box whose covered centres are `mask`), or ≥ 0: its SlowTri in the chunk.
    std::int32_t how;
    std::uint32_t mask;       ///< covered_mask: bit (row − r0)·(c1 − c0) + (column − c0)
    std::int32_t clockwise;   ///< on the screen
    std::int32_t object;      ///< index into Scene::objects
    std::int32_t triangle;    ///< index into the mesh's triangles
    std::int32_t face;        ///< flat shading: its Face in the chunk
    /// Phong shading: its corners' camera-space positions and unit normals (zero for none),
    /// xyz a corner. Copied here in mesh order, where the vertex arrays are read in order:
    /// shading, which meets the triangles in scan order, then reads nothing else of them.
    float corner_p[9], corner_n[9];
    float inv_w[3];           ///< its corners' 1/w
    float zdx_f;              ///< the depth's step per pixel, as the scan loop steps it
    ScreenPlane z;            ///< depth plane (raster.hpp's depth_plane()), from the first vertex
};

/// The weights of a triangle on the screen: raster.hpp's weight_planes(), as scan_triangle()
/// sets them up, one plane a channel, based at the first (snapped) vertex.
struct WeightPlanes {
    double p0x, p0y;
    std::array<ScreenPlane, 3> w;
    float bdx[3];  ///< the weights' float step per pixel

    /// The three channels at (rx, ry) from the first vertex, as scan_triangle() starts a span.
    glm::vec3 at(double rx, double ry) const { return glm::vec3(w[0].at(rx, ry), w[1].at(rx, ry), w[2].at(rx, ry)); }
};

/// A triangle (or a piece of a clipped one) the fixed-point path cannot take, set up by the
/// plain path's own functions: its planes and its rows' spans.
struct SlowTri {
    WeightPlanes planes;
    std::int32_t spans;  ///< offset of its rows' [first, end) pairs in Chunk::spans
};

/// Flat shading's lighting of a face.
struct Face {
    std::int32_t object, triangle;
    LitColor lit;
};

/// The triangles one thread set up: a contiguous run of the frame's triangle sequence.
struct Chunk {
    long long begin = 0, end = 0;              ///< the run, in the frame's triangle sequence
    std::vector<std::vector<DrawnTri>> bins;   ///< per tile: the drawn triangles that reach it, in order
    std::vector<SlowTri> slow;
    std::vector<std::int32_t> spans;           ///< the slow triangles' rows
    std::vector<Face> faces;                   ///< flat shading
    RenderStats stats;
    FastCounts counts;
};

/// A light as the vectorised Phong loop uses it: the light, and what its skip needs.
struct LightTerms {
    LightInCamera light;    ///< camera-space position, radiance
    glm::vec3 off{0.0f};    ///< +∞ on channels its highlight cannot reach (κ_E·L = 0): left out of the ulp test
    int has_spec = 0;       ///< the specular term can be non-zero
    /// highlight_bias(): where ρ·log₂(cos) < e + bias, e the exponent field of the smallest
    /// colour channel it adds to, the term is below half an ulp of it and changes nothing.
    float bias = -std::numeric_limits<float>::infinity();
};

/// The constants of the vectorised Phong loop for one object.
struct PhongKernel {
    Material material{};
    glm::vec3 ambient_light{0.0f};  ///< Λ_A
    std::vector<LightTerms> lights;
};

/// Everything the shading pass needs about one object.
struct ShadeObject {
    const SceneObject* object = nullptr;
    const ObjectFrame* frame = nullptr;
    ShadingContext context;
    const Texture* texture = nullptr;  ///< null when no face of it is textured
    PhongKernel kernel;
};

/// Lanes a vector loop over a run may compute past the run's end (the widest vector path's
/// width): the run loops round their count up to it, so that a short run takes the vector
/// loop too instead of a scalar remainder. What they compute past the end is written where
/// the next run (or nothing) overwrites it, and read from the next pixels, so every
/// buffer they touch has this many more floats.
constexpr int run_padding = 16;

/// The covered pixels a tile's shading takes at once: rows are gathered until they hold this
/// many, so that the vector loops run long and their fixed costs are paid per batch, not per
/// row, while the batch's arrays stay in the L1 and L2 caches. Measured (one thread, the 3.7k
/// and 69k bunnies at 400 × 400 and 3840 × 2160): one row at a time was 4–7 % slower at
/// 400 × 400; 128 pixels 1–3 % slower than 512; 2048 within 1 % of 512.
constexpr int shade_batch = 512;

/// The shortest run the vector loop takes; a shorter one is interpolated pixel by pixel.
/// Measured from 1 to 12 (one thread, the 3.7k bunny at 3840 × 2160 and the 69k bunny at
/// 400 × 400 and 3840 × 2160): 4 was within 1 % of the best on each.
constexpr int run_shortest = 4;

/// One thread's scratch: the buffers of the tile it is drawing (sized to stay in its core's
/// L2 cache), and for a batch of its covered pixels their places and the structure-of-arrays
/// values of the shading loops.
struct TileScratch {
    /// A batch of covered pixels to shade: where each one's weights are (`at`, in the tile's
    /// weight arrays), where its colour goes (`to`, TileView::put()), its drawn triangle;
    /// and the same for the pixels of one object of them.
    std::vector<std::int32_t> at, to, id;
    std::vector<std::int32_t> sub_at, sub_to, sub_id;
    std::vector<float> px, py, pz, nx, ny, nz, ar, ag, ab;
    std::vector<float> ox, oy, oz, cr, cg, cb;
    std::vector<float> view, flag;  ///< 0 or 1: floats, so every mask of the loop is a float compare's
    std::vector<float> want, power;  ///< replay: 0 or 1 where a light's highlight is added, and its power there
    std::vector<Rgb8> rgb8;  ///< the colours as to_8bit() quantises them
    std::vector<float> ndl, cs;  ///< per light, `capacity` floats each
    /// The tile's depth, colour, and (unless the frame keeps them for reshade()) its
    /// visibility, weights and reached columns per row.
    std::vector<float> tile_depth, tile_bx, tile_by, tile_bz;
    std::vector<std::int32_t> tile_vis, tile_lo, tile_hi;
    std::vector<glm::vec3> tile_color;
    int capacity = 0;
    int light_capacity = 0;

    void reserve(int tile_size, int lights) {
        // A batch holds shade_batch pixels and then up to a row more (shade_tile()).
        const int batch = shade_batch + tile_size;
        const std::size_t tile =
            static_cast<std::size_t>(tile_size) * static_cast<std::size_t>(tile_size) + run_padding;
        if (tile_depth.size() < tile) {
            for (auto* v : {&tile_depth, &tile_bx, &tile_by, &tile_bz}) v->resize(tile);
            tile_vis.resize(tile);
            tile_color.resize(tile);
            tile_lo.resize(static_cast<std::size_t>(tile_size));
            tile_hi.resize(static_cast<std::size_t>(tile_size));
        }
        if (batch + run_padding > capacity) {
            capacity = batch + run_padding;
            const auto size = static_cast<std::size_t>(capacity);
            for (auto* v : {&at, &to, &id, &sub_at, &sub_to, &sub_id}) v->resize(size);
            for (auto* v : {&view, &flag, &want, &power}) v->resize(size);
            rgb8.resize(size);
            for (auto* v : {&px, &py, &pz, &nx, &ny, &nz, &ar, &ag, &ab, &ox, &oy, &oz, &cr, &cg, &cb})
                v->resize(size);
            light_capacity = 0;
        }
        if (lights > light_capacity) light_capacity = lights;
        const std::size_t need = static_cast<std::size_t>(capacity) * std::max(light_capacity, 1);
        if (ndl.size() < need) {
            ndl.resize(need);
            cs.resize(need);
        }
    }
};

}  // namespace

/// The state one frame leaves for reshade() and the memory the next frame reuses.
struct FastFrameData {
    bool valid = false;        ///< a fast frame was drawn
    const FastScene* scene = nullptr;
    int camera = 0;
    RenderOptions options;
    FastOptions fast;
    int width = 0, height = 0, bits = 8;
    bool perspective = true;
    int tile_size = 64, tiles_x = 1, tiles_y = 1, tiles = 1, threads = 1;
    bool kept = false;  ///< the frame's visibility and weights were kept (FastOptions::keep_visibility)
    std::vector<ObjectFrame> objects;
    std::vector<Chunk> chunks;
    /// Per pixel (kept frames only; otherwise the tile's own, in TileScratch): the drawn
    /// triangle it shows — its chunk in the high bits, its place in that chunk's bin of the
    /// pixel's tile below — or −1; valid in [row_lo, row_hi) of its row of its tile only,
    /// which is all that is cleared (as spans reach out), so that background costs nothing.
    std::vector<std::int32_t> vis;
    /// Per pixel: the weights of its triangle there, before the perspective divide, as the
    /// scan steps them (one array a corner). Written with the visibility buffer, while the
    /// triangle's planes are at hand, so that shading sets up no triangle again.
    std::vector<float> bx, by, bz;
    /// Per row and tile column (row · tiles_x + tile column): the tile's columns, counted
    /// from its left edge, that any span reached.
    std::vector<std::int32_t> row_lo, row_hi;
    std::vector<TileScratch> scratch;    ///< per thread
    std::vector<long long> tile_pixels, tile_fragments, tile_shaded, tile_powf;
    std::vector<double> tile_raster_ms, tile_shade_ms, tile_resolve_ms;  ///< per tile: thread time in each stage
    FastCounts counts;

    static constexpr int chunk_shift = 25;
    static constexpr std::int32_t local_mask = (1 << chunk_shift) - 1;
    static constexpr long long max_chunk_triangles = 1LL << 23;  ///< ≤ 3 drawn per triangle fit the low bits
    static constexpr int max_chunks = 64;

    /// The chunk of a drawn-triangle id.
    const Chunk& chunk_of(std::int32_t id) const { return chunks[static_cast<std::size_t>(id >> chunk_shift)]; }
    /// The drawn triangle an id of tile `tile` names.
    const DrawnTri& drawn(int tile, std::int32_t id) const {
        return chunk_of(id).bins[static_cast<std::size_t>(tile)][static_cast<std::size_t>(id & local_mask)];
    }
    /// The drawn triangle at pixel (x, y) of a kept frame, or null.
    const DrawnTri* at(int x, int y) const {
        if (!valid || !kept || x < 0 || y < 0 || x >= width || y >= height) return nullptr;
        const int tx = x / tile_size, local = x - tx * tile_size;
        const std::size_t reach = static_cast<std::size_t>(y) * static_cast<std::size_t>(tiles_x) + static_cast<std::size_t>(tx);
        if (local < row_lo[reach] || local >= row_hi[reach]) return nullptr;
        const std::int32_t id = vis[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
        return id < 0 ? nullptr : &drawn((y / tile_size) * tiles_x + tx, id);
    }
};

FastFrame::FastFrame() : data_(std::make_unique<FastFrameData>()) {}
FastFrame::~FastFrame() = default;
FastFrame::FastFrame(FastFrame&&) noexcept = default;
FastFrame& FastFrame::operator=(FastFrame&&) noexcept = default;
FastFrameData& FastFrame::data() { return *data_; }
const FastFrameData& FastFrame::data() const { return *data_; }
bool FastFrame::can_reshade() const { return data_->valid && data_->kept; }
const FastCounts& FastFrame::counts() const { return data_->counts; }

int FastFrame::object_at(int x, int y) const {
    const DrawnTri* t = data_->at(x, y);
    return t ? t->object : -1;
}

int FastFrame::triangle_at(int x, int y) const {
    const DrawnTri* t = data_->at(x, y);
    return t ? t->triangle : -1;
}

// ---- preparing a scene ----------------------------------------------------------------------

bool is_closed(const Mesh& mesh) {
    std::vector<std::uint64_t> edges;
    edges.reserve(mesh.triangles.size() * 3);
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const auto a = static_cast<std::uint32_t>(t.corners[k].position);
            const auto b = static_cast<std::uint32_t>(t.corners[(k + 1) % 3].position);
            if (a != b) edges.push_back(std::uint64_t(a) << 32 | b);
        }
    if (edges.empty()) return false;
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size(); ++i) {
        if (i + 1 < edges.size() && edges[i + 1] == edges[i]) return false;  // used twice one way
        const std::uint64_t reverse = (edges[i] << 32) | (edges[i] >> 32);
        if (!std::binary_search(edges.begin(), edges.end(), reverse)) return false;
    }
    return true;
}

FastScene prepare_fast(const Scene& scene) {
    FastScene fast;
    fast.scene = &scene;
    fast.meshes.resize(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const Mesh& mesh = scene.objects[o].mesh;
        FastMesh& m = fast.meshes[o];
        const std::size_t n = mesh.positions.size();
        const std::size_t nn = mesh.normals.size();
        // Renumber in order of first use; what no triangle uses goes last.
        m.position_index.assign(n, -1);
        m.normal_index.assign(nn, -1);
        int next_position = 0, next_normal = 0;
        for (const Triangle& t : mesh.triangles)
            for (const Corner& c : t.corners) {
                if (c.position >= 0 && static_cast<std::size_t>(c.position) < n &&
                    m.position_index[static_cast<std::size_t>(c.position)] < 0)
                    m.position_index[static_cast<std::size_t>(c.position)] = next_position++;
                if (c.normal >= 0 && static_cast<std::size_t>(c.normal) < nn &&
                    m.normal_index[static_cast<std::size_t>(c.normal)] < 0)
                    m.normal_index[static_cast<std::size_t>(c.normal)] = next_normal++;
            }
        for (int& i : m.position_index)
            if (i < 0) i = next_position++;
        for (int& i : m.normal_index)
            if (i < 0) i = next_normal++;
        m.x.resize(n), m.y.resize(n), m.z.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto j = static_cast<std::size_t>(m.position_index[i]);
            m.x[j] = mesh.positions[i].x;
            m.y[j] = mesh.positions[i].y;
            m.z[j] = mesh.positions[i].z;
        }
        m.nx.resize(nn), m.ny.resize(nn), m.nz.resize(nn);
        for (std::size_t i = 0; i < nn; ++i) {
            const auto j = static_cast<std::size_t>(m.normal_index[i]);
            m.nx[j] = mesh.normals[i].x;
            m.ny[j] = mesh.normals[i].y;
            m.nz[j] = mesh.normals[i].z;
        }
        m.positions.resize(mesh.triangles.size());
        m.normals.resize(mesh.triangles.size());
        double volume = 0.0;
        for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
            const auto& c = mesh.triangles[t].corners;
            for (std::size_t k = 0; k < 3; ++k) {
                m.positions[t][k] = m.position_index[static_cast<std::size_t>(c[k].position)];
                const bool has = c[k].normal >= 0 && static_cast<std::size_t>(c[k].normal) < nn;
                m.normals[t][k] = has ? m.normal_index[static_cast<std::size_t>(c[k].normal)] : -1;
            }
            m.any_textured = m.any_textured || carries_texture(mesh.triangles[t]);
            const glm::dvec3 a(mesh.positions[c[0].position]), b(mesh.positions[c[1].position]),
                d(mesh.positions[c[2].position]);
            volume += glm::dot(a, glm::cross(b, d));
        }
        m.closed = is_closed(mesh);
        m.outward = volume > 0.0 ? 1 : volume < 0.0 ? -1 : 0;
        const Bounds box = bounds(mesh);
        if (n > 0) {
            const glm::dvec3 centre = (glm::dvec3(box.min) + glm::dvec3(box.max)) * 0.5;
            double r2 = 0.0;
            for (const glm::vec3& p : mesh.positions) {
                const glm::dvec3 d = glm::dvec3(p) - centre;
                r2 = std::max(r2, glm::dot(d, d));
            }
            m.centre = glm::vec3(centre);
            // Rounded up, and padded by the rounding of the centre, so every vertex is inside.
            m.radius = static_cast<float>(std::sqrt(r2) * (1.0 + 1e-6) +
                                          1e-6 * (glm::length(centre) + 1.0));
        }
    }
    return fast;
}

namespace {

// ---- the vertex stage -----------------------------------------------------------------------

constexpr std::int32_t fast_vertex = 4;

// ---- the triangle stage -------------------------------------------------------------------

/// raster.hpp's weight_planes(), kept with the first corner and the float steps.
WeightPlanes planes_from(const std::array<glm::vec2, 3>& p, const std::array<float, 3>& inv_w,
                         const std::array<glm::vec3, 3>& corner_bary, bool perspective, double area) {
    WeightPlanes w;
    w.p0x = p[0].x;
    w.p0y = p[0].y;
    w.w = weight_planes(p, inv_w, corner_bary, perspective, area);
    for (int c = 0; c < 3; ++c) w.bdx[c] = static_cast<float>(w.w[static_cast<std::size_t>(c)].dx);
    return w;
}

/// The corners of a triangle on the grid as the floats snap() makes: g / 2^bits, which the
/// product with 2^-bits gives exactly (both are exact scalings by a power of two).
std::array<glm::vec2, 3> grid_corners(const std::int32_t (&x)[3], const std::int32_t (&y)[3], float scale) {
    const float inv = 1.0f / scale;
    return {glm::vec2(static_cast<float>(x[0]) * inv, static_cast<float>(y[0]) * inv),
            glm::vec2(static_cast<float>(x[1]) * inv, static_cast<float>(y[1]) * inv),
            glm::vec2(static_cast<float>(x[2]) * inv, static_cast<float>(y[2]) * inv)};
}

/// Twice the signed area on the grid: signed_double_area() of the snapped corners, exact
/// here (|products| < 2^48), in grid units².
std::int64_t grid_area(const std::int32_t (&x)[3], const std::int32_t (&y)[3]) {
    return std::int64_t(x[1] - x[0]) * (y[2] - y[0]) - std::int64_t(x[2] - x[0]) * (y[1] - y[0]);
}

/// The weight planes of a drawn triangle, set up again when its pixels are shaded (cheaper
/// than keeping them for the many drawn triangles no pixel shows).
WeightPlanes planes_of(const DrawnTri& t, const Chunk& chunk, int bits, bool perspective) {
    if (t.how >= 0) return chunk.slow[static_cast<std::size_t>(t.how)].planes;
    const float scale = static_cast<float>(1 << bits);
    // The area in pixels², as signed_double_area() gives it: exact, a power-of-two rescaling.
    const double area = static_cast<double>(grid_area(t.x, t.y)) / (double(scale) * double(scale));
    return planes_from(grid_corners(t.x, t.y, scale), {t.inv_w[0], t.inv_w[1], t.inv_w[2]},
                       {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}, perspective, area);
}

/// The first (snapped) vertex of a drawn triangle, where its planes are based.
glm::dvec2 first_corner(const DrawnTri& t, const Chunk& chunk, int bits) {
    if (t.how >= 0) {
        const WeightPlanes& w = chunk.slow[static_cast<std::size_t>(t.how)].planes;
        return {w.p0x, w.p0y};
    }
    const double inv = 1.0 / static_cast<double>(1 << bits);  // exact: a power of two
    return {static_cast<double>(t.x[0]) * inv, static_cast<double>(t.y[0]) * inv};
}

/// The three edge functions of a triangle, raster.hpp's grid_edge(): g_e ≥ 0 exactly when
/// the centre is inside edge e by the scan's top-left rule (fill_rule_value(), which says why
/// it is walk_edge()'s), stepped per column (ga) and per row (gb), exactly, in 64 bits.
struct EdgeFunctions {
    std::int64_t g[3], ga[3], gb[3];

    /// The functions at the centre of pixel (column, row).
    EdgeFunctions(const std::int32_t (&x)[3], const std::int32_t (&y)[3], bool clockwise, int bits, int column,
                  int row) {
        for (int e = 0; e < 3; ++e) {
            const GridEdge edge = grid_edge(x[e], y[e], x[(e + 1) % 3], y[(e + 1) % 3], clockwise, bits, column, row);
            g[e] = edge.value, ga[e] = edge.step_x, gb[e] = edge.step_y;
        }
    }
    /// True when the centre k columns to the right is inside.
    bool inside(int k) const { return ((g[0] + k * ga[0]) | (g[1] + k * ga[1]) | (g[2] + k * ga[2])) >= 0; }
    /// One row down.
    void next_row() { g[0] += gb[0], g[1] += gb[1], g[2] += gb[2]; }
};

/// The covered centres of a triangle whose box (columns × rows) has at most 32.
std::uint32_t covered_centres(const std::int32_t (&x)[3], const std::int32_t (&y)[3], bool clockwise, int bits,
                              int c0, int columns, int r0, int rows) {
    EdgeFunctions e(x, y, clockwise, bits, c0, r0);
    std::uint32_t mask = 0;
    for (int j = 0; j < rows; ++j, e.next_row())
        for (int k = 0; k < columns; ++k)
            if (e.inside(k)) mask |= 1u << (j * columns + k);
    return mask;
}

/// What the triangle stage reads, the same for every chunk.
struct TriangleJob {
    const Scene* scene;
    const FastScene* fast_scene;
    const std::vector<ObjectFrame>* objects;
    std::vector<ShadingContext> contexts;  ///< per object, for flat shading
    RenderOptions options;
    FastOptions fast;
    int width, height, bits, tile_size, tiles_x;
    bool perspective;     ///< perspective-correct weights
    Projection projection;  ///< the projection (which depth key; the planes that cut triangles)
};

/// Copies a drawn triangle into the bin of every tile its box of centres reaches.
void add_to_bins(Chunk& chunk, const DrawnTri& t, const TriangleJob& job) {
    if (t.r0 >= t.r1 || t.c0 >= t.c1) return;
    const int size = job.tile_size;
    for (int ty = t.r0 / size; ty <= (t.r1 - 1) / size; ++ty)
        for (int tx = t.c0 / size; tx <= (t.c1 - 1) / size; ++tx)
            chunk.bins[static_cast<std::size_t>(ty * job.tiles_x + tx)].push_back(t);
}

/// The face lighting of flat shading, as draw_object() computes it: light_point() at
/// face_centroid() with face_normal() (normals.hpp).
LitColor flat_face(const ShadingContext& context, const ObjectFrame& of, const FastMesh& m, int t) {
    std::array<glm::vec3, 3> position;
    for (std::size_t k = 0; k < 3; ++k) {
        const Vec4& p = of.camera[static_cast<std::size_t>(m.positions[static_cast<std::size_t>(t)][k])];
        position[k] = {p.x, p.y, p.z};
    }
    return light_point_with(of.math, context, face_centroid(position), face_normal(position));
}

/// What a drawn triangle says of its corners: which triangle it is and, for Phong shading,
/// their camera-space positions and normals.
void set_corners(const FastMesh& m, const ObjectFrame& of, bool phong, int object, int t, DrawnTri& d) {
    d.object = object;
    d.triangle = t;
    if (!phong) return;
    for (std::size_t k = 0; k < 3; ++k) {
        const Vec4& p = of.camera[static_cast<std::size_t>(m.positions[static_cast<std::size_t>(t)][k])];
        const int normal = m.normals[static_cast<std::size_t>(t)][k];
        const Vec4 n = normal >= 0 ? of.normal[static_cast<std::size_t>(normal)] : Vec4{0, 0, 0, 0};
        d.corner_p[3 * k] = p.x, d.corner_p[3 * k + 1] = p.y, d.corner_p[3 * k + 2] = p.z;
        d.corner_n[3 * k] = n.x, d.corner_n[3 * k + 1] = n.y, d.corner_n[3 * k + 2] = n.z;
    }
}

/// A triangle the fixed-point path cannot take (clipped, or with a corner off the grid):
/// clipped, projected and culled by the course's triangle stage, as render() does, its spans kept.
void slow_triangle(const TriangleJob& job, int object, int t, Chunk& chunk, EdgeBuffer& edges) {
    const SceneObject& so = job.scene->objects[static_cast<std::size_t>(object)];
    const ObjectFrame& of = (*job.objects)[static_cast<std::size_t>(object)];
    const FastMesh& fm = job.fast_scene->meshes[static_cast<std::size_t>(object)];
    const auto& c = so.mesh.triangles[static_cast<std::size_t>(t)].corners;
    std::array<glm::vec4, 3> clip;
    for (int k = 0; k < 3; ++k) {
        const glm::vec3& p = so.mesh.positions[static_cast<std::size_t>(c[k].position)];
        clip[k] = clip_of(of.model_to_camera, of.camera_to_clip, p.x, p.y, p.z);
    }
    ++chunk.counts.slow_path;
    // The course's triangle stage decides; its fan is then set up as scan_triangle() does,
    // and each piece's spans are kept for the tiles.
    const RasterOptions& raster = job.options.raster;
    ScreenPolygon polygon;
    const TriangleOutcome outcome = clip_project_cull(clip, job.projection, {job.width, job.height}, raster, polygon);
    if (outcome.cut) ++chunk.stats.clipped_cut;
    switch (outcome.fate) {
        case TriangleFate::clipped_away: ++chunk.stats.clipped_away; return;
        case TriangleFate::degenerate: ++chunk.stats.degenerate; return;
        case TriangleFate::culled: ++chunk.stats.culled; return;
        case TriangleFate::drawn: ++chunk.stats.drawn; break;
    }
    std::int32_t face = -1;
    if (job.options.shading == ShadingMode::flat) {
        ++chunk.stats.vertices_lit;
        face = static_cast<std::int32_t>(chunk.faces.size());
        chunk.faces.push_back({object, t, flat_face(job.contexts[static_cast<std::size_t>(object)], of, fm, t)});
    }
    for_each_fan_triangle(polygon, [&](const std::array<ScreenVertex, 3>& v, const std::array<glm::vec3, 3>& bary) {
        ScanSetup setup;
        if (!setup_scan(v, job.height, raster, edges, setup)) return;
        const std::array<glm::vec2, 3>& p = setup.p;
        const double a = setup.area;
        DrawnTri d;
        set_corners(fm, of, job.options.shading == ShadingMode::phong, object, t, d);
        d.z = depth_plane(p, {v[0].depth, v[1].depth, v[2].depth}, a);
        d.zdx_f = static_cast<float>(d.z.dx);
        d.r0 = edges.y_begin, d.r1 = edges.y_end;
        d.c0 = 0, d.c1 = job.width;
        d.x[0] = d.x[1] = d.x[2] = d.y[0] = d.y[1] = d.y[2] = 0;
        d.mask = 0;
        d.clockwise = a > 0.0;
        d.face = face;
        d.inv_w[0] = v[0].inv_w, d.inv_w[1] = v[1].inv_w, d.inv_w[2] = v[2].inv_w;
        d.how = static_cast<std::int32_t>(chunk.slow.size());
        SlowTri& slow = chunk.slow.emplace_back();
        slow.planes = planes_from(p, {v[0].inv_w, v[1].inv_w, v[2].inv_w}, bary, job.perspective, a);
        slow.spans = static_cast<std::int32_t>(chunk.spans.size());
        int c0 = job.width, c1 = 0;  // the columns its spans reach: the tiles it is binned to
        for (int y = edges.y_begin; y < edges.y_end; ++y) {
            const Span span = row_span(edges, y, job.width);
            chunk.spans.push_back(span.x_begin);
            chunk.spans.push_back(span.x_end);
            if (span.x_begin < span.x_end) c0 = std::min(c0, span.x_begin), c1 = std::max(c1, span.x_end);
        }
        d.c0 = c0, d.c1 = std::max(c0, c1);
        add_to_bins(chunk, d, job);
    });
}

/// What the cull pass says of a triangle.
enum TriangleClass : std::int32_t {
    survives = 0, degenerate_area = 1, scene_culled = 2, back_culled = 3, box_empty = 4, needs_slow_path = 5,
};

/// A block of triangles through the cull pass: per triangle its TriangleClass and the
/// columns [c0, c1) and rows [r0, r1) its box can fill (valid on the fixed-point path).
struct ClassifiedBlock {
    static constexpr int size = 1024;
    std::array<std::int32_t, size> classes, c0, c1, r0, r1;
    std::array<std::int32_t, size> i0, i1, i2;  ///< the corners' positions, one array a corner
    std::array<std::int32_t, size> kept;  ///< the triangles that go on (set up or slow path), in order
    /// Per kept triangle (in the order of `kept`): the covered centres of a box of at most
    /// 2 × 2 centres (bit row·columns + column), or −1 when not computed (see small_box_mask()).
    std::array<std::int32_t, size> small_mask;
};

/// One edge's test at the four centres (px0 | px1, py0 | py1) of small_box_mask().
[[gnu::always_inline]] inline void edge_holds(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by, std::int32_t clockwise,
                       std::int32_t px0, std::int32_t px1, std::int32_t py0, std::int32_t py1, std::int32_t& in00,
                       std::int32_t& in10, std::int32_t& in01, std::int32_t& in11) {
    // Conditions as 0/1 integers by selects: GCC does not vectorise the loop when the
    // bools of several compares are combined.
    const std::int32_t dx = bx - ax, dy = by - ay;
    const std::int32_t horizontal = dy == 0 ? 1 : 0, goes_down = dy > 0 ? 1 : 0;
    // Walked downwards, f keeps its sign; walked upwards, the edge is flipped: −f.
    const std::int32_t sign = goes_down * 2 - 1;
    const std::int32_t left = goes_down == clockwise ? 0 : 1;  // inside: f ≥ 0 on a left edge, f < 0 on a right one
    const std::int32_t tx = 2 * ax, ty = 2 * ay;
    // raster.hpp's edge_function() in 32 bits (small_box_mask() says why they suffice).
    const std::int32_t f00 = sign * edge_function(px0 - tx, py0 - ty, dx, dy);
    const std::int32_t f10 = sign * edge_function(px1 - tx, py0 - ty, dx, dy);
    const std::int32_t f01 = sign * edge_function(px0 - tx, py1 - ty, dx, dy);
    const std::int32_t f11 = sign * edge_function(px1 - tx, py1 - ty, dx, dy);
    in00 &= horizontal | ((f00 >= 0 ? 1 : 0) == left ? 1 : 0);
    in10 &= horizontal | ((f10 >= 0 ? 1 : 0) == left ? 1 : 0);
    in01 &= horizontal | ((f01 >= 0 ? 1 : 0) == left ? 1 : 0);
    in11 &= horizontal | ((f11 >= 0 ? 1 : 0) == left ? 1 : 0);
}

/// The covered centres of a triangle on the grid whose box holds at most 2 × 2 centres
/// (columns [c0, c0 + columns), rows [r0, r0 + rows)) and which spans less than 2^12 grid
/// units each way (16 pixels at 8 sub-pixel bits), or −1 for any other: covered_centres()
/// without its branches, so that the cull pass computes it for a whole block at once. For an
/// edge from a to b, with f = edge_function(c − 2a, b − a) at the centre c on the doubled
/// grid, raster.hpp's fill_rule_value() is: walked downwards (or flipped, which negates f), a
/// centre is inside a right edge when f < 0 and inside a left edge when f ≥ 0; a horizontal
/// edge holds every centre. With those extents and at most 10 sub-pixel bits, |c − 2a| < 2^14 and
/// |b − a| < 2^12, so f fits in 32 bits; any other triangle is computed on zeros.
[[gnu::always_inline]] inline std::int32_t small_box_mask(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by,
                                   std::int32_t cx, std::int32_t cy, std::int32_t c0, std::int32_t columns,
                                   std::int32_t r0, std::int32_t rows, int bits) {
    const std::int32_t S = 1 << bits, reach = 1 << 12;
    const std::int32_t spans_x = std::max(std::max(ax, bx), cx) - std::min(std::min(ax, bx), cx);
    const std::int32_t spans_y = std::max(std::max(ay, by), cy) - std::min(std::min(ay, by), cy);
    const std::int32_t small = (columns > 0) & (rows > 0) & (columns <= 2) & (rows <= 2) & (bits <= 10) &
                               (spans_x >= 0) & (spans_x < reach) & (spans_y >= 0) & (spans_y < reach);
    // Relative to the first corner, so that nothing overflows.
    const std::int32_t x1 = small ? bx - ax : 0, x2 = small ? cx - ax : 0;
    const std::int32_t y1 = small ? by - ay : 0, y2 = small ? cy - ay : 0;
    const std::int32_t clockwise = x1 * y2 - x2 * y1 > 0 ? 1 : 0;
    // The doubled-grid centres of columns c0, c0 + 1 and rows r0, r0 + 1, relative to twice
    // the first corner.
    const std::int32_t px0 = small ? (2 * c0 + 1) * S - 2 * ax : 0, px1 = px0 + 2 * S;
    const std::int32_t py0 = small ? (2 * r0 + 1) * S - 2 * ay : 0, py1 = py0 + 2 * S;
    std::int32_t in00 = 1, in10 = 1, in01 = 1, in11 = 1;  // in<column><row>
    edge_holds(0, 0, x1, y1, clockwise, px0, px1, py0, py1, in00, in10, in01, in11);
    edge_holds(x1, y1, x2, y2, clockwise, px0, px1, py0, py1, in00, in10, in01, in11);
    edge_holds(x2, y2, 0, 0, clockwise, px0, px1, py0, py1, in00, in10, in01, in11);
    // Bit row·columns + column, within the box.
    const std::int32_t wide = columns == 2, tall = rows == 2;
    const std::int32_t mask = in00 + (in10 & wide) * 2 + (in01 & tall) * (wide ? 4 : 2) + (in11 & wide & tall) * 8;
    return small ? mask : -1;
}

/// A tile being drawn: its pixels [x0, x0 + w) × [y0, y0 + h) and its buffers. Depth and
/// colour are the thread's own (row j, column i at j·w + i); the visibility, the weights and
/// the columns each row reached are the thread's own too, or the frame's when it keeps them
/// for reshade() (row j, column i at j·stride + i, the reached columns at j·reach_stride).
struct TileView {
    int tile = 0, x0 = 0, y0 = 0, w = 0, h = 0;
    float* depth = nullptr;
    glm::vec3* color = nullptr;
    std::int32_t* vis = nullptr;
    float* bx = nullptr;
    float* by = nullptr;
    float* bz = nullptr;
    std::size_t stride = 0;
    std::int32_t* lo = nullptr;
    std::int32_t* hi = nullptr;
    std::size_t reach_stride = 1;
    /// With a deferred frame drawn into an 8-bit image, shading writes the image's pixels
    /// itself (row j at rgb + j·rgb_stride), not the tile's float colours: nothing is left
    /// to resolve but depth.
    Rgb8* rgb = nullptr;
    std::size_t rgb_stride = 0;
    /// The visibility and weights are the frame's (kept for reshade()): past the end of the
    /// tile's row lie the pixels of a tile another thread may be drawing.
    bool shared = false;

    /// Where the weights of pixel (column x, row j) are, in bx, by and bz.
    std::int32_t weights_at(int x, int j) const {
        return static_cast<std::int32_t>(static_cast<std::size_t>(j) * stride) + x;
    }
    /// Where its colour goes: in `rgb` when the tile writes the image itself, else in `color`.
    std::int32_t colour_at(int x, int j) const {
        const std::size_t row = rgb ? rgb_stride : static_cast<std::size_t>(w);
        return static_cast<std::int32_t>(static_cast<std::size_t>(j) * row) + x;
    }
    /// The lanes a vector loop over `count` pixels from weights index `at` (weights_at())
    /// runs: whole vectors (run_padding) where the buffers are the thread's own (padded for
    /// them), and no further than the end of the tile's row where they are shared.
    int vector_lanes(std::int32_t at, int count) const {
        const int whole = (count + run_padding - 1) / run_padding * run_padding;
        if (!shared) return whole;
        const int column = at % static_cast<std::int32_t>(stride);
        return std::min(whole, w - column);
    }
    /// Sets the colour at `to` (colour_at()), clamped to [0, 1] already.
    void put(std::int32_t to, const glm::vec3& c) const {
        if (rgb) rgb[to] = {to_8bit(c.x), to_8bit(c.y), to_8bit(c.z)};
        else color[to] = c;
    }
    /// Row j's first reached column.
    std::int32_t& lo_of(int j) const { return lo[static_cast<std::size_t>(j) * reach_stride]; }
    /// Row j's end of reached columns.
    std::int32_t& hi_of(int j) const { return hi[static_cast<std::size_t>(j) * reach_stride]; }
};

/// Where a frame's pixels go: the 8-bit image as it is written, or (for the measuring tools
/// and the tests of bit identity) a Framebuffer's float colours and depth keys.
struct FrameOutput {
    Rgb8* rgb = nullptr;         ///< 8-bit colours, row-major, or null
    glm::vec3* color = nullptr;  ///< float colours, row-major, or null
    float* depth = nullptr;      ///< depth keys, row-major, or null
    int width = 0;
    glm::vec3 background{0.0f};
    Rgb8 background8{};          ///< the background as to_8bit() quantises it
};

/// Corner k of a triangle's corners stored xyz a corner.
inline glm::vec3 corner(const float* xyz, int k) { return {xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]}; }

// ---- the vector paths ------------------------------------------------------------------------

/// How far the highlight's test raises approx_log2() (fast_math.hpp) to keep it above log₂:
/// more than its error (below 1.2·10⁻⁴, checked over every mantissa by the suite) and the
/// rounding of the test's own float arithmetic.
constexpr float log2_slack = 1.0f / 2048.0f;

/// 1 where a light's highlight may change the colour (r, g, b), 0 where it certainly cannot:
/// highlight_bias()'s test on the smallest channel the highlight adds to (`off` +∞ on the
/// channels it leaves alone), with `rho` = ρ. An infinite or NaN colour (exponent field 255)
/// is always flagged, and so is every pixel where any value of the test is NaN. Float
/// arithmetic and selects only, so that every vector path vectorises it.
inline float highlight_may_matter(float bias, float rho, float off_r, float off_g, float off_b, float r, float g,
                                  float b, float cosine) {
    const float mr = r + off_r, mg = g + off_g, mb = b + off_b;
    float m = mg < mr ? mg : mr;
    m = mb < m ? mb : m;
    const float e = static_cast<float>((std::bit_cast<std::uint32_t>(m) >> 23) & 255u);
    const float limit = e < 254.5f ? e + bias : -std::numeric_limits<float>::infinity();
    return rho * (approx_log2(cosine) + log2_slack) < limit ? 0.0f : 1.0f;
}

/// 1 where a light's highlight is on at all (float factors, for the vector loops): the
/// surface lit (n·l > 0), a view direction (`view` 1), a positive cosine, a specular term
/// (`has_spec` 1).
inline float highlight_on(bool lit, float view, float cosine, float has_spec) {
    return (lit ? 1.0f : 0.0f) * view * (cosine > 0.0f ? 1.0f : 0.0f) * has_spec;
}

/// A colour channel as glm::clamp(c, 0, 1) leaves it: min(max(c, 0), 1), in glm's order of
/// operands (a NaN stays a NaN), as selects the vector loops take.
inline float clamp_channel(float c) {
    c = c < 0.0f ? 0.0f : c;
    return 1.0f < c ? 1.0f : c;
}

/// The `Math` of specular_term() for a power taken before: its "cosine" is cos^ρ itself
/// (replay(), which takes powf() in scalar code and adds the terms in vector loops).
struct PowerTaken {
    static float pow(float power, float) { return power; }
};

// The loops that carry most of the work (fast_kernels.inc) are compiled once for each vector
// path and chosen when a frame starts: one binary uses AVX-512 where the CPU has it, AVX2 or
// SSE2 elsewhere (vector_path.hpp). Each copy computes the same IEEE operations in the same
// order, so the image does not depend on the path.
// [fast_vector_paths]
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define MOTOR_WIDE_PATHS 1
namespace path_avx512 {
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512bw,avx512dq,avx2,prefer-vector-width=512")
#include "fast_kernels.inc"
#pragma GCC pop_options
}  // namespace path_avx512
namespace path_avx2 {
#pragma GCC push_options
#pragma GCC target("avx2")
#include "fast_kernels.inc"
#pragma GCC pop_options
}  // namespace path_avx2
#else
#define MOTOR_WIDE_PATHS 0
#endif
namespace path_sse2 {
#include "fast_kernels.inc"
}  // namespace path_sse2

/// The path the loops of the frame being drawn take: set before its threads start, read by
/// all of them (atomic, so that two frames drawn at once by different threads stay defined).
std::atomic<VectorPath> active_path{VectorPath::sse2};

#if MOTOR_WIDE_PATHS
#define MOTOR_ON_PATH(...)                                         \
    switch (active_path.load(std::memory_order_relaxed)) {        \
        case VectorPath::avx512: return path_avx512::__VA_ARGS__; \
        case VectorPath::avx2: return path_avx2::__VA_ARGS__;     \
        default: return path_sse2::__VA_ARGS__;                   \
    }
#else
#define MOTOR_ON_PATH(...) return path_sse2::__VA_ARGS__;
#endif

// Each loop called by its name, on the active path.
template <bool Perspective, class... A>
void transform_vertices(A&&... a) {
    MOTOR_ON_PATH(transform_vertices<Perspective>(std::forward<A>(a)...))
}
template <class... A>
void transform_normals(A&&... a) {
    MOTOR_ON_PATH(transform_normals(std::forward<A>(a)...))
}
template <class... A>
void classify_triangles(A&&... a) {
    MOTOR_ON_PATH(classify_triangles(std::forward<A>(a)...))
}
template <class... A>
void small_box_masks(A&&... a) {
    MOTOR_ON_PATH(small_box_masks(std::forward<A>(a)...))
}
template <int NL, bool Blinn, bool Tex, bool First, bool Last, class... A>
void phong_pass(A&&... a) {
    MOTOR_ON_PATH(phong_pass<NL, Blinn, Tex, First, Last>(std::forward<A>(a)...))
}
template <bool Perspective, class... A>
void interpolate_run(A&&... a) {
    MOTOR_ON_PATH(interpolate_run<Perspective>(std::forward<A>(a)...))
}
template <class... A>
void depth_test_span(A&&... a) {
    MOTOR_ON_PATH(depth_test_span(std::forward<A>(a)...))
}
template <class... A>
void resolve_tile(A&&... a) {
    MOTOR_ON_PATH(resolve_tile(std::forward<A>(a)...))
}
template <bool Tex, class... A>
void replay_ambient(A&&... a) {
    MOTOR_ON_PATH(replay_ambient<Tex>(std::forward<A>(a)...))
}
template <bool Tex, class... A>
void replay_diffuse(A&&... a) {
    MOTOR_ON_PATH(replay_diffuse<Tex>(std::forward<A>(a)...))
}
template <class... A>
void replay_specular(A&&... a) {
    MOTOR_ON_PATH(replay_specular(std::forward<A>(a)...))
}
template <class... A>
void clamp_colours(A&&... a) {
    MOTOR_ON_PATH(clamp_colours(std::forward<A>(a)...))
}
template <class... A>
void colour_bytes(A&&... a) {
    MOTOR_ON_PATH(colour_bytes(std::forward<A>(a)...))
}
template <class... A>
std::pair<int, int> flagged_range(A&&... a) {
    MOTOR_ON_PATH(flagged_range(std::forward<A>(a)...))
}
#undef MOTOR_ON_PATH
// [fast_vector_paths]

/// Sets up a triangle that survived the cull pass on the fixed-point path: its covered
/// centres when its box is small (dropping it when it covers none), its depth plane, and
/// its copies in the bins of the tiles it reaches.
void setup_triangle(const TriangleJob& job, const ObjectFrame& of, const FastMesh& fm, int o, int t,
                    const ClassifiedBlock& block, int j, Chunk& chunk) {
    const int bits = job.bits;
    const bool flat = job.options.shading == ShadingMode::flat;
    const bool perspective_depth = job.projection.kind == ProjectionKind::perspective;
    const float scale = static_cast<float>(1 << bits);
    const ObjectFrame::ScreenPoint* screen = of.screen.data();
    const std::array<int, 3>& ix = fm.positions[static_cast<std::size_t>(t)];
    const ObjectFrame::ScreenPoint& a = screen[ix[0]];
    const ObjectFrame::ScreenPoint& b = screen[ix[1]];
    const ObjectFrame::ScreenPoint& c = screen[ix[2]];
    const std::int32_t xs[3] = {a.gx, b.gx, c.gx}, ys[3] = {a.gy, b.gy, c.gy};
    const std::int64_t area = grid_area(xs, ys);
    const auto at = static_cast<std::size_t>(block.kept[static_cast<std::size_t>(j)]);
    const int c0 = block.c0[at], c1 = block.c1[at], r0 = block.r0[at], r1 = block.r1[at];
    const std::int32_t small_mask = block.small_mask[static_cast<std::size_t>(j)];
    const int columns = c1 - c0, rows = r1 - r0;
    std::int32_t how = edge_walk;
    std::uint32_t mask = 0;
    if (columns > 0 && rows > 0 && columns <= 8 && columns * rows <= 32) {
        // A small box: its few centres tested here, once, with the scan's own rule.
        // None covered is the exact form of the box test: nothing to set up.
        mask = small_mask >= 0 ? static_cast<std::uint32_t>(small_mask)
                               : covered_centres(xs, ys, area > 0, bits, c0, columns, r0, rows);
        if (mask == 0 && job.fast.cull_small) {
            ++chunk.counts.culled_small;
            return;
        }
        how = covered_mask;
    }
    ++chunk.stats.drawn;
    DrawnTri d;
    set_corners(fm, of, job.options.shading == ShadingMode::phong, o, t, d);
    for (int k = 0; k < 3; ++k) d.x[k] = xs[k], d.y[k] = ys[k];
    const std::array<float, 3> depth{a.depth, b.depth, c.depth};
    for (std::size_t k = 0; k < 3; ++k)
        d.inv_w[k] = perspective_depth ? depth[k] : of.inv_w[static_cast<std::size_t>(ix[k])];
    // The area in pixels², as signed_double_area() gives it: exact, a power-of-two rescaling.
    d.z = depth_plane(grid_corners(xs, ys, scale), depth, static_cast<double>(area) / (double(scale) * double(scale)));
    d.zdx_f = static_cast<float>(d.z.dx);
    d.c0 = c0, d.c1 = std::max(c0, c1);
    d.r0 = r0, d.r1 = std::max(r0, r1);
    d.how = how;
    d.mask = mask;
    d.clockwise = area > 0;
    d.face = -1;
    if (flat) {
        ++chunk.stats.vertices_lit;
        d.face = static_cast<std::int32_t>(chunk.faces.size());
        chunk.faces.push_back({o, t, flat_face(job.contexts[static_cast<std::size_t>(o)], of, fm, t)});
    }
    add_to_bins(chunk, d, job);
}

/// How many kept triangles ahead the triangle stage asks for the corners it will copy (and
/// twice as far ahead for their normals' indices, which the cull pass did not read).
constexpr int prefetch_ahead = 8;

/// Asks the cache for a triangle's camera-space corners and normals, which set_corners()
/// will copy: on a dense mesh few triangles survive the cull pass, so these reads are
/// sparse, and without a prefetch each is a cache miss the loop waits for.
inline void prefetch_corners(const ObjectFrame& of, const FastMesh& fm, int t) {
    for (std::size_t k = 0; k < 3; ++k) {
        __builtin_prefetch(&of.camera[static_cast<std::size_t>(fm.positions[static_cast<std::size_t>(t)][k])]);
        const int n = fm.normals[static_cast<std::size_t>(t)][k];
        if (n >= 0) __builtin_prefetch(&of.normal[static_cast<std::size_t>(n)]);
    }
}

/// Counts the culled triangles of a classified block by class (a vector loop), and lists the
/// others (to set up, or for the slow path) in order, without a branch per triangle.
/// Returns how many it listed.
int keep_survivors(ClassifiedBlock& block, int n, Chunk& chunk) {
    const std::int32_t* classes = block.classes.data();
    std::int32_t degenerate = 0, scene = 0, back = 0, small = 0;
#pragma omp simd reduction(+ : degenerate, scene, back, small)
    for (int i = 0; i < n; ++i) {
        const std::int32_t k = classes[i];
        degenerate += k == degenerate_area;
        scene += k == scene_culled;
        back += k == back_culled;
        small += k == box_empty;
    }
    chunk.stats.degenerate += degenerate;
    chunk.stats.culled += scene + back;
    chunk.counts.culled_back += back;
    chunk.counts.culled_small += small;
    // The survivors of 64 triangles as bits, then listed a set bit at a time: on a dense mesh
    // most are culled, and a store a triangle waited on the count of the one before.
    int count = 0;
    for (int base = 0; base < n; base += 64) {
        const int m = std::min(64, n - base);
        std::uint64_t kept = 0;
        for (int i = 0; i < m; ++i) {
            const std::int32_t k = classes[base + i];
            kept |= static_cast<std::uint64_t>((k == survives) | (k == needs_slow_path)) << i;
        }
        for (; kept != 0; kept &= kept - 1)
            block.kept[static_cast<std::size_t>(count++)] = base + std::countr_zero(kept);
    }
    return count;
}

/// Culls and sets up the triangles of one chunk, in order, and bins them to tiles.
void triangle_stage(const TriangleJob& job, Chunk& chunk) {
    chunk.slow.clear();
    chunk.spans.clear();
    chunk.faces.clear();
    chunk.stats = {};
    chunk.counts = {};
    chunk.bins.resize(static_cast<std::size_t>(job.tiles_x) *
                      static_cast<std::size_t>((job.height + job.tile_size - 1) / job.tile_size));
    for (auto& bin : chunk.bins) bin.clear();
    EdgeBuffer edges;
    ClassifiedBlock classified;
    const int bits = job.bits;
    const bool scene_cull = job.options.raster.cull == CullMode::back;
    for (std::size_t o = 0; o < job.objects->size(); ++o) {
        const ObjectFrame& of = (*job.objects)[o];
        const FastMesh& fm = job.fast_scene->meshes[o];
        const long long first = of.first_triangle;
        const long long count = static_cast<long long>(fm.positions.size());
        const long long begin = std::max(chunk.begin, first), end = std::min(chunk.end, first + count);
        if (begin >= end) continue;
        chunk.stats.triangles_in += end - begin;
        if (!of.visible) {
            chunk.counts.culled_frustum += end - begin;
            continue;
        }
        const bool cull_back = of.cull_back;
        const bool back_positive = of.back_is_positive;
        const ObjectFrame::ScreenPoint* screen = of.screen.data();
        constexpr long long block = ClassifiedBlock::size;
        // Blocks of triangles classified at once; then the block's survivors one by one (the
        // culled ones are only counted: a branch per culled triangle, taken at random, costs
        // more than the test itself).
        for (long long block_begin = begin; block_begin < end; block_begin += block) {
            const int n = static_cast<int>(std::min(block, end - block_begin));
            classify_triangles(screen, fm.positions.data() + (block_begin - first), n, bits, job.width, job.height,
                               scene_cull, cull_back, back_positive, job.fast.cull_small, classified);
            const int kept_count = keep_survivors(classified, n, chunk);
            small_box_masks(screen, kept_count, bits, classified);
            for (int j = 0; j < kept_count; ++j) {
                const int base = static_cast<int>(block_begin - first);
                if (j + 2 * prefetch_ahead < kept_count)
                    __builtin_prefetch(&fm.normals[static_cast<std::size_t>(
                        base + classified.kept[static_cast<std::size_t>(j + 2 * prefetch_ahead)])]);
                if (j + prefetch_ahead < kept_count)
                    prefetch_corners(of, fm, base + classified.kept[static_cast<std::size_t>(j + prefetch_ahead)]);
                const int i = classified.kept[static_cast<std::size_t>(j)];
                const int t = static_cast<int>(block_begin + i - first);
                if (classified.classes[static_cast<std::size_t>(i)] == needs_slow_path)
                    slow_triangle(job, static_cast<int>(o), t, chunk, edges);
                else
                    setup_triangle(job, of, fm, static_cast<int>(o), t, classified, j, chunk);
            }
        }
    }
}

// ---- scan conversion -------------------------------------------------------------------------

/// Calls span(y, x_begin, x_end) for each row of [y_begin, y_end) where the triangle covers
/// pixel centres: the pixels scan_triangle() would produce, by raster.hpp's grid_edge() (the
/// edge functions with the top-left rule, fill_rule_value()) within the box's rows and
/// columns (grid_first_centre()); a long row solves value + k·step_x ≥ 0 for k instead.
template <class SpanFn>
inline void for_each_span(const DrawnTri& t, const Chunk& chunk, int bits, int y_begin, int y_end,
                          SpanFn&& span) {
    const int ya = std::max(t.r0, y_begin), yb = std::min(t.r1, y_end);
    if (ya >= yb) return;
    if (t.how >= 0) {
        const std::int32_t* s = chunk.spans.data() + chunk.slow[static_cast<std::size_t>(t.how)].spans + 2 * (ya - t.r0);
        for (int y = ya; y < yb; ++y, s += 2)
            if (s[0] < s[1]) span(y, s[0], s[1]);
        return;
    }
    const int columns = t.c1 - t.c0;
    if (t.how == covered_mask) {
        const std::uint32_t row_bits = columns >= 32 ? ~0u : (1u << columns) - 1u;
        for (int y = ya; y < yb; ++y) {
            const std::uint32_t bits_of_row = (t.mask >> ((y - t.r0) * columns)) & row_bits;
            if (bits_of_row != 0)
                span(y, t.c0 + std::countr_zero(bits_of_row), t.c0 + 32 - std::countl_zero(bits_of_row));
        }
        return;
    }
    EdgeFunctions edges(t.x, t.y, t.clockwise != 0, bits, t.c0, ya);
    std::int64_t* g = edges.g;
    const std::int64_t* ga = edges.ga;
    const std::int64_t* gb = edges.gb;
    if (columns <= 8) {
        // A narrow box: each centre of the row tested, into a bit a column, without a branch.
        for (int y = ya; y < yb; ++y) {
            std::uint32_t inside = 0;
            for (int k = 0; k < columns; ++k) {
                const std::int64_t in = (g[0] + k * ga[0]) | (g[1] + k * ga[1]) | (g[2] + k * ga[2]);
                inside |= static_cast<std::uint32_t>(in >= 0) << k;
            }
            if (inside != 0) span(y, t.c0 + std::countr_zero(inside), t.c0 + 32 - std::countl_zero(inside));
            g[0] += gb[0], g[1] += gb[1], g[2] += gb[2];
        }
        return;
    }
    for (int y = ya; y < yb; ++y) {
        std::int64_t lo = 0, hi = columns;
        for (int e = 0; e < 3; ++e) {
            if (ga[e] > 0) {
                if (g[e] < 0) lo = std::max(lo, (-g[e] + ga[e] - 1) / ga[e]);
            } else if (ga[e] < 0) {
                if (g[e] < 0) hi = 0;
                else hi = std::min(hi, g[e] / -ga[e] + 1);
            }
        }
        if (lo < hi) span(y, t.c0 + static_cast<int>(lo), t.c0 + static_cast<int>(hi));
        g[0] += gb[0], g[1] += gb[1], g[2] += gb[2];
    }
}

// ---- shading ----------------------------------------------------------------------------------

/// The weights of the triangle seen at pixel `at` of the frame, as scan_triangle() hands
/// them to its fragment: stepped from the span's start (stored by the scan), then divided
/// by their sum for perspective-correct weights: raster.hpp's fragment_weights(), written
/// out, because calling it changed GCC's inlining in the shading loops (callgrind: 1.9 M more
/// instructions in shade_list over 3 frames of the 69k bunny).
inline glm::vec3 stored_weights(const TileView& T, std::size_t at, bool perspective) {
    const glm::vec3 b(T.bx[at], T.by[at], T.bz[at]);
    return perspective ? b / (b.x + b.y + b.z) : b;
}

/// The highlight's skip, computed rather than looked up. Adding a positive term smaller than
/// half an ulp of a float leaves it as it is; half an ulp of a channel whose exponent field
/// is e is 2^(e−151) (e = 0, the subnormals, included: it is smaller there). The term
/// κ_E·L·cos^ρ, with powf()'s error and the product's rounding allowed for (a factor
/// 1 + 2^−20), stays below that where κ_max·(1 + 2^−20)·cos^ρ < 2^(e−151), that is where
///     ρ·log₂(cos) < e + bias,   bias = −151 − log₂(κ_max·(1 + 2^−20)),
/// κ_max the largest channel of κ_E·L. The bias, rounded down; −∞ (no term is left out)
/// where the test does not hold: no positive finite κ_max, or ρ below 1 or not finite (the
/// slack of highlight_may_matter() covers its float rounding from ρ = 1 up).
// [fast_negligible_cosine]
float highlight_bias(double ks_max, double rho) {
    constexpr float never = -std::numeric_limits<float>::infinity();
    if (!(ks_max > 0.0) || !std::isfinite(ks_max) || !(rho >= 1.0) || !std::isfinite(rho)) return never;
    const double bias = -151.0 - std::log2(ks_max * (1.0 + std::ldexp(1.0, -20)));
    float f = static_cast<float>(bias);
    if (static_cast<double>(f) > bias) f = std::nextafter(f, never);
    return f;
}
// [fast_negligible_cosine]

/// The kernel of an object. `skip` false: no specular term is left out (every highlight is
/// flagged for replay()), for powers other than std::pow, whose error highlight_bias() allows for.
PhongKernel phong_kernel(const ShadingContext& c, bool skip) {
    PhongKernel k;
    k.material = c.material;
    k.ambient_light = c.ambient_light;
    const double rho = c.material.shininess;
    for (const LightInCamera& light : c.lights) {
        LightTerms t;
        t.light = light;
        // The specular term at cosine 1 (pow(1, ρ) = 1 exactly): its largest value, κ_E·L.
        const glm::vec3 peak = specular_term<StandardMath>(c.material, light.radiance, 1.0f);
        double ks_max = 0.0;
        for (int ch = 0; ch < 3; ++ch) {
            t.off[ch] = peak[ch] != 0.0f ? 0.0f : std::numeric_limits<float>::infinity();
            ks_max = std::max(ks_max, std::fabs(double(peak[ch])));
            if (!std::isfinite(peak[ch])) ks_max = std::numeric_limits<double>::infinity();
        }
        // The term is exactly zero only when every κ_E·L is zero and cos^ρ stays finite.
        t.has_spec = !(ks_max == 0.0 && rho > 0.0 && rho < 1e6);
        if (skip) t.bias = highlight_bias(ks_max, rho);
        k.lights.push_back(t);
    }
    return k;
}

/// illumination()'s sum again for the flagged pixels of a batch (those between the first and
/// the last flagged, where the others come out as they were), from their stored dot products
/// and their own terms, with every specular term that can change the sum: a light at a time,
/// its diffuse term and the test in one vector loop, Math's power in scalar code where the
/// test says the term matters, and the terms added in another vector loop. Leaves the
/// colours clamped.
template <class Math>
void replay(const PhongKernel& K, int n, bool textured, TileScratch& s, long long& powf_calls) {
    const auto [begin, end] = flagged_range(n, s);
    if (begin >= end) return;
    textured ? replay_ambient<true>(K, begin, end, s) : replay_ambient<false>(K, begin, end, s);
    const std::size_t stride = static_cast<std::size_t>(s.capacity);
    for (int l = 0; l < static_cast<int>(K.lights.size()); ++l) {
        textured ? replay_diffuse<true>(K, l, begin, end, s) : replay_diffuse<false>(K, l, begin, end, s);
        // [fast_replay]
        const float* cosine = s.cs.data() + static_cast<std::size_t>(l) * stride;
        for (int i = begin; i < end; ++i) {
            const auto j = static_cast<std::size_t>(i);
            if (!(s.want[j] > 0.0f)) continue;
            s.power[j] = Math::pow(cosine[j], K.material.shininess);  // specular_term()'s power
            ++powf_calls;
        }
        // [fast_replay]
        replay_specular(K, l, begin, end, s);
    }
    clamp_colours(begin, end, s);
}

// [fast_specialise]
template <bool Blinn, bool Tex>
void phong_lights(const PhongKernel& K, int n, TileScratch& s) {
    const int count = static_cast<int>(K.lights.size());
    if (count == 0) return phong_pass<0, Blinn, Tex, true, true>(K, 0, n, s);
    if (count == 1) return phong_pass<1, Blinn, Tex, true, true>(K, 0, n, s);
    if (count == 2) return phong_pass<2, Blinn, Tex, true, true>(K, 0, n, s);
    phong_pass<2, Blinn, Tex, true, false>(K, 0, n, s);
    int l = 2;
    for (; l + 2 < count; l += 2) phong_pass<2, Blinn, Tex, false, false>(K, l, n, s);
    if (count - l == 2) phong_pass<2, Blinn, Tex, false, true>(K, l, n, s);
    else phong_pass<1, Blinn, Tex, false, true>(K, l, n, s);
}
// [fast_specialise]

/// What shading a list of pixels needs besides the object.
struct ShadeJob {
    const FastFrameData* frame;
    ShadingMode mode;
    SpecularModel specular;
    Sampler sampler;
    bool specialise;
    bool perspective;
    MathMode math;  ///< the square roots and powers of the illumination model
};

/// Shades pixels of a tile (weights at[i], colour to[i]: TileView::weights_at() and
/// colour_at()) showing drawn triangles id[i] of one object; writes their clamped colours.
/// The pixels of one run (the same triangle, side by side in the weight arrays) share its
/// corners; their weights are the ones the scan stored.
template <ShadingMode Mode, bool Vector, class Math>
void shade_list_as(const ShadeJob& job, const ShadeObject& so, const TileView& T, int n, const std::int32_t* at,
                   const std::int32_t* to, const std::int32_t* ids, TileScratch& s, long long& powf_calls) {
    const int tile = T.tile;
    const FastFrameData& F = *job.frame;
    const bool textured_object = so.texture != nullptr;
    const Mesh& mesh = so.object->mesh;
    const ObjectFrame& of = *so.frame;
    for (int i = 0; i < n;) {
        const std::int32_t id = ids[i];
        int end = i + 1;
        while (end < n && ids[end] == id && at[end] == at[end - 1] + 1) ++end;
        const Chunk& chunk = F.chunk_of(id);
        const DrawnTri& t = F.drawn(tile, id);
        const Triangle* tri = (textured_object || Mode == ShadingMode::gouraud)
                                  ? &mesh.triangles[static_cast<std::size_t>(t.triangle)]
                                  : nullptr;
        const bool textured = textured_object && carries_texture(*tri);
        std::array<glm::vec2, 3> uv{};
        if (textured) uv = triangle_uvs(mesh, *tri);
        std::array<LitColor, 3> lit;
        if constexpr (Mode == ShadingMode::gouraud) {
            const auto& v = so.object->triangle_vertices[static_cast<std::size_t>(t.triangle)];
            for (std::size_t k = 0; k < 3; ++k) lit[k] = of.lit[static_cast<std::size_t>(v[k])];
        }
        const float* P = t.corner_p;
        const float* N = t.corner_n;
        if constexpr (Mode == ShadingMode::phong && Vector) {
            // A run of an untextured face: its pixels in one vector loop, rounded up to
            // whole vectors (run_padding).
            if (end - i >= run_shortest && !textured) {
                const auto first = static_cast<std::size_t>(at[i]);
                const int lanes = T.vector_lanes(at[i], end - i);
                if (job.perspective)
                    interpolate_run<true>(P, N, T.bx + first, T.by + first, T.bz + first, lanes, s, i);
                else
                    interpolate_run<false>(P, N, T.bx + first, T.by + first, T.bz + first, lanes, s, i);
                if (textured_object)
                    for (; i < end; ++i) {
                        const auto j = static_cast<std::size_t>(i);
                        s.ar[j] = 1.0f, s.ag[j] = 1.0f, s.ab[j] = 1.0f;
                    }
                i = end;
                continue;
            }
        }
        for (; i < end; ++i) {
            const glm::vec3 bary = stored_weights(T, static_cast<std::size_t>(at[i]), job.perspective);
            const glm::vec3 albedo =
                textured ? sample(*so.texture, interpolate_uv(uv, bary), job.sampler) : glm::vec3(1.0f);
            if constexpr (Mode == ShadingMode::flat) {
                const LitColor& face = chunk.faces[static_cast<std::size_t>(t.face)].lit;
                T.put(to[i], glm::clamp(lit_with(face, albedo), 0.0f, 1.0f));
            } else if constexpr (Mode == ShadingMode::gouraud) {
                const LitColor blended{interpolate({lit[0].specular, lit[1].specular, lit[2].specular}, bary),
                                       interpolate({lit[0].scaled, lit[1].scaled, lit[2].scaled}, bary)};
                T.put(to[i], glm::clamp(lit_with(blended, albedo), 0.0f, 1.0f));
            } else {
                const glm::vec3 p = interpolate({corner(P, 0), corner(P, 1), corner(P, 2)}, bary);
                const glm::vec3 nrm = interpolate({corner(N, 0), corner(N, 1), corner(N, 2)}, bary);
                if constexpr (!Vector) {
                    T.put(to[i], glm::clamp(illumination<Math>(so.context.material, albedo, p, Math::normalize(nrm),
                                                                 so.context.ambient_light, so.context.lights,
                                                                 so.context.specular),
                                              0.0f, 1.0f));
                } else {
                    const auto j = static_cast<std::size_t>(i);
                    s.px[j] = p.x, s.py[j] = p.y, s.pz[j] = p.z;
                    s.nx[j] = nrm.x, s.ny[j] = nrm.y, s.nz[j] = nrm.z;
                    if (textured_object) s.ar[j] = albedo.x, s.ag[j] = albedo.y, s.ab[j] = albedo.z;
                }
            }
        }
    }
    if constexpr (Mode == ShadingMode::phong && Vector) {
        const PhongKernel& K = so.kernel;
        const bool blinn = job.specular == SpecularModel::blinn_phong;
        if (blinn) textured_object ? phong_lights<true, true>(K, n, s) : phong_lights<true, false>(K, n, s);
        else textured_object ? phong_lights<false, true>(K, n, s) : phong_lights<false, false>(K, n, s);
        // The last pass left the colours clamped; the flagged pixels' are made again.
        replay<Math>(K, n, textured_object, s, powf_calls);
        if (T.rgb) {
            // As bytes, then copied out a stretch of neighbouring pixels at a time.
            colour_bytes(n, s);
            const Rgb8* bytes = s.rgb8.data();
            for (int i = 0; i < n;) {
                int end = i + 1;
                while (end < n && to[end] == to[end - 1] + 1) ++end;
                std::memcpy(static_cast<void*>(T.rgb + to[i]), bytes + i,
                            static_cast<std::size_t>(end - i) * sizeof(Rgb8));
                i = end;
            }
        } else {
            for (int i = 0; i < n; ++i) {
                const auto j = static_cast<std::size_t>(i);
                T.color[to[i]] = glm::vec3(s.cr[j], s.cg[j], s.cb[j]);
            }
        }
    }
}

void shade_list(const ShadeJob& job, const ShadeObject& so, const TileView& T, int n, const std::int32_t* at,
                const std::int32_t* to, const std::int32_t* ids, TileScratch& s, long long& powf_calls) {
    // Flat and Gouraud light before the pixels (with the frame's Math there). The vector
    // loop takes exact square roots only; with fast ones Phong is illumination<FastMath>()
    // per pixel.
    using enum ShadingMode;
    switch (job.mode) {
        case flat:
            return shade_list_as<flat, false, StandardMath>(job, so, T, n, at, to, ids, s, powf_calls);
        case gouraud:
            return shade_list_as<gouraud, false, StandardMath>(job, so, T, n, at, to, ids, s, powf_calls);
        case phong:
            switch (job.math) {
                case MathMode::exact:
                    if (job.specialise)
                        return shade_list_as<phong, true, StandardMath>(job, so, T, n, at, to, ids, s, powf_calls);
                    return shade_list_as<phong, false, StandardMath>(job, so, T, n, at, to, ids, s, powf_calls);
                case MathMode::fast_pow:
                    if (job.specialise)
                        return shade_list_as<phong, true, FastPowMath>(job, so, T, n, at, to, ids, s, powf_calls);
                    return shade_list_as<phong, false, FastPowMath>(job, so, T, n, at, to, ids, s, powf_calls);
                case MathMode::fast:
                    return shade_list_as<phong, false, FastMath>(job, so, T, n, at, to, ids, s, powf_calls);
            }
    }
}

/// Fills `n` colours with the background: a black one as bytes (memset), any other from a
/// 16-pixel pattern, block by block — not one 12-byte store a pixel.
void fill_background(glm::vec3* out, int n, const glm::vec3& background) {
    if (n <= 0) return;
    if (std::bit_cast<std::uint32_t>(background.x) == 0 && std::bit_cast<std::uint32_t>(background.y) == 0 &&
        std::bit_cast<std::uint32_t>(background.z) == 0) {
        std::memset(static_cast<void*>(out), 0, static_cast<std::size_t>(n) * sizeof(glm::vec3));
        return;
    }
    constexpr int block = 16;
    std::array<glm::vec3, block> pattern;
    pattern.fill(background);
    int i = 0;
    for (; i + block <= n; i += block) std::memcpy(static_cast<void*>(out + i), pattern.data(), sizeof pattern);
    for (; i < n; ++i) out[i] = background;
}

/// Fills `n` 8-bit pixels with `c`: a grey (black included) as bytes (memset), any other
/// colour from a 16-pixel pattern, block by block — not three byte stores a pixel.
static_assert(sizeof(Rgb8) == 3, "fill_rgb() sets an 8-bit image as bytes");
void fill_rgb(Rgb8* out, int n, Rgb8 c) {
    if (n <= 0) return;
    if (c.r == c.g && c.g == c.b) {
        std::memset(static_cast<void*>(out), c.r, static_cast<std::size_t>(n) * sizeof(Rgb8));
        return;
    }
    constexpr int block = 16;
    std::array<Rgb8, block> pattern;
    pattern.fill(c);
    int i = 0;
    for (; i + block <= n; i += block) std::memcpy(static_cast<void*>(out + i), pattern.data(), sizeof pattern);
    for (; i < n; ++i) out[i] = c;
}

/// The buffers of `tile`: the thread's scratch, or the frame's own where it keeps them; with
/// `direct`, the 8-bit output's own pixels for its colours.
TileView tile_view(FastFrameData& F, TileScratch& s, int tile, Rgb8* direct = nullptr) {
    TileView v;
    v.tile = tile;
    const int tx = tile % F.tiles_x, ty = tile / F.tiles_x;
    v.x0 = tx * F.tile_size, v.y0 = ty * F.tile_size;
    v.w = std::min(F.tile_size, F.width - v.x0), v.h = std::min(F.tile_size, F.height - v.y0);
    v.depth = s.tile_depth.data();
    v.color = s.tile_color.data();
    if (F.kept) {
        const std::size_t at = static_cast<std::size_t>(v.y0) * static_cast<std::size_t>(F.width) + static_cast<std::size_t>(v.x0);
        v.vis = F.vis.data() + at, v.bx = F.bx.data() + at, v.by = F.by.data() + at, v.bz = F.bz.data() + at;
        v.stride = static_cast<std::size_t>(F.width);
        const std::size_t reach = static_cast<std::size_t>(v.y0) * static_cast<std::size_t>(F.tiles_x) + static_cast<std::size_t>(tx);
        v.lo = F.row_lo.data() + reach, v.hi = F.row_hi.data() + reach;
        v.reach_stride = static_cast<std::size_t>(F.tiles_x);
        v.shared = true;
    } else {
        v.vis = s.tile_vis.data(), v.bx = s.tile_bx.data(), v.by = s.tile_by.data(), v.bz = s.tile_bz.data();
        v.stride = static_cast<std::size_t>(v.w);
        v.lo = s.tile_lo.data(), v.hi = s.tile_hi.data();
        v.reach_stride = 1;
    }
    if (direct) {
        v.rgb = direct + static_cast<std::size_t>(v.y0) * static_cast<std::size_t>(F.width) +
                static_cast<std::size_t>(v.x0);
        v.rgb_stride = static_cast<std::size_t>(F.width);
    }
    return v;
}

/// Shades a batch of a tile's covered pixels (the lists of `s`), an object at a time.
void shade_batch_of(const ShadeJob& job, const std::vector<ShadeObject>& objects, const TileView& T, int n,
                    TileScratch& s, long long& powf_calls) {
    if (n == 0) return;
    if (objects.size() == 1) {
        shade_list(job, objects[0], T, n, s.at.data(), s.to.data(), s.id.data(), s, powf_calls);
        return;
    }
    const FastFrameData& F = *job.frame;
    for (std::size_t o = 0; o < objects.size(); ++o) {
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const auto k = static_cast<std::size_t>(i);
            if (F.drawn(T.tile, s.id[k]).object != static_cast<std::int32_t>(o)) continue;
            const auto to = static_cast<std::size_t>(m);
            s.sub_at[to] = s.at[k], s.sub_to[to] = s.to[k], s.sub_id[to] = s.id[k];
            ++m;
        }
        if (m > 0) shade_list(job, objects[o], T, m, s.sub_at.data(), s.sub_to.data(), s.sub_id.data(), s, powf_calls);
    }
}

/// Shades the covered pixels of a tile from its visibility buffer, in batches of about
/// shade_batch pixels gathered row by row; the rest get the background.
void shade_tile(const ShadeJob& job, const std::vector<ShadeObject>& objects, const TileView& T,
                const FrameOutput& output, TileScratch& s, long long& covered, long long& powf_calls) {
    int n = 0;
    for (int j = 0; j < T.h; ++j) {
        const std::int32_t* vis = T.vis + static_cast<std::size_t>(j) * T.stride;
        const int lo = T.lo_of(j), hi = std::max(lo, T.hi_of(j));
        const std::int32_t row = T.colour_at(0, j);
        if (T.rgb) {
            fill_rgb(T.rgb + row, lo, output.background8);
            fill_rgb(T.rgb + row + hi, T.w - hi, output.background8);
        } else {
            fill_background(T.color + row, lo, output.background);
            fill_background(T.color + row + hi, T.w - hi, output.background);
        }
        const std::int32_t weights = T.weights_at(0, j);
        for (int x = lo; x < hi; ++x) {
            const std::int32_t id = vis[x];
            if (id < 0) {
                T.put(row + x, output.background);
                continue;
            }
            const auto k = static_cast<std::size_t>(n);
            s.at[k] = weights + x, s.to[k] = row + x, s.id[k] = id;
            ++n;
        }
        if (n >= shade_batch) {
            covered += n;
            shade_batch_of(job, objects, T, n, s, powf_calls);
            n = 0;
        }
    }
    covered += n;
    shade_batch_of(job, objects, T, n, s, powf_calls);
}

// ---- the frame ------------------------------------------------------------------------------

int thread_count(const FastOptions& fast) {
#ifdef _OPENMP
    return fast.threads > 0 ? fast.threads : std::max(1, omp_get_max_threads());
#else
    (void)fast;
    return 1;
#endif
}

int thread_index() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

bool fast_path_supports(const RenderOptions& options) {
    return options.raster.stepping == EdgeStepping::direct && options.raster.subpixel_bits >= 0;
}

/// The shading contexts of a frame: material, lights in camera space, texture.
std::vector<ShadeObject> shade_objects(const Scene& scene, const FastScene& fast, const FastFrameData& F,
                                       const glm::mat4& world_to_camera, MathMode math) {
    const std::vector<LightInCamera> lights = lights_in_camera(scene.lighting, world_to_camera);
    std::vector<ShadeObject> objects(scene.objects.size());
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const SceneMaterial& material = scene.materials[static_cast<std::size_t>(object.material)];
        ShadeObject& so = objects[o];
        so.object = &object;
        so.frame = &F.objects[o];
        so.context = ShadingContext{material.material, glm::vec3(1.0f), scene.lighting.ambient, lights,
                                    F.options.specular};
        so.texture = F.options.textures && material.texture && fast.meshes[o].any_textured ? &*material.texture
                                                                                           : nullptr;
        so.kernel = phong_kernel(so.context, math == MathMode::exact);
    }
    return objects;
}

/// Gouraud shading: every shading vertex lit once, as object_in_camera() does.
void light_vertices(const FastScene& fast, const std::vector<ShadeObject>& objects, std::vector<ObjectFrame>& frames,
                    int threads, long long& lit) {
    for (std::size_t o = 0; o < objects.size(); ++o) {
        const SceneObject& object = *objects[o].object;
        ObjectFrame& of = frames[o];
        const auto count = static_cast<long long>(object.vertices.size());
        of.lit.resize(object.vertices.size());
        lit += count;
        const ShadingContext& context = objects[o].context;
        const FastMesh& mesh = fast.meshes[o];
#pragma omp parallel for num_threads(threads) schedule(static)
        for (long long v = 0; v < count; ++v) {
            const ShadingVertex& sv = object.vertices[static_cast<std::size_t>(v)];
            const Vec4& p = of.camera[static_cast<std::size_t>(mesh.position_index[static_cast<std::size_t>(sv.position)])];
            const Vec4& n = of.normal[static_cast<std::size_t>(mesh.normal_index[static_cast<std::size_t>(sv.normal)])];
            of.lit[static_cast<std::size_t>(v)] = light_point_with(of.math, context, {p.x, p.y, p.z}, {n.x, n.y, n.z});
        }
    }
}

/// The bounding-sphere test: true when the sphere is entirely outside one of the six
/// planes of the view volume (Gribb–Hartmann planes of camera→clip), with a margin for
/// the float rounding of the vertices' own path.
bool sphere_outside(const FastMesh& m, const glm::mat4& model_to_camera, const glm::mat4& camera_to_clip) {
    const glm::dmat4 mc(model_to_camera), pc(camera_to_clip);
    const glm::dvec4 c = mc * glm::dvec4(glm::dvec3(m.centre), 1.0);
    // How far model→camera can stretch a radius: its 2-norm, at most sqrt(‖M‖₁·‖M‖∞)
    // (exactly 1 for a rotation about an axis of the frame).
    double column_sum = 0.0, row_sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        column_sum = std::max(column_sum, std::fabs(mc[i][0]) + std::fabs(mc[i][1]) + std::fabs(mc[i][2]));
        row_sum = std::max(row_sum, std::fabs(mc[0][i]) + std::fabs(mc[1][i]) + std::fabs(mc[2][i]));
    }
    const double radius = double(m.radius) * std::sqrt(column_sum * row_sum) * (1.0 + 1e-9);
    if (!std::isfinite(radius) || !std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z)) return false;
    const glm::dvec4 row[4] = {glm::dvec4(pc[0][0], pc[1][0], pc[2][0], pc[3][0]),
                               glm::dvec4(pc[0][1], pc[1][1], pc[2][1], pc[3][1]),
                               glm::dvec4(pc[0][2], pc[1][2], pc[2][2], pc[3][2]),
                               glm::dvec4(pc[0][3], pc[1][3], pc[2][3], pc[3][3])};
    // [fast_cull_frustum]
    for (int axis = 0; axis < 3; ++axis)
        for (const double sign : {1.0, -1.0}) {
            const glm::dvec4 plane = row[3] + sign * row[axis];
            const double normal = glm::length(glm::dvec3(plane));
            const double distance = glm::dot(glm::dvec3(plane), glm::dvec3(c)) + plane.w * c.w;
            const double margin = radius * normal * 1.001 + 1e-5 * (std::fabs(plane.w) + normal * glm::length(glm::dvec3(c))) + 1e-12;
            if (distance < -margin) return true;
        }
    // [fast_cull_frustum]
    return false;
}

void check_camera(const Scene& scene, int camera) {
    if (camera < 0 || camera >= static_cast<int>(scene.cameras.size()))
        throw Error(scene.file, "no camera " + std::to_string(camera + 1) + " (the scene has " +
                                    std::to_string(scene.cameras.size()) + ")");
}

/// The wall time of a parallel pass shared among its stages in proportion to the time the
/// threads spent in each (their sum can exceed the wall time: the threads ran side by side).
void split_by_thread_time(double wall_ms, const std::vector<double>& raster, const std::vector<double>& shade,
                          const std::vector<double>& resolve, FastCounts& counts) {
    double r = 0.0, s = 0.0, w = 0.0;
    for (const double v : raster) r += v;
    for (const double v : shade) s += v;
    for (const double v : resolve) w += v;
    const double sum = r + s + w;
    if (!(sum > 0.0)) return;
    counts.raster_ms = wall_ms * r / sum;
    counts.shade_ms = wall_ms * s / sum;
    counts.resolve_ms = wall_ms * w / sum;
}

// [fast_tiles]
/// The side of a tile: FastOptions::tile_size, or the size measured best on this project's
/// machine (docs/making_it_fast.md, section 5): 128, whose buffers (depth, visibility and
/// weights: 20 bytes a pixel, 320 KiB; 12 more for float colours when a Framebuffer is drawn)
/// stay in the core's 1 MiB L2 cache while the tile is scanned, shaded and written out; 64
/// where 128 would leave fewer than eight tiles a thread, too few to keep every thread busy.
int choose_tile_size(const FastOptions& fast, int width, int height, int threads) {
    // A tile larger than the image is the image: its buffers are not sized past it.
    if (fast.tile_size > 0) return std::min(fast.tile_size, std::max(width, height));
    constexpr int measured_best = 128, smaller = 64;
    const long long tiles = static_cast<long long>((width + measured_best - 1) / measured_best) *
                            ((height + measured_best - 1) / measured_best);
    return tiles >= 8LL * threads ? measured_best : smaller;
}
// [fast_tiles]

/// Spans at least this long take depth_test_span(); a single pixel is tested on its own, and
/// sets up the weight planes only if it wins. Measured from 1 to 8 (one thread; the 3.7k,
/// 69k and 1.1M bunnies, 400 × 400 to 3840 × 2160): every span (1) was 3–4 % slower on the
/// dense meshes, 8 up to 7 % slower on the 3.7k bunny; 2 was best or within noise on each.
constexpr int vector_span = 2;

/// Clears what a span [xs, xe) of a row reaches beyond the row's cleared columns [lo, hi):
/// its depth to "nothing drawn", its visibility to none.
inline void clear_reached(float* d, std::int32_t* v, std::int32_t& lo, std::int32_t& hi, int xs, int xe) {
    constexpr float nothing = -std::numeric_limits<float>::infinity();
    if (lo >= hi) {
        std::fill(d + xs, d + xe, nothing);
        std::fill(v + xs, v + xe, -1);
        lo = xs, hi = xe;
        return;
    }
    if (xs < lo) {
        std::fill(d + xs, d + lo, nothing);
        std::fill(v + xs, v + lo, -1);
        lo = xs;
    }
    if (xe > hi) {
        std::fill(d + hi, d + xe, nothing);
        std::fill(v + hi, v + xe, -1);
        hi = xe;
    }
}

/// Scan-converts the triangles binned to one tile, in order, into its visibility buffer (with
/// each winning fragment's weights) and its depth; with `forward`, shades each fragment that
/// passes the depth test at once. A span is cut to the tile's columns, its steps still
/// counted from its first centre, so each pixel gets the values scan_triangle() gives it.
/// Only what spans reach is cleared, as they reach it.
void raster_tile(const FastFrameData& F, const TileView& T, TileScratch& s, bool forward, const ShadeJob* job,
                 const std::vector<ShadeObject>* objects, long long& fragments, long long& shaded,
                 long long& powf_calls) {
    const int y_begin = T.y0, y_end = T.y0 + T.h, x_begin = T.x0, x_end = T.x0 + T.w;
    for (int j = 0; j < T.h; ++j) T.lo_of(j) = T.w, T.hi_of(j) = 0;
    for (std::size_t c = 0; c < F.chunks.size(); ++c) {
        const Chunk& chunk = F.chunks[c];
        const std::vector<DrawnTri>& bin = chunk.bins[static_cast<std::size_t>(T.tile)];
        const std::int32_t base = static_cast<std::int32_t>(c) << FastFrameData::chunk_shift;
        for (std::size_t index = 0; index < bin.size(); ++index) {
            const DrawnTri& t = bin[index];
            const std::int32_t id = base | static_cast<std::int32_t>(index);
            const glm::dvec2 p0 = first_corner(t, chunk, F.bits);
            // The weight planes, set up once the triangle wins a pixel of this tile.
            WeightPlanes w;
            bool have_planes = false;
            for_each_span(t, chunk, F.bits, y_begin, y_end, [&](int y, int xs, int xe) {
                // The span's columns within the tile [la, lb), k0 steps from its first centre.
                const int la = std::max(xs, x_begin) - x_begin, lb = std::min(xe, x_end) - x_begin;
                if (la >= lb) return;
                const int k0 = la + x_begin - xs;
                fragments += lb - la;
                const int j = y - y_begin;
                const std::size_t at = static_cast<std::size_t>(j) * T.stride;
                float* d = T.depth + static_cast<std::size_t>(j) * static_cast<std::size_t>(T.w);
                std::int32_t* v = T.vis + at;
                float* bxs = T.bx + at;
                float* bys = T.by + at;
                float* bzs = T.bz + at;
                clear_reached(d, v, T.lo_of(j), T.hi_of(j), la, lb);
                // scan_triangle(): the depth at the span's first centre in double, then float steps.
                const double ry = y + 0.5 - p0.y, rx = xs + 0.5 - p0.x;
                const float z0 = static_cast<float>(t.z.at(rx, ry));
                if (!forward && lb - la >= vector_span) {
                    // The depth test and the weights in one vector loop, over whole vectors
                    // where the buffers allow (the lanes past the span leave them as they are).
                    if (!have_planes) w = planes_of(t, chunk, F.bits, F.perspective), have_planes = true;
                    const glm::vec3 b0 = w.at(rx, ry);
                    const int count = lb - la, lanes = T.vector_lanes(T.weights_at(la, j), count);
                    depth_test_span(d + la, v + la, bxs + la, bys + la, bzs + la, count, lanes, k0, z0, t.zdx_f, id,
                                    b0, w.bdx);
                    return;
                }
                int first = lb;  // the first pixel the span wins
                for (int x = la; x < lb; ++x) {
                    const float z = z0 + t.zdx_f * static_cast<float>(x + x_begin - xs);
                    if (z > d[x]) {
                        d[x] = z;
                        v[x] = id;
                        first = std::min(first, x);
                    }
                }
                if (first == lb) return;
                if (!have_planes) w = planes_of(t, chunk, F.bits, F.perspective), have_planes = true;
                // scan_triangle()'s weights: the planes at the span's first centre in double,
                // then float steps; stored where the span won.
                const glm::vec3 b0 = w.at(rx, ry);
                int n = 0;
                for (int x = first; x < lb; ++x) {
                    if (v[x] != id) continue;
                    const float k = static_cast<float>(x + x_begin - xs);
                    bxs[x] = b0.x + w.bdx[0] * k;
                    bys[x] = b0.y + w.bdx[1] * k;
                    bzs[x] = b0.z + w.bdx[2] * k;
                    if (forward) {
                        const auto slot = static_cast<std::size_t>(n);
                        s.sub_at[slot] = T.weights_at(x, j), s.sub_to[slot] = T.colour_at(x, j), s.sub_id[slot] = id;
                        ++n;
                    }
                }
                if (!forward) return;
                shaded += n;
                shade_list(*job, (*objects)[static_cast<std::size_t>(t.object)], T, n, s.sub_at.data(),
                           s.sub_to.data(), s.sub_id.data(), s, powf_calls);
            });
        }
    }
}

/// A tile no triangle reaches: the background written once, its depth "nothing drawn", and
/// its rows marked as reaching no column (what reshade() and object_at() read of a kept frame).
void resolve_empty_tile(const TileView& T, const FrameOutput& out) {
    for (int j = 0; j < T.h; ++j) {
        const std::size_t at = static_cast<std::size_t>(T.y0 + j) * static_cast<std::size_t>(out.width) +
                               static_cast<std::size_t>(T.x0);
        if (out.rgb) fill_rgb(out.rgb + at, T.w, out.background8);
        if (out.color) fill_background(out.color + at, T.w, out.background);
        if (out.depth) std::fill(out.depth + at, out.depth + at + T.w, -std::numeric_limits<float>::infinity());
        T.lo_of(j) = T.w, T.hi_of(j) = 0;
    }
}

/// True when no chunk binned a triangle to `tile`.
bool tile_empty(const FastFrameData& F, int tile) {
    for (const Chunk& c : F.chunks)
        if (!c.bins[static_cast<std::size_t>(tile)].empty()) return false;
    return true;
}

/// Pixels of a forward-drawn tile that something covers.
long long covered_in_tile(const TileView& T) {
    long long n = 0;
    for (int j = 0; j < T.h; ++j) {
        const float* d = T.depth + static_cast<std::size_t>(j) * static_cast<std::size_t>(T.w);
        for (int x = T.lo_of(j); x < T.hi_of(j); ++x) n += d[x] != -std::numeric_limits<float>::infinity();
    }
    return n;
}

/// Shades every tile (in parallel) from the kept visibility buffer and writes its colours
/// out: reshade()'s pass.
// [fast_reshade]
void shade_tiles(FastFrameData& F, const ShadeJob& job, const std::vector<ShadeObject>& objects,
                 const FrameOutput& out, int threads, RenderStats& stats) {
    std::fill(F.tile_pixels.begin(), F.tile_pixels.end(), 0);
    std::fill(F.tile_powf.begin(), F.tile_powf.end(), 0);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int tile = 0; tile < F.tiles; ++tile) {
        TileScratch& s = F.scratch[static_cast<std::size_t>(thread_index())];
        const TileView T = tile_view(F, s, tile, out.rgb);
        const auto k = static_cast<std::size_t>(tile);
        shade_tile(job, objects, T, out, s, F.tile_pixels[k], F.tile_powf[k]);
        resolve_tile(T, out, false);
    }
    for (int tile = 0; tile < F.tiles; ++tile) {
        stats.pixels_covered += F.tile_pixels[static_cast<std::size_t>(tile)];
        F.counts.powf_calls += F.tile_powf[static_cast<std::size_t>(tile)];
    }
    stats.fragments_shaded = stats.pixels_covered;
}
// [fast_reshade]

/// What render_fast() checks before it draws.
void check_prepared(const FastScene& prepared, int camera) {
    if (!prepared.scene) throw Error("", "render_fast: the FastScene was not prepared (prepare_fast)");
    const Scene& scene = *prepared.scene;
    if (prepared.meshes.size() != scene.objects.size())
        throw Error(scene.file, "render_fast: the scene's objects changed since prepare_fast");
    for (std::size_t o = 0; o < scene.objects.size(); ++o)
        if (prepared.meshes[o].positions.size() != scene.objects[o].mesh.triangles.size() ||
            prepared.meshes[o].x.size() != scene.objects[o].mesh.positions.size())
            throw Error(scene.file, "render_fast: a mesh changed since prepare_fast");
    check_camera(scene, camera);
}

/// Starts a frame: forgets the last one. True when render() must draw it instead.
bool begin_frame(FastFrameData& F, const FastOptions& fast, const RenderOptions& options) {
    F.valid = false;
    F.counts = {};
    F.counts.threads = thread_count(fast);
    F.counts.fell_back = !fast_path_supports(options);
    F.counts.vector_path = choose_vector_path(fast.vector_path);
    active_path.store(F.counts.vector_path, std::memory_order_relaxed);
    return F.counts.fell_back;
}

/// Sizes what the frame keeps: the per-pixel record only when it is asked for (freed
/// otherwise, so that a frame costs its tiles and its output), the tiles' counters.
void size_frame(FastFrameData& F, const FastOptions& fast, int lights) {
    const std::size_t pixels = static_cast<std::size_t>(F.width) * static_cast<std::size_t>(F.height);
    F.kept = fast.keep_visibility;
    if (F.kept) {
        F.vis.resize(pixels);
        F.bx.resize(pixels + run_padding);
        F.by.resize(pixels + run_padding);
        F.bz.resize(pixels + run_padding);
        F.row_lo.assign(static_cast<std::size_t>(F.height) * static_cast<std::size_t>(F.tiles_x), 0);
        F.row_hi.assign(static_cast<std::size_t>(F.height) * static_cast<std::size_t>(F.tiles_x), 0);
    } else {
        for (auto* v : {&F.vis, &F.row_lo, &F.row_hi}) std::vector<std::int32_t>().swap(*v);
        for (auto* v : {&F.bx, &F.by, &F.bz}) std::vector<float>().swap(*v);
    }
    F.scratch.resize(static_cast<std::size_t>(F.threads));
    for (TileScratch& s : F.scratch) s.reserve(F.tile_size, lights);
    const auto tiles = static_cast<std::size_t>(F.tiles);
    for (auto* v : {&F.tile_pixels, &F.tile_fragments, &F.tile_shaded, &F.tile_powf}) v->assign(tiles, 0);
    for (auto* v : {&F.tile_raster_ms, &F.tile_shade_ms, &F.tile_resolve_ms}) v->assign(tiles, 0.0);
}

/// The fast path of a frame of width × height pixels into `out`.
RenderStats draw_fast(const FastScene& prepared, int camera, const RenderOptions& options, int width, int height,
                      FrameOutput out, const FastOptions& fast, FastFrameData& F) {
    const Scene& scene = *prepared.scene;
    if (width < 1 || height < 1)
        throw Error(scene.file, "render_fast: the target is " + std::to_string(width) + "x" + std::to_string(height) +
                                    " pixels (it needs at least one)");
    const int threads = F.counts.threads;
    RenderStats stats;
    const Stopwatch total;
    Stopwatch stage;
    const SceneCamera& cam = scene.cameras[static_cast<std::size_t>(camera)];
    Projection projection = cam.projection;
    projection.aspect = static_cast<float>(width) / static_cast<float>(height);
    const glm::mat4 camera_to_clip = projection_matrix(projection);
    out.width = width;
    out.background = scene.background;
    out.background8 = {to_8bit(scene.background.x), to_8bit(scene.background.y), to_8bit(scene.background.z)};

    F.scene = &prepared;
    F.camera = camera;
    F.options = options;
    F.fast = fast;
    F.width = width;
    F.height = height;
    F.bits = std::min(options.raster.subpixel_bits, max_subpixel_bits);
    F.perspective = options.raster.interpolation == Interpolation::perspective;
    F.threads = threads;
    F.tile_size = choose_tile_size(fast, width, height, threads);
    F.tiles_x = (width + F.tile_size - 1) / F.tile_size;
    F.tiles_y = (height + F.tile_size - 1) / F.tile_size;
    F.tiles = F.tiles_x * F.tiles_y;
    F.counts.tiles = F.tiles;
    F.counts.tile_size = F.tile_size;
    size_frame(F, fast, static_cast<int>(scene.lighting.lights.size()));

    // Vertices: every object's, once, on every thread.
    F.objects.resize(scene.objects.size());
    long long triangles = 0;
    const float scale = static_cast<float>(1 << F.bits);
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
        const SceneObject& object = scene.objects[o];
        const FastMesh& m = prepared.meshes[o];
        ObjectFrame& of = F.objects[o];
        of.math = fast.math;
        of.model_to_camera = cam.world_to_camera * model_matrix(object.rotation, object.translation, object.turn_y);
        of.camera_to_clip = camera_to_clip;
        const glm::mat3 normal_to_camera = normal_matrix(of.model_to_camera);  // throws when singular
        of.first_triangle = triangles;
        triangles += static_cast<long long>(m.positions.size());
        of.visible = !(fast.cull_frustum && sphere_outside(m, of.model_to_camera, camera_to_clip));
        const std::size_t n = m.x.size();
        of.inv_w.resize(n);
        of.camera.resize(n);
        of.screen.resize(n);
        of.normal.resize(m.nx.size());
        if (!of.visible) {
            of.cull_back = false;
            continue;
        }
        const auto blocks = static_cast<long long>((n + 4095) / 4096);
        const auto nblocks = static_cast<long long>((m.nx.size() + 4095) / 4096);
        long long slow = 0;
#pragma omp parallel num_threads(threads)
        {
#pragma omp for schedule(dynamic, 4) reduction(+ : slow) nowait
            for (long long b = 0; b < blocks; ++b) {
                const std::size_t begin = static_cast<std::size_t>(b) * 4096, end = std::min(n, begin + 4096);
                if (projection.kind == ProjectionKind::perspective)
                    transform_vertices<true>(m, of.model_to_camera, camera_to_clip, static_cast<float>(F.width),
                                             static_cast<float>(F.height), scale, begin, end, of);
                else
                    transform_vertices<false>(m, of.model_to_camera, camera_to_clip, static_cast<float>(F.width),
                                              static_cast<float>(F.height), scale, begin, end, of);
                for (std::size_t i = begin; i < end; ++i) slow += of.screen[i].fast != fast_vertex;
            }
#pragma omp for schedule(static)
            for (long long b = 0; b < nblocks; ++b) {
                const std::size_t begin = static_cast<std::size_t>(b) * 4096,
                                  end = std::min(m.nx.size(), begin + 4096);
                transform_normals(m, normal_to_camera, begin, end, of);
            }
        }
        of.slow_vertices = slow;
        // [fast_cull_back]
        // Back faces may go when the surface is closed and the eye is outside it: every
        // vertex in front of the near plane. The sign of a back face's screen area follows
        // the mesh's orientation and the handedness of model→camera.
        const float det = glm::determinant(glm::mat3(of.model_to_camera));
        of.cull_back = fast.cull_back_faces && m.closed && m.outward != 0 && slow == 0 && std::isfinite(det) &&
                       det != 0.0f;
        of.back_is_positive = (m.outward > 0) == (det > 0.0f);
        // [fast_cull_back]
    }
    std::vector<ShadeObject> objects = shade_objects(scene, prepared, F, cam.world_to_camera, fast.math);
    if (options.shading == ShadingMode::gouraud) light_vertices(prepared, objects, F.objects, threads, stats.vertices_lit);
    stats.times.vertex_ms = stage.ms();

    // Triangles: cull, set up and bin, in runs of the triangle sequence, four runs a thread
    // taken as threads come free (a thread the system holds back then delays no one).
    stage.restart();
    const int needed = static_cast<int>((triangles + FastFrameData::max_chunk_triangles - 1) /
                                        FastFrameData::max_chunk_triangles);
    const int chunk_count = std::max(needed, threads == 1 ? 1 : std::min(4 * threads, FastFrameData::max_chunks));
    if (chunk_count > FastFrameData::max_chunks)
        throw Error(scene.file, "render_fast: too many triangles (" + std::to_string(triangles) + ")");
    F.chunks.resize(static_cast<std::size_t>(chunk_count));
    for (int c = 0; c < chunk_count; ++c) {
        F.chunks[static_cast<std::size_t>(c)].begin = triangles * c / chunk_count;
        F.chunks[static_cast<std::size_t>(c)].end = triangles * (c + 1) / chunk_count;
    }
    TriangleJob job{&scene, &prepared, &F.objects, {}, options, fast, F.width, F.height,
                    F.bits, F.tile_size, F.tiles_x, F.perspective, projection};
    for (const ShadeObject& so : objects) job.contexts.push_back(so.context);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int c = 0; c < chunk_count; ++c) triangle_stage(job, F.chunks[static_cast<std::size_t>(c)]);
    for (const Chunk& chunk : F.chunks) {
        stats.triangles_in += chunk.stats.triangles_in;
        stats.clipped_away += chunk.stats.clipped_away;
        stats.clipped_cut += chunk.stats.clipped_cut;
        stats.culled += chunk.stats.culled;
        stats.degenerate += chunk.stats.degenerate;
        stats.drawn += chunk.stats.drawn;
        stats.vertices_lit += chunk.stats.vertices_lit;
        F.counts.culled_frustum += chunk.counts.culled_frustum;
        F.counts.culled_back += chunk.counts.culled_back;
        F.counts.culled_small += chunk.counts.culled_small;
        F.counts.slow_path += chunk.counts.slow_path;
    }

    F.counts.triangle_ms = stage.ms();

    // [fast_visibility_buffer]
    // Tiles, as threads come free: scan-convert, then shade each visible pixel once, then
    // write the tile out.
    const ShadeJob shade_job{&F, options.shading, options.specular, options.sampler, fast.specialise, F.perspective,
                             fast.math};
    const bool forward = !fast.visibility_buffer;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
    for (int tile = 0; tile < F.tiles; ++tile) {
        TileScratch& s = F.scratch[static_cast<std::size_t>(thread_index())];
        const TileView T = tile_view(F, s, tile, forward ? nullptr : out.rgb);
        const auto k = static_cast<std::size_t>(tile);
        Stopwatch part;
        if (tile_empty(F, tile)) {
            resolve_empty_tile(T, out);
            F.tile_resolve_ms[k] = part.ms();
            continue;
        }
        long long fragments = 0, shaded = 0, powf_calls = 0, covered = 0;
        if (forward) fill_background(T.color, T.w * T.h, scene.background);
        raster_tile(F, T, s, forward, &shade_job, &objects, fragments, shaded, powf_calls);
        F.tile_raster_ms[k] = part.ms();
        part.restart();
        if (forward) covered = covered_in_tile(T);
        else
            shade_tile(shade_job, objects, T, out, s, covered, powf_calls);
        F.tile_shade_ms[k] = part.ms();
        part.restart();
        resolve_tile(T, out, true);
        F.tile_resolve_ms[k] = part.ms();
        F.tile_fragments[k] = fragments;
        F.tile_shaded[k] = shaded;
        F.tile_powf[k] = powf_calls;
        F.tile_pixels[k] = covered;
    }
    // [fast_visibility_buffer]
    for (int tile = 0; tile < F.tiles; ++tile) {
        const auto k = static_cast<std::size_t>(tile);
        stats.fragments += F.tile_fragments[k];
        F.counts.powf_calls += F.tile_powf[k];
        stats.pixels_covered += F.tile_pixels[k];
        if (forward) stats.fragments_shaded += F.tile_shaded[k];
    }
    if (!forward) stats.fragments_shaded = stats.pixels_covered;
    stats.times.raster_ms = stage.ms();
    F.counts.band_ms = stats.times.raster_ms - F.counts.triangle_ms;
    stats.times.total_ms = total.ms();
    F.counts.vertex_ms = stats.times.vertex_ms;
    F.counts.bin_ms = F.counts.triangle_ms;
    split_by_thread_time(F.counts.band_ms, F.tile_raster_ms, F.tile_shade_ms, F.tile_resolve_ms, F.counts);
    F.valid = true;
    return stats;
}

/// The output of a Framebuffer: float colours and depth keys.
FrameOutput output_of(Framebuffer& target) {
    const std::size_t pixels = static_cast<std::size_t>(target.width) * static_cast<std::size_t>(std::max(target.height, 0));
    target.color.resize(pixels);
    target.depth.resize(pixels);
    FrameOutput out;
    out.color = target.color.data();
    out.depth = target.depth.data();
    return out;
}

/// The output of an 8-bit image.
FrameOutput output_of(Image& target) {
    const std::size_t pixels = static_cast<std::size_t>(std::max(target.width, 0)) * static_cast<std::size_t>(std::max(target.height, 0));
    target.pixels.resize(pixels);
    FrameOutput out;
    out.rgb = target.pixels.data();
    return out;
}

/// Shades the last frame again (reshade()), or draws it again where it kept no record.
template <class Target>
RenderStats reshade_into(const FastScene& prepared, FastFrame& frame, Target& target, std::size_t pixels,
                         const FastOptions& fast) {
    FastFrameData& F = frame.data();
    const FastFrameData& cF = F;
    if (!cF.valid) throw Error("", "reshade: the frame has no visibility buffer (draw it with render_fast first)");
    if (cF.scene != &prepared || !prepared.scene)
        throw Error("", "reshade: the frame was drawn from another FastScene");
    if (target.width != cF.width || target.height != cF.height ||
        pixels != static_cast<std::size_t>(cF.width) * static_cast<std::size_t>(cF.height))
        throw Error("", "reshade: the target is not the size of the frame");
    if (!cF.kept) {
        // Nothing kept to shade from: the whole frame again, with the frame's own options.
        const int camera = cF.camera;
        const RenderOptions options = cF.options;
        return render_fast(prepared, camera, options, target, fast, &frame);
    }
    const Scene& scene = *prepared.scene;
    check_camera(scene, F.camera);
    RenderStats stats;
    const Stopwatch total;
    const int threads = thread_count(fast);
    if (static_cast<int>(F.scratch.size()) < threads) F.scratch.resize(static_cast<std::size_t>(threads));
    for (TileScratch& s : F.scratch) s.reserve(F.tile_size, static_cast<int>(scene.lighting.lights.size()));
    F.counts.powf_calls = 0;
    F.counts.vector_path = choose_vector_path(fast.vector_path);
    active_path.store(F.counts.vector_path, std::memory_order_relaxed);
    const SceneCamera& cam = scene.cameras[static_cast<std::size_t>(F.camera)];
    for (ObjectFrame& of : F.objects) of.math = fast.math;  // this call's, as a full frame with `fast` would
    std::vector<ShadeObject> objects = shade_objects(scene, prepared, F, cam.world_to_camera, fast.math);
    if (F.options.shading == ShadingMode::gouraud) light_vertices(prepared, objects, F.objects, threads, stats.vertices_lit);
    if (F.options.shading == ShadingMode::flat) {
        const int chunks = static_cast<int>(F.chunks.size());
#pragma omp parallel for num_threads(threads) schedule(static, 1)
        for (int c = 0; c < chunks; ++c)
        {
            Chunk& chunk = F.chunks[static_cast<std::size_t>(c)];
            for (Face& face : chunk.faces)
                face.lit = flat_face(objects[static_cast<std::size_t>(face.object)].context,
                                     F.objects[static_cast<std::size_t>(face.object)],
                                     prepared.meshes[static_cast<std::size_t>(face.object)], face.triangle);
        }
        for (const Chunk& c : F.chunks) stats.vertices_lit += static_cast<long long>(c.faces.size());
    }
    stats.times.vertex_ms = total.ms();
    const Stopwatch shading;
    const ShadeJob job{&F, F.options.shading, F.options.specular, F.options.sampler, fast.specialise, F.perspective,
                       fast.math};
    FrameOutput out = output_of(target);
    out.width = F.width;
    out.background = scene.background;
    out.background8 = {to_8bit(scene.background.x), to_8bit(scene.background.y), to_8bit(scene.background.z)};
    shade_tiles(F, job, objects, out, threads, stats);
    stats.times.raster_ms = shading.ms();
    stats.times.total_ms = total.ms();
    return stats;
}

}  // namespace

RenderStats render_fast(const FastScene& prepared, int camera, const RenderOptions& options, Framebuffer& target,
                        const FastOptions& fast, FastFrame* frame_ptr) {
    check_prepared(prepared, camera);
    FastFrame local;
    FastFrameData& F = (frame_ptr ? *frame_ptr : local).data();
    if (begin_frame(F, fast, options)) return render(*prepared.scene, camera, options, target);
    return draw_fast(prepared, camera, options, target.width, target.height, output_of(target), fast, F);
}

RenderStats render_fast(const FastScene& prepared, int camera, const RenderOptions& options, Image& target,
                        const FastOptions& fast, FastFrame* frame_ptr) {
    check_prepared(prepared, camera);
    FastFrame local;
    FastFrameData& F = (frame_ptr ? *frame_ptr : local).data();
    if (begin_frame(F, fast, options)) {
        Framebuffer plain(target.width, target.height);
        const RenderStats stats = render(*prepared.scene, camera, options, plain);
        target = plain.to_image();
        return stats;
    }
    return draw_fast(prepared, camera, options, target.width, target.height, output_of(target), fast, F);
}

RenderStats render_fast(const Scene& scene, int camera, const RenderOptions& options, Framebuffer& target,
                        const FastOptions& fast) {
    const FastScene prepared = prepare_fast(scene);
    return render_fast(prepared, camera, options, target, fast, nullptr);
}

RenderStats reshade(const FastScene& prepared, FastFrame& frame, Framebuffer& target, const FastOptions& fast) {
    return reshade_into(prepared, frame, target, target.color.size(), fast);
}

RenderStats reshade(const FastScene& prepared, FastFrame& frame, Image& target, const FastOptions& fast) {
    return reshade_into(prepared, frame, target, target.pixels.size(), fast);
}

}  // namespace motor
