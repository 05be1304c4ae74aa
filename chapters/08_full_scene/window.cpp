// Chapter 08's window (window.hpp): the frame of render_fast() in an SDL2 streaming texture.

#include "window.hpp"

#include "motor/error.hpp"

#ifndef MOTOR_HAVE_SDL2

namespace chapter08 {

bool window_available() { return false; }

void run_window(motor::Scene&, motor::Controls, const WindowOptions&) {
    throw motor::Error("", "--window: built without SDL2");
}

}  // namespace chapter08

#else

#include <cstdio>
#include <memory>
#include <string>

#include <SDL.h>

#include "motor/enum_names.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/overlay.hpp"
#include "motor/render.hpp"
#include "frame_renderer.hpp"

namespace chapter08 {

namespace {

static_assert(sizeof(motor::Rgb8) == 3, "an Image row is SDL_PIXELFORMAT_RGB24");

[[noreturn]] void sdl_failed(const std::string& what) {
    throw motor::Error("", "--window: " + what + ": " + SDL_GetError());
}

/// SDL_Init and SDL_Quit around the window's life.
struct SdlVideo {
    SdlVideo() {
        // Checked first: SDL would try Wayland and print its own complaint to stderr.
        if (!SDL_getenv("SDL_VIDEODRIVER") && !SDL_getenv("DISPLAY") && !SDL_getenv("WAYLAND_DISPLAY"))
            throw motor::Error("", "--window: no display to open a window on (DISPLAY is not set)");
        if (SDL_Init(SDL_INIT_VIDEO) != 0) sdl_failed("cannot open a window");
        // With no display SDL falls back to drawing off the screen, where nobody sees the
        // window and no key ever comes: say so, unless that was asked for by name.
        const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
        if ((driver == "offscreen" || driver == "dummy") && !SDL_getenv("SDL_VIDEODRIVER")) {
            SDL_Quit();
            const char* display = SDL_getenv("DISPLAY");
            throw motor::Error("", std::string("--window: cannot connect to the display") +
                                       (display ? std::string(" DISPLAY=") + display : std::string()));
        }
    }
    ~SdlVideo() { SDL_Quit(); }
    SdlVideo(const SdlVideo&) = delete;
    SdlVideo& operator=(const SdlVideo&) = delete;
};

struct WindowDeleter {
    void operator()(SDL_Window* w) const { SDL_DestroyWindow(w); }
};
struct RendererDeleter {
    void operator()(SDL_Renderer* r) const { SDL_DestroyRenderer(r); }
};
struct TextureDeleter {
    void operator()(SDL_Texture* t) const { SDL_DestroyTexture(t); }
};
using WindowPtr = std::unique_ptr<SDL_Window, WindowDeleter>;
using RendererPtr = std::unique_ptr<SDL_Renderer, RendererDeleter>;
using TexturePtr = std::unique_ptr<SDL_Texture, TextureDeleter>;

/// The character a key stands for among the controls, or 0. Q and Esc are both 'Q'.
char control_key(const SDL_Keysym& key) {
    switch (key.sym) {
        case SDLK_ESCAPE:
            return 'Q';
        case SDLK_KP_1:
            return '1';
        case SDLK_KP_2:
            return '2';
        case SDLK_KP_3:
            return '3';
        default:
            return key.sym > 0 && key.sym < 128 ? static_cast<char>(key.sym) : 0;
    }
}

/// True when two states of the controls draw the same picture (a camera key pressed for
/// the camera already looking, say).
bool same(const motor::Controls& a, const motor::Controls& b) {
    return a.view.camera == b.view.camera && a.view.turn_y == b.view.turn_y && a.view.blue_on == b.view.blue_on &&
           a.material == b.material && a.shading == b.shading && a.interpolation == b.interpolation;
}

/// How much of the picture has to be made again, least first.
enum class Work {
    none,       ///< nothing: show what the texture holds (the window was uncovered)
    overlay,    ///< the overlay's text only
    reshade,    ///< a light only: reshade() the last frame
    rasterise,  ///< geometry, shading, size: the whole frame
};

/// What the events since the last frame ask for.
struct Pending {
    Work work = Work::none;  ///< the most any event needs
    bool show = false;       ///< present the texture again
    bool resized = false;    ///< the window's size changed
    bool quit = false;       ///< Q, Esc, or the window closed
    /// Raises the work to at least `w`.
    void need(Work w) {
        if (w > work) work = w;
        show = true;
    }
};

/// The window, its texture and the frame behind them.
class Viewer {
public:
    Viewer(motor::Scene& scene, motor::Controls controls, const WindowOptions& options)
        : scene_(scene), controls_(controls), options_(options), drawer_(scene) {
        const std::string title = "Motor chapter 08: " + scene.file + " (1 2 3 R B M S T, Q quits)";
        window_.reset(SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED,
                                       scene.width, scene.height, SDL_WINDOW_RESIZABLE));
        if (!window_) sdl_failed("cannot create the window");
        renderer_.reset(SDL_CreateRenderer(window_.get(), -1, 0));
        if (!renderer_) sdl_failed("cannot create a renderer");
        fit_to_window();
        SDL_RendererInfo info{};
        SDL_GetRendererInfo(renderer_.get(), &info);
        std::printf("window: %dx%d pixels, SDL renderer %s\n", frame_.width, frame_.height,
                    info.name ? info.name : "?");
    }

    /// Shows frames until asked to quit.
    void run() {
        Pending p;
        p.need(Work::rasterise);
        while (!p.quit) {
            if (p.resized && fit_to_window()) p.need(Work::rasterise);
            if (p.work != Work::none) draw(p.work);
            if (p.show) present();
            p = Pending{};
            SDL_Event event;
            // Block until something happens, then take everything that is queued, so that a
            // burst of resize events or keys makes one frame, not one each.
            if (!SDL_WaitEvent(&event)) sdl_failed("waiting for events");
            handle(event, p);
            while (!p.quit && SDL_PollEvent(&event)) handle(event, p);
        }
    }

private:
    /// Makes the framebuffer and texture the window's size in pixels; true when that
    /// changed them.
    bool fit_to_window() {
        int w = 0, h = 0;
        if (SDL_GetRendererOutputSize(renderer_.get(), &w, &h) != 0) sdl_failed("reading the window size");
        if (w < 1 || h < 1) return false;  // minimised: keep the last frame
        if (texture_ && w == frame_.width && h == frame_.height) return false;
        scene_.width = w;
        scene_.height = h;
        frame_ = motor::Framebuffer(w, h);
        texture_.reset(SDL_CreateTexture(renderer_.get(), SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, w, h));
        if (!texture_) sdl_failed("cannot create the texture");
        return true;
    }

    /// Renders or re-shades the frame as `work` asks, draws the overlay, updates the texture.
    void draw(Work work) {
        if (work >= Work::reshade) {
            motor::apply_controls(scene_, controls_);
            // The visibility buffer still holds every triangle where it was: only a light
            // changed, and the size did not (a resize asks for rasterise).
            const bool reshade = work == Work::reshade && drawer_.can_reshade();
            const motor::RenderStats stats =
                reshade ? drawer_.reshade(frame_)
                        : drawer_.draw(controls_.view.camera, motor::render_options(scene_), frame_);
            ++frames_;
            char line[96];
            std::snprintf(line, sizeof line, "last frame %.1f ms (%s)", stats.times.total_ms,
                          reshade ? "re-shaded, not rasterised" : "rasterised");
            frame_line_ = line;
            // One line a frame: what a test (tests/gui) waits for, and what a user can follow.
            std::printf("frame %d: keys \"%s\", %dx%d, camera %d, %s, %s %.2f ms\n", frames_, keys_.c_str(),
                        frame_.width, frame_.height, controls_.view.camera + 1,
                        std::string(motor::enum_name(controls_.shading)).c_str(), reshade ? "reshade" : "render",
                        stats.times.total_ms);
            std::fflush(stdout);
        }
        motor::Image image = frame_.to_image();
        if (options_.overlay)
            motor::draw_overlay(image, motor::describe_controls(scene_, controls_, frame_line_ + status_),
                                image.width >= 800 ? 2 : 1);
        if (SDL_UpdateTexture(texture_.get(), nullptr, image.pixels.data(), image.width * 3) != 0)
            sdl_failed("updating the texture");
    }

    void present() {
        SDL_RenderClear(renderer_.get());
        SDL_RenderCopy(renderer_.get(), texture_.get(), nullptr, nullptr);
        SDL_RenderPresent(renderer_.get());
    }

    void handle(const SDL_Event& event, Pending& p) {
        if (event.type == SDL_QUIT) p.quit = true;
        if (event.type == SDL_WINDOWEVENT) {
            if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) p.resized = p.show = true;
            if (event.window.event == SDL_WINDOWEVENT_EXPOSED) p.show = true;
        }
        if (event.type != SDL_KEYDOWN) return;
        const char key = control_key(event.key.keysym);
        // Held down, only R repeats (a turning bunny); B or S repeating would flicker.
        if (key == 0 || (event.key.repeat && key != 'r')) return;
        try {
            const motor::Controls before = controls_;
            const motor::KeyEffect effect = motor::press_control(controls_, key, scene_);
            if (effect == motor::KeyEffect::quit) p.quit = true;
            if (effect == motor::KeyEffect::none || effect == motor::KeyEffect::quit) return;
            keys_ += static_cast<char>(key >= 'a' && key <= 'z' ? key - 'a' + 'A' : key);
            if (!status_.empty()) p.need(Work::overlay);  // the last key's error goes
            status_.clear();
            if (same(before, controls_)) return;  // nothing to draw again
            p.need(effect == motor::KeyEffect::relight ? Work::reshade : Work::rasterise);
        } catch (const motor::Error& e) {
            // A camera this scene lacks is a message in the window, not the end of it.
            status_ = std::string("\n") + e.what();
            p.need(Work::overlay);
        }
    }

    motor::Scene& scene_;
    motor::Controls controls_;
    WindowOptions options_;
    SdlVideo video_;
    WindowPtr window_;
    RendererPtr renderer_;
    TexturePtr texture_;
    motor::Framebuffer frame_;
    FrameRenderer drawer_;  ///< the fast renderer where there is one: it keeps the last frame for reshade()
    int frames_ = 0;
    std::string frame_line_;  ///< the last frame's time, for the overlay
    std::string keys_;    ///< the controls pressed so far, as `--keys` would spell them
    std::string status_;  ///< the last key's error, shown in the overlay
};

}  // namespace

bool window_available() { return true; }

void run_window(motor::Scene& scene, motor::Controls controls, const WindowOptions& options) {
    Viewer viewer(scene, controls, options);
    viewer.run();
}

}  // namespace chapter08

#endif
