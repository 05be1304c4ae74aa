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
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <SDL.h>

#include "motor/enum_names.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/output.hpp"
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

/// The character a key stands for among the controls, or 0. Q and Esc are both 'Q'; '='
/// (where '+' is, unshifted) and the keypad's + and - are the wheel's '+' and '-'.
char control_key(const SDL_Keysym& key) {
    switch (key.sym) {
        case SDLK_ESCAPE:
            return 'Q';
        case SDLK_EQUALS:
        case SDLK_PLUS:
        case SDLK_KP_PLUS:
            return '+';
        case SDLK_KP_MINUS:
            return '-';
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
           a.orbit == b.orbit && a.material == b.material && a.shading == b.shading &&
           a.interpolation == b.interpolation;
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
    bool screenshot = false;  ///< P: write the frame once it is drawn
    /// Raises the work to at least `w`.
    void need(Work w) {
        if (w > work) work = w;
        show = true;
    }
};

/// A drag of the left button: where it went down and the orbit then. Measured from there,
/// so that the window and `--keys "(dx,dy)"` agree whatever the motion events in between.
struct Drag {
    int x0 = 0, y0 = 0;  ///< where the drag started, window coordinates
    motor::Orbit start;  ///< the orbit when it started
    int dx = 0, dy = 0;  ///< how far it has gone so far
};

/// The window, its texture and the frame behind them.
class Viewer {
public:
    Viewer(motor::Scene& scene, motor::Controls controls, const WindowOptions& options)
        : scene_(scene), controls_(controls), options_(options), drawer_(scene) {
        const std::string title =
            "Motor chapter 08: " + scene.file + " (1 2 3 R B M S T, drag orbits, wheel zooms, P screenshot, Q quits)";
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
            if (p.screenshot) save_screenshot();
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
            std::printf("frame %d: keys \"%s\", %dx%d, camera %d, %s, %s %.2f ms\n", frames_, keys_so_far().c_str(),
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
        shown_ = std::move(image);
    }

    /// P: the frame on the screen, overlay and all, to the next free screenshot_NNN.png
    /// (write_png writes a temporary file and renames it, so nobody sees half a PNG).
    void save_screenshot() {
        std::filesystem::path folder = options_.screenshots.empty() ? "." : options_.screenshots;
        if (motor::has_png_extension(folder.string())) folder = folder.parent_path();
        try {
            std::filesystem::path path;
            do {
                char name[32];
                std::snprintf(name, sizeof name, "screenshot_%03d.png", ++shots_);
                path = folder / name;
            } while (std::filesystem::exists(path));
            motor::write_png(shown_, path);
            std::printf("screenshot %d: %s\n", shots_, path.string().c_str());
            std::fflush(stdout);
            status_ = "\nsaved ";
            status_ += path.string();
        } catch (const std::exception& e) {
            std::fprintf(stderr, "chapter-08: P: %s\n", e.what());
            status_ = std::string("\nP: ") + e.what();
        }
        if (options_.overlay) {
            draw(Work::overlay);
            present();
        }
    }

    void present() {
        SDL_RenderClear(renderer_.get());
        SDL_RenderCopy(renderer_.get(), texture_.get(), nullptr, nullptr);
        SDL_RenderPresent(renderer_.get());
    }

    /// The controls pressed so far as `--keys` would spell them, the drag under way included.
    std::string keys_so_far() const {
        return drag_ && (drag_->dx != 0 || drag_->dy != 0) ? keys_ + motor::drag_keys(drag_->dx, drag_->dy) : keys_;
    }

    /// The drag reaches (x, y): the orbit is the one where it started, dragged so far.
    void drag_to(int x, int y, Pending& p) {
        drag_->dx = x - drag_->x0;
        drag_->dy = y - drag_->y0;
        const motor::Orbit before = controls_.orbit;
        controls_.orbit = motor::dragged(drag_->start, drag_->dx, drag_->dy);
        if (!(controls_.orbit == before)) p.need(Work::rasterise);
    }

    /// Writes the drag so far into the keys and starts it again from where it is, so that a
    /// key pressed while dragging (1 resets the orbit) comes after it in `--keys` too.
    void settle_drag() {
        if (!drag_) return;
        if (drag_->dx != 0 || drag_->dy != 0) keys_ += motor::drag_keys(drag_->dx, drag_->dy);
        drag_ = Drag{drag_->x0 + drag_->dx, drag_->y0 + drag_->dy, controls_.orbit, 0, 0};
    }

    void handle(const SDL_Event& event, Pending& p) {
        if (event.type == SDL_QUIT) p.quit = true;
        if (event.type == SDL_WINDOWEVENT) {
            if (event.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) p.resized = p.show = true;
            if (event.window.event == SDL_WINDOWEVENT_EXPOSED) p.show = true;
        }
        if (event.type == SDL_MOUSEBUTTONDOWN && event.button.button == SDL_BUTTON_LEFT)
            drag_ = Drag{event.button.x, event.button.y, controls_.orbit, 0, 0};
        if (event.type == SDL_MOUSEMOTION && drag_) drag_to(event.motion.x, event.motion.y, p);
        if (event.type == SDL_MOUSEBUTTONUP && event.button.button == SDL_BUTTON_LEFT && drag_) {
            drag_to(event.button.x, event.button.y, p);
            settle_drag();
            drag_.reset();
        }
        if (event.type == SDL_MOUSEWHEEL) {
            // One notch a step; the wheel pushed away from the user (y > 0) goes nearer.
            const int notches = event.wheel.direction == SDL_MOUSEWHEEL_FLIPPED ? -event.wheel.y : event.wheel.y;
            for (int i = 0; i < std::abs(notches); ++i) control(notches > 0 ? '+' : '-', p);
        }
        if (event.type != SDL_KEYDOWN) return;
        const char key = control_key(event.key.keysym);
        // Held down, only R and the zoom repeat (a turning bunny); B or S repeating would flicker.
        if (key == 0 || (event.key.repeat && key != 'r' && key != '+' && key != '-')) return;
        if (key == 'p' || key == 'P') {
            p.screenshot = true;  // once the events before it are drawn: the frame then on the screen
            return;
        }
        control(key, p);
    }

    /// One control key (or wheel notch): into the state, the keys and the work to do.
    void control(char key, Pending& p) {
        settle_drag();
        try {
            const motor::Controls before = controls_;
            const motor::KeyEffect effect = motor::press_control(controls_, key, scene_);
            if (effect == motor::KeyEffect::quit) p.quit = true;
            if (effect == motor::KeyEffect::none || effect == motor::KeyEffect::quit) return;
            keys_ += static_cast<char>(key >= 'a' && key <= 'z' ? key - 'a' + 'A' : key);
            if (drag_) drag_->start = controls_.orbit;  // the drag goes on from the key's orbit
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
    motor::Image shown_;  ///< what the texture holds: the frame with its overlay, for P
    int frames_ = 0;
    std::string frame_line_;  ///< the last frame's time, for the overlay
    std::string keys_;    ///< the controls pressed so far, as `--keys` would spell them
    std::string status_;  ///< the last key's error or screenshot, shown in the overlay
    std::optional<Drag> drag_;  ///< the left button's drag, while it is down
    int shots_ = 0;             ///< the number of the last screenshot's name
};

}  // namespace

bool window_available() { return true; }

void run_window(motor::Scene& scene, motor::Controls controls, const WindowOptions& options) {
    Viewer viewer(scene, controls, options);
    viewer.run();
}

}  // namespace chapter08

#endif
