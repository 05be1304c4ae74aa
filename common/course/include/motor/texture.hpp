#pragma once
/// \file texture.hpp
/// \brief Textures (report section 5.2): images in uv space, nearest and bilinear sampling
/// with repeat or clamp at the borders, textures on chosen faces only, planar uvs for a
/// patch of a mesh that has none, and the procedural images behind the committed textures.
///
/// uv conventions, exactly: u runs left → right and v bottom → top across the image, as in
/// OBJ (`vt 0 0` is the bottom-left corner of the image, `vt 1 1` the top-right). A Texture
/// stores its texels like an Image, row 0 at the top, so row 0 is the strip v ∈ (1 − 1/H, 1]
/// and texel (i, j) has its centre at u = (i + ½)/W, v = 1 − (j + ½)/H.

#include <array>
#include <cmath>
#include <filesystem>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/pipeline.hpp"
#include "motor/raster.hpp"

namespace motor {

/// An image to be sampled: colour values in [0, 1], row-major, row 0 at the TOP of the
/// image (v = 1), as in Image. The values are the image's 8-bit values / 255 with no gamma
/// decoding, because the framebuffer writes its values out with no gamma encoding either:
/// an unlit texture renders to the bytes of its PNG.
struct Texture {
    int width = 0;                   ///< texels per row
    int height = 0;                  ///< rows
    std::vector<glm::vec3> texels;   ///< row-major, top row first

    /// The texel in column i of row j (no bounds check).
    const glm::vec3& at(int i, int j) const {
        return texels[static_cast<std::size_t>(j) * width + i];
    }
};

/// How a colour is read between texel centres.
enum class Filter {
    nearest,   ///< the texel whose square contains the point
    bilinear,  ///< the four texels around the point, weighted by distance to their centres
};

/// What uv outside [0, 1] means.
enum class Wrap {
    repeat,  ///< the texture tiles the plane: u and u + 1 read the same texel
    clamp,   ///< the border texels extend outward for ever
};

/// How to read a texture.
struct Sampler {
    Filter filter = Filter::bilinear;  ///< between texel centres
    Wrap wrap = Wrap::repeat;          ///< outside [0, 1]
};

/// What sample() returns when it cannot read a colour: a uv that is NaN or infinite, or an
/// empty texture. Magenta, so that the mistake shows in the picture instead of hiding.
inline constexpr glm::vec3 missing_texel_color{1.0f, 0.0f, 1.0f};

/// The colour of `texture` at `uv`. Any uv is safe: huge and negative values wrap or clamp,
/// a non-finite one (or an empty texture) gives missing_texel_color.
glm::vec3 sample(const Texture& texture, glm::vec2 uv, const Sampler& sampler);

/// An 8-bit image as a texture: each channel / 255, row 0 still at the top.
Texture texture_from_image(const Image& image);

/// The largest texture load_texture accepts, in texels (4096 × 4096: 192 MiB as floats).
inline constexpr long long max_texture_texels = 4096LL * 4096LL;

/// Reads a PNG with stb_image (image.hpp's read_image checks the header size before allocating);
/// throws motor::Error for a missing, corrupt or absurdly large image.
/// "Absurdly large" is more than max_texture_texels texels, decided from the header alone.
Texture load_texture(const std::filesystem::path& path);

/// True when every corner of the triangle has a uv: the faces that carry a texture. The
/// others are never sampled.
inline bool carries_texture(const Triangle& triangle) {
    return triangle.corners[0].uv >= 0 && triangle.corners[1].uv >= 0 && triangle.corners[2].uv >= 0;
}

/// The uvs of a triangle's three corners; the triangle must carry a texture.
inline std::array<glm::vec2, 3> triangle_uvs(const Mesh& mesh, const Triangle& triangle) {
    return {mesh.uvs[triangle.corners[0].uv], mesh.uvs[triangle.corners[1].uv],
            mesh.uvs[triangle.corners[2].uv]};
}

/// The uv at a fragment: its barycentric weights (perspective-correct or affine, as the
/// rasterizer made them) applied to the corners' uvs.
inline glm::vec2 interpolate_uv(const std::array<glm::vec2, 3>& uv, const glm::vec3& bary) {
    // BEGIN SOLUTION chapter-07
    return bary.x * uv[0] + bary.y * uv[1] + bary.z * uv[2];
    // END SOLUTION
}

/// The position of the mesh nearest to `point` (the first such in index order): seen from
/// an eye at `point`, that vertex can have nothing in front of it, so it is visible.
/// Throws motor::Error for a mesh without positions or a non-finite point.
glm::vec3 nearest_position(const Mesh& mesh, glm::vec3 point);

/// The faces that carry a texture when a mesh has no UVs of its own: the `count` triangles whose centroids are nearest to `centre`.
/// Nearest first; equal distances in index order, so the choice is deterministic. A count
/// ≤ 0 gives none, one above the number of triangles gives them all. Throws motor::Error
/// for a non-finite centre.
std::vector<int> faces_nearest(const Mesh& mesh, glm::vec3 centre, int count);

/// Gives the chosen faces UVs by projecting their corners onto the plane of their mean normal, fitted to [0,1]²;
/// adds the uvs to mesh.uvs and sets those corners' uv index; other faces keep uv = −1.
/// The mean normal is the area-weighted sum of the faces' normals. Seen from its front,
/// u runs along (world y) × normal and v along normal × u, so the patch's texture stands
/// upright (v up) and unmirrored. One uniform scale fits the larger extent to [0, 1] and
/// the other is centred, so a square texel stays square. Corners that share a position
/// share one new uv. Throws motor::Error for a face index out of range.
void generate_planar_uvs(Mesh& mesh, const std::vector<int>& faces);

/// Which triangle was drawn last at each pixel of a render, −1 where none: what a test
/// needs to tell which face made a pixel.
using TriangleIds = std::vector<int>;

// [draw_textured_mesh]
/// Draws `mesh` (positions already in `clip`) into `target` with a depth test on 1/z.
/// A face that carries a texture gets albedo = sample(texture, uv); any other face gets
/// `plain_albedo` and is never sampled. `light(int triangle, const Fragment&, glm::vec3
/// albedo)` returns the pixel's colour (return the albedo itself for an unlit render).
/// When `ids` is not null it is resized to the target and receives the triangle index of
/// every pixel written.
template <class Light>
void draw_textured_mesh(const Mesh& mesh, std::span<const glm::vec4> clip, ProjectionKind kind,
                        const RasterOptions& options, const Texture& texture,
                        const Sampler& sampler, glm::vec3 plain_albedo, Framebuffer& target,
                        TriangleIds* ids, Light&& light) {
    // BEGIN SOLUTION chapter-07
    if (ids) ids->assign(target.color.size(), -1);
    const Viewport viewport{target.width, target.height};
    draw_mesh(mesh, clip, kind, viewport, options, [&](int t, const Fragment& f) {
        if (!target.depth_test(f.x, f.y, f.depth)) return;
        const Triangle& triangle = mesh.triangles[static_cast<std::size_t>(t)];
        const glm::vec3 albedo =
            carries_texture(triangle)
                ? sample(texture, interpolate_uv(triangle_uvs(mesh, triangle), f.bary), sampler)
                : plain_albedo;
        const std::size_t i = target.index(f.x, f.y);
        target.color[i] = light(t, f, albedo);
        if (ids) (*ids)[i] = t;
    });
    // END SOLUTION
}
// [draw_textured_mesh]

// The procedural images behind the committed textures (assets/textures/), written by
// `chapter-07 --write-assets DIR`. Each tiles seamlessly under Wrap::repeat and is the same
// on every run (integer hashing, no random state).

/// The checker texture: `squares` × `squares` cells of size / squares texels, the cell at
/// the bottom-left (uv near (0, 0)) light. `size` must be a positive multiple of `squares`.
Image checker_image(int size, int squares);

/// Material 1's texture, size × size: warm cream marble with brown veins (a sine bent by
/// turbulence, the sum of |gradient noise| over octaves). Throws motor::Error unless
/// 1 ≤ size ≤ 4096.
Image marble_image(int size);

/// Material 2's texture, size × size: brushed silver, streaks along u from gradient noise
/// stretched 64:1. Throws motor::Error unless 1 ≤ size ≤ 4096.
Image brushed_metal_image(int size);

}  // namespace motor
