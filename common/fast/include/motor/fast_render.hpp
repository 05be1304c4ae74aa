#pragma once
/// \file fast_render.hpp
/// \brief The fast renderer: the same frame as render() (render.hpp), bit for bit, drawn
/// with every skip of DESIGN.md's "Skip what the scene doesn't need" and on every core.
///
/// What it does differently, and why the image stays the same:
///   - Culls before setup: whole meshes outside the view volume (bounding sphere), back
///     faces of closed meshes, triangles whose bounding box holds no pixel centre. The last
///     two produce no pixel in render() either (the box test is exact in the fixed-point
///     grid of the scan converter); back faces of a closed mesh seen from outside are never
///     the nearest surface (but see cull_back_faces for the one way they could be).
///   - Shades each visible pixel once: a visibility buffer (per pixel, the drawn triangle and
///     its weights there, stepped exactly as the scan converter steps them) is filled first,
///     then the pixels are shaded from it.
///   - Specialises the shading loop at compile time on the shading mode, the specular model,
///     texture or not and the light count, and vectorises it; powf(), whose vector versions
///     round differently, is called only where its term can change the sum (elsewhere the
///     term is provably below half an ulp of the colour, so adding it changes nothing).
///   - Cuts the image into square tiles whose buffers stay in a core's L2 cache, bins the
///     triangles to tiles, and draws the tiles on all cores as threads come free (OpenMP);
///     each pixel sees its triangles in mesh order, so the image does not depend on the
///     thread count or the tile size.
///   - Writes each finished tile once, at the output's final precision: an 8-bit image,
///     quantised by to_8bit() (a Framebuffer's floats only where a caller asks for them).
/// Everything else is the course's own functions, called, not copied: the model matrix, the
/// normal matrix, glm's products, to_screen() (the divide, the viewport, the depth key),
/// safe_normalize(), clipping, the planes of screen_plane(), face_normal() and
/// face_centroid(), light_point() and the terms of illumination() (shading.hpp), which the
/// vector loops call inline, and scan_triangle()'s depth and weight planes (depth_plane(),
/// weight_planes(), ScreenPlane::at(); the divide of fragment_weights() is written out in the
/// shading loops, where a call changed GCC's inlining). Where the fixed-point path needs
/// an integer form of a course rule, raster.hpp states it and why the two are equal:
/// snapping, grid_round(); first centres, grid_first_centre() (and its 32-bit form for the
/// cull pass); the edge functions with the top-left rule, grid_edge(), edge_function() and
/// fill_rule_value(), the integer form of walk_edge()'s rule (tests GridRules.*). The
/// file is compiled with -ffp-contract=off, as the plain path (ISO C++, no extensions) is,
/// so that no multiply-add is fused in one and not in the other.
/// Options render() has that this renderer does not take (incremental edge stepping, no
/// snapping) are drawn by render() itself. Triangles the fixed-point path cannot take (cut
/// by the near or far plane, or with a corner at |x·2^bits| ≥ 2^23 on the sub-pixel grid:
/// far off the screen, or many sub-pixel bits on a large image) go through the plain path's
/// own clipping and edge buffer, then the same depth test and shading.

#include <algorithm>
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "motor/fast_math.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/vector_path.hpp"

namespace motor {

/// Which of the fast renderer's skips are on, and how many threads it uses. Every
/// combination draws the same image, except where cull_back_faces says otherwise.
struct FastOptions {
    int threads = 0;  ///< threads to use; 0 = as many as OpenMP offers (all cores)
    /// Drop the back faces of closed meshes (every edge shared by exactly two triangles in
    /// opposite directions) whose every vertex is inside the near and far planes. The eye is
    /// then outside the solid, so the nearest surface at every pixel is a front face. The one
    /// way this could differ from render(): a front face so nearly edge-on that sub-pixel
    /// snapping turns it clockwise, yet covers a pixel centre no other face is nearer at.
    /// Not seen on any scene of the tests or the benchmark (3.7k, 69k and 1.1M bunnies; the
    /// report's three cameras): their images are render()'s bit for bit with it on.
    bool cull_back_faces = true;
    bool cull_frustum = true;       ///< drop whole meshes whose bounding sphere is outside the view
    bool cull_small = true;         ///< drop triangles whose bounding box holds no pixel centre
    bool visibility_buffer = true;  ///< shade each visible pixel once; false: every fragment that passes the depth test
    bool specialise = true;         ///< compile-time specialised, vectorised shading; false: phong_model() per pixel
    int tile_size = 0;              ///< the side of a square tile, in pixels; 0 = the measured best (128, or 64 on small images)
    /// Keep the frame's visibility buffer and weights (16 bytes a pixel) after it is drawn,
    /// for reshade() to shade from and for object_at() and triangle_at(). Off, the frame
    /// keeps only its tiles' buffers, and reshade() draws the whole frame again (so a timed
    /// reshade, the scene benchmark's reshade row, must draw its frame with this on).
    bool keep_visibility = false;
    /// The vector instructions of its loops (vector_path.hpp): best = the widest the CPU has,
    /// unless MOTOR_VECTOR_PATH says otherwise. Every path draws the same image.
    VectorPath vector_path = VectorPath::best;
    /// The square roots and powers of the illumination model. Anything but exact draws a
    /// different image from render()'s: illumination() (shading.hpp) with FastPowMath or
    /// FastMath (fast_math.hpp), everywhere the model is evaluated. Phong shading with
    /// fast_pow keeps the vector loop (its normalisations are exact) but adds every
    /// highlight with approx_pow(), none left out; with fast it is illumination<FastMath>()
    /// per pixel, the interpolated normal also renormalised by FastMath.
    MathMode math = MathMode::exact;
};

/// One mesh of a scene laid out for the fast loops (structure of arrays), with what the
/// skips need to know about it: whether it is closed, which way it faces, its bounds.
/// Positions and normals are renumbered in the order the triangles first use them, so that
/// neighbouring triangles read neighbouring vertices (the triangles keep their order: it
/// decides which of two equally near fragments wins).
struct FastMesh {
    ///@{
    /// \brief Object-space positions, one array a coordinate.
    std::vector<float> x, y, z;
    ///@}
    ///@{
    /// \brief Object-space normals, one array a coordinate.
    std::vector<float> nx, ny, nz;
    ///@}
    std::vector<std::array<int, 3>> positions;  ///< per triangle: its corners' positions (renumbered)
    std::vector<std::array<int, 3>> normals;    ///< per triangle: its corners' normals (renumbered), −1 for none
    std::vector<int> position_index;            ///< Mesh::positions index → renumbered index
    std::vector<int> normal_index;              ///< Mesh::normals index → renumbered index
    bool closed = false;        ///< every edge shared by two triangles in opposite directions
    int outward = 0;            ///< +1 when counter-clockwise faces point out (positive volume), −1 inward, 0 unknown
    glm::vec3 centre{0.0f};     ///< bounding sphere: centre, object space
    float radius = 0.0f;        ///< bounding sphere: radius, object space
    bool any_textured = false;  ///< some triangle carries uvs
};

/// A scene prepared for render_fast(): one FastMesh per object. It refers to the Scene it
/// was made from, which must outlive it and whose meshes must not change; cameras, lights,
/// materials and object placements may change between frames (they are read every frame).
struct FastScene {
    const Scene* scene = nullptr;  ///< the scene this was prepared from
    std::vector<FastMesh> meshes;  ///< per object of the scene, in order
};

/// What the skips did in one frame, beyond RenderStats.
struct FastCounts {
    long long culled_frustum = 0;  ///< triangles of meshes outside the view volume
    long long culled_back = 0;     ///< back faces of closed meshes dropped (cull_back_faces)
    long long culled_small = 0;    ///< triangles whose bounding box holds no pixel centre
    long long slow_path = 0;       ///< triangles clipped or too large for the fixed-point path
    long long powf_calls = 0;      ///< pixels whose highlight needed powf()
    double triangle_ms = 0;        ///< of RenderStats' raster_ms: culling, setting up and binning triangles
    double band_ms = 0;            ///< of RenderStats' raster_ms: scanning, shading and writing out the tiles
    /// Where the frame's wall-clock time went, stage by stage (they add up to about
    /// RenderStats' total_ms). The stages that run side by side on the threads (raster,
    /// shade, resolve) share the wall time of their pass in proportion to the time the
    /// threads spent in each.
    double vertex_ms = 0;   ///< vertices and normals to camera and screen, whole meshes culled, lighting set up
    double bin_ms = 0;      ///< triangles culled, set up and binned (one pass)
    double raster_ms = 0;   ///< scan conversion: depth test and visibility
    double shade_ms = 0;    ///< shading the visible pixels
    double resolve_ms = 0;  ///< clearing and writing out the output image (colour, background, depth)
    int threads = 1;               ///< threads used
    int tiles = 1;                 ///< square tiles
    int tile_size = 0;             ///< their side, in pixels
    VectorPath vector_path = VectorPath::sse2;  ///< the vector path its loops took
    bool fell_back = false;        ///< the options were drawn by render() instead
};

/// What a FastFrame keeps between frames (defined in fast_render.cpp).
struct FastFrameData;

/// What one frame leaves behind: the visibility buffer and the frame's triangles, for
/// reshade(), and the memory every frame reuses. Pass the same FastFrame to every frame.
class FastFrame {
public:
    /// An empty frame: nothing to reshade until render_fast() draws into it.
    FastFrame();
    /// Frees the buffers.
    ~FastFrame();
    /// Takes over another frame's buffers; the moved-from frame may then only be assigned
    /// to or destroyed.
    FastFrame(FastFrame&&) noexcept;
    /// Takes over another frame's buffers, freeing its own; the moved-from frame may then
    /// only be assigned to or destroyed.
    FastFrame& operator=(FastFrame&&) noexcept;
    FastFrame(const FastFrame&) = delete;
    FastFrame& operator=(const FastFrame&) = delete;

    /// True when the last frame kept a visibility buffer (FastOptions::keep_visibility) that
    /// reshade() can shade from without rasterising.
    bool can_reshade() const;
    /// The object (index into Scene::objects) seen at pixel (x, y) of the last frame, or −1
    /// (also when the frame kept no visibility buffer).
    int object_at(int x, int y) const;
    /// The triangle (index into its mesh's triangles) seen at pixel (x, y), or −1.
    int triangle_at(int x, int y) const;
    /// What the skips did in the last frame.
    const FastCounts& counts() const;

    /// The implementation's state (defined in fast_render.cpp).
    FastFrameData& data();
    /// The same, read-only.
    const FastFrameData& data() const;

private:
    std::unique_ptr<FastFrameData> data_;
};

/// Lays a scene out for render_fast(): structure-of-arrays positions and normals, and for
/// each mesh whether it is closed (so its back faces may be culled) and its bounding sphere.
FastScene prepare_fast(const Scene& scene);

/// True when every edge of the mesh (between distinct position indices) is used by exactly
/// two triangles, once in each direction: a closed, consistently oriented surface.
bool is_closed(const Mesh& mesh);

/// A device-space vertex on the sub-pixel grid of `bits` bits: x·2^bits and y·2^bits, which
/// snapping (raster.hpp's snap(), in integers grid_round()) makes integers.
struct GridPoint {
    std::int32_t x = 0;  ///< device x · 2^bits
    std::int32_t y = 0;  ///< device y · 2^bits
};

/// The cull_small test, as the fast loop runs it: true when the bounding box of a triangle
/// on the grid holds a pixel centre of the width × height device, i.e. rows
/// ceil(y_min − ½) … ceil(y_max − ½) − 1 and columns ceil(x_min − ½) … ceil(x_max − ½) − 1
/// (the rows and columns the scan converter can fill) overlap the device. When it is false
/// the triangle covers no pixel centre. `bits` is 0 … max_subpixel_bits.
inline bool box_holds_pixel_centre(const std::array<GridPoint, 3>& p, int bits, int width, int height) {
    const std::int32_t x_min = std::min({p[0].x, p[1].x, p[2].x}), x_max = std::max({p[0].x, p[1].x, p[2].x});
    const std::int32_t y_min = std::min({p[0].y, p[1].y, p[2].y}), y_max = std::max({p[0].y, p[1].y, p[2].y});
    return grid_first_centre(x_min, bits, 0, width) < grid_first_centre(x_max, bits, 0, width) &&
           grid_first_centre(y_min, bits, 0, height) < grid_first_centre(y_max, bits, 0, height);
}

/// Draws `scene` as render() does, into the 8-bit image `target` (its size is the frame's):
/// each pixel is to_8bit() of render()'s float colour, bit for bit, as Framebuffer::to_image()
/// would write it, and no float colour or full-frame depth is ever held. What a program
/// shows or writes. `frame` keeps the memory for the next frame, and with
/// FastOptions::keep_visibility the visibility buffer for reshade() (a temporary one when
/// null). Throws motor::Error as render(), and for a target with no pixels.
RenderStats render_fast(const FastScene& scene, int camera, const RenderOptions& options, Image& target,
                        const FastOptions& fast = {}, FastFrame* frame = nullptr);

/// The same into a Framebuffer (float colours and depth keys, cleared to the background and
/// to "nothing drawn" first): for the measuring tools and the tests of bit identity, which
/// compare render()'s every float. (The scene benchmark's plain_diff column calls this form;
/// its timed rows should call the Image form, which is what a frame costs.)
RenderStats render_fast(const FastScene& scene, int camera, const RenderOptions& options,
                        Framebuffer& target, const FastOptions& fast = {}, FastFrame* frame = nullptr);

/// The same for a scene not prepared beforehand: prepare_fast() on every call (for a
/// closed mesh that means checking every edge), then render_fast().
RenderStats render_fast(const Scene& scene, int camera, const RenderOptions& options,
                        Framebuffer& target, const FastOptions& fast = {});

/// Shades the last frame of `frame` again with the scene's lights as they are now (say,
/// the blue light toggled), without rasterising when the frame kept its visibility buffer
/// (FastOptions::keep_visibility): only colours are rewritten (and the frame's lighting
/// caches), so `target` must be the framebuffer that frame was drawn into. A frame that kept
/// none is drawn again whole, with its camera and options. Equals a full render_fast() of
/// the same camera and options. Throws motor::Error when no fast frame was drawn (none yet,
/// or drawn by the render() fallback) or `target` is not that frame's size.
RenderStats reshade(const FastScene& scene, FastFrame& frame, Framebuffer& target,
                    const FastOptions& fast = {});

/// The same into the 8-bit image the frame was drawn into.
RenderStats reshade(const FastScene& scene, FastFrame& frame, Image& target, const FastOptions& fast = {});

}  // namespace motor
