#pragma once
// Chapter 08's renderer: the fast renderer where the tree has it (fast/, the same image bit
// for bit as render(), with every skip and on every core), else render(), the frame this
// chapter walks through. A starter copy has no fast renderer (it would show the answers), so
// its program draws with render(); this file is the one place that choice is made.

#include <cstddef>

#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"

#ifdef MOTOR_HAVE_FAST_RENDERER
#include "motor/fast_render.hpp"
#endif

namespace chapter08 {

/// A frame's wall-clock time by stage, in milliseconds.
struct FrameStages {
    double vertex_ms = 0;   ///< vertices to camera and screen
    double bin_ms = 0;      ///< triangles culled, set up and binned
    double raster_ms = 0;   ///< scan conversion and depth test
    double shade_ms = 0;    ///< shading
    double resolve_ms = 0;  ///< clearing and writing out the image
};

/// Draws frames of one scene, keeping what the next frame can reuse.
class FrameRenderer {
public:
    /// `fast`: use the fast renderer when there is one; `threads`: its threads (0 = every core);
    /// `reshadable`: keep each frame's visibility buffer so that reshade() need not rasterise
    /// (16 bytes a pixel: the window keeps it, --frames does not).
    /// The scene must outlive the renderer, and its meshes must not change.
    explicit FrameRenderer(const motor::Scene& scene, bool fast = true, int threads = 0, bool reshadable = true)
        : scene_(scene), fast_(fast && fast_available()) {
#ifdef MOTOR_HAVE_FAST_RENDERER
        options_.threads = threads;
        options_.keep_visibility = reshadable;
        if (fast_) prepared_ = motor::prepare_fast(scene);
#else
        (void)threads;
        (void)reshadable;
#endif
    }

    /// True when this tree has the fast renderer.
    static constexpr bool fast_available() {
#ifdef MOTOR_HAVE_FAST_RENDERER
        return true;
#else
        return false;
#endif
    }

    /// The scene from `camera` (0-based) into `target`.
    motor::RenderStats draw(int camera, const motor::RenderOptions& options, motor::Framebuffer& target) {
#ifdef MOTOR_HAVE_FAST_RENDERER
        if (fast_) return motor::render_fast(prepared_, camera, options, target, options_, &kept_);
#endif
        return motor::render(scene_, camera, options, target);
    }

    /// The same into the 8-bit image as it is shown or written: the fast renderer draws it
    /// directly; render() draws a float frame, which to_image() then converts.
    motor::RenderStats draw(int camera, const motor::RenderOptions& options, motor::Image& target) {
#ifdef MOTOR_HAVE_FAST_RENDERER
        if (fast_) return motor::render_fast(prepared_, camera, options, target, options_, &kept_);
#endif
        if (plain_.width != target.width || plain_.height != target.height)
            plain_ = motor::Framebuffer(target.width, target.height);
        const motor::RenderStats stats = motor::render(scene_, camera, options, plain_);
        target = plain_.to_image();
        return stats;
    }

    /// Bytes of the float framebuffer draw() into an image holds besides it (render() only).
    std::size_t float_target_bytes() const {
        return plain_.color.size() * sizeof(plain_.color[0]) + plain_.depth.size() * sizeof(plain_.depth[0]);
    }

    /// True when the last frame can be shaded again with new lights without rasterising.
    bool can_reshade() const {
#ifdef MOTOR_HAVE_FAST_RENDERER
        return fast_ && kept_.can_reshade();
#else
        return false;
#endif
    }

    /// The last frame shaded again with the scene's lights as they are now (can_reshade()
    /// must be true; `target` is the framebuffer that frame was drawn into).
    motor::RenderStats reshade(motor::Framebuffer& target) {
#ifdef MOTOR_HAVE_FAST_RENDERER
        return motor::reshade(prepared_, kept_, target, options_);
#else
        (void)target;
        throw motor::Error("", "reshade: this build has no fast renderer");
#endif
    }

    /// "fast" or "plain": what draw() uses.
    const char* name() const { return fast_ ? "fast" : "plain"; }

    /// Where the last frame's time went, from its `stats`: the fast renderer's five stages;
    /// render() has no binning and scans and shades in one loop (all of it under raster_ms).
    FrameStages stages(const motor::RenderStats& stats) const {
#ifdef MOTOR_HAVE_FAST_RENDERER
        if (fast_) {
            const motor::FastCounts& c = kept_.counts();
            return {c.vertex_ms, c.bin_ms, c.raster_ms, c.shade_ms, c.resolve_ms};
        }
#endif
        return {stats.times.vertex_ms, 0.0, stats.times.raster_ms, 0.0, stats.times.clear_ms};
    }

    /// The vector path (vector_path.hpp) the last frame's loops took: "sse2", "avx2",
    /// "avx512", or "scalar" for render().
    const char* vector_path() const {
#ifdef MOTOR_HAVE_FAST_RENDERER
        if (fast_) return motor::vector_path_name(kept_.counts().vector_path);
#endif
        return "scalar";
    }

    /// The threads the last frame used.
    int threads_used() const {
#ifdef MOTOR_HAVE_FAST_RENDERER
        if (fast_) return kept_.counts().threads;
#endif
        return 1;
    }

private:
    const motor::Scene& scene_;
    bool fast_;  ///< draw() uses the fast renderer
    motor::Framebuffer plain_;  ///< render()'s float frame when draw() fills an image
#ifdef MOTOR_HAVE_FAST_RENDERER
    motor::FastOptions options_;
    motor::FastScene prepared_;
    motor::FastFrame kept_;
#endif
};

}  // namespace chapter08
