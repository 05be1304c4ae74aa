// gl-reference: the benchmark scene (DESIGN.md, "The benchmark scene") drawn by a real OpenGL
// implementation, Mesa's llvmpipe, through EGL without a window, so Motor's images can be held
// against a conformant rasterizer.
//
//   gl-reference [--mesh FILE] [--size WxH] [--out FILE.png] [--frames N] [--min-ms MS]
//                [--threads N] [--cull on|off] [--fill-rule top-left|bottom-left] [--assets DIR]
//
// --frames N times N frames after a warm-up (at least N, and until --min-ms have passed) and
// prints `frames=N median_ms=... min_ms=... max_ms=...`: the line the scene benchmark
// (tests/bench/scene_bench.cpp) reads when it times llvmpipe as Motor's peer. --cull on
// drops back faces (GL_CULL_FACE), as Motor's fast renderer does for closed meshes.
//
// Only the OBJ reader and the PNG writer come from libmotor: the scene set-up (normalisation,
// vertex normals, matrices, lights) is written here again, in double precision where it is
// done on the CPU, so that the reference does not share a bug with the code it checks.
// The GL state used is listed in tests/gl/README.md.

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "motor/assets.hpp"
#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/obj.hpp"
#include "motor/timing.hpp"

namespace {

// ---------------------------------------------------------------------------------------------
// The scene, exactly as DESIGN.md fixes it.

constexpr double fovy_degrees = 60.0;
constexpr double near_plane = 0.1;
constexpr double far_plane = 100.0;
const glm::dvec3 camera_translation{0.0, 0.0, -2.5};  // world → camera (no rotation)

// Material 2 of the report (grey: the same coefficient in R, G and B).
constexpr float ka = 0.23125f;
constexpr float kd = 0.2775f;
constexpr float ks = 0.773911f;
constexpr float shininess = 89.6f;
const glm::vec3 ambient_light{1.0f, 1.0f, 1.0f};

struct PointLight {
    glm::dvec3 world;  ///< position in world space
    glm::vec3 colour;  ///< RGB intensity
};
const PointLight lights[2] = {{{2.0, 2.0, 2.0}, {1.0f, 1.0f, 1.0f}},    // white
                              {{-2.0, 0.0, 1.0}, {0.0f, 0.0f, 1.0f}}};  // blue

/// Interleaved vertex data (position, normal) and triangle indices, ready for GL buffers.
struct SceneMesh {
    std::vector<float> vertices;    ///< x y z nx ny nz per vertex
    std::vector<GLuint> indices;    ///< three per triangle, winding as in the file
    std::size_t vertex_count = 0;   ///< positions
    std::size_t triangle_count = 0; ///< triangles
};

/// Centres the mesh on its bounding-box centre, scales it so the farthest vertex is at distance 1,
/// and gives each vertex the normalised sum of the unnormalised cross products of its faces
/// (area weighting); a vertex whose sum is zero gets (0,0,1). OBJ normals, if any, are ignored.
SceneMesh prepare_scene_mesh(const motor::Mesh& mesh) {
    const std::size_t n = mesh.positions.size();
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const glm::vec3& p : mesh.positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
    }
    const glm::dvec3 centre = 0.5 * (lo + hi);
    double farthest = 0.0;
    for (const glm::vec3& p : mesh.positions)
        farthest = std::max(farthest, glm::length(glm::dvec3(p) - centre));
    const double scale = farthest > 0.0 ? 1.0 / farthest : 1.0;

    std::vector<glm::dvec3> position(n);
    for (std::size_t i = 0; i < n; ++i) position[i] = (glm::dvec3(mesh.positions[i]) - centre) * scale;

    std::vector<glm::dvec3> normal_sum(n, glm::dvec3(0.0));
    SceneMesh out;
    out.indices.reserve(mesh.triangles.size() * 3);
    for (const motor::Triangle& t : mesh.triangles) {
        const int a = t.corners[0].position, b = t.corners[1].position, c = t.corners[2].position;
        const glm::dvec3 cross = glm::cross(position[b] - position[a], position[c] - position[a]);
        normal_sum[a] += cross;
        normal_sum[b] += cross;
        normal_sum[c] += cross;
        out.indices.insert(out.indices.end(),
                           {static_cast<GLuint>(a), static_cast<GLuint>(b), static_cast<GLuint>(c)});
    }
    out.vertices.reserve(n * 6);
    for (std::size_t i = 0; i < n; ++i) {
        const double length = glm::length(normal_sum[i]);
        const glm::dvec3 normal = length > 0.0 ? normal_sum[i] / length : glm::dvec3(0.0, 0.0, 1.0);
        out.vertices.insert(out.vertices.end(),
                            {float(position[i].x), float(position[i].y), float(position[i].z),
                             float(normal.x), float(normal.y), float(normal.z)});
    }
    out.vertex_count = n;
    out.triangle_count = mesh.triangles.size();
    return out;
}

// ---------------------------------------------------------------------------------------------
// Shaders: per-pixel Phong in camera space.

const char* const vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;   // world space (the mesh has no model transform)
layout(location = 1) in vec3 normal;
uniform mat4 view;                       // world -> camera: a translation only
uniform mat4 projection;                 // camera -> clip
out vec3 p_camera;
out vec3 n_camera;
void main() {
    vec4 p = view * vec4(position, 1.0);
    p_camera = p.xyz;
    n_camera = mat3(view) * normal;      // no rotation or scale in view: no inverse transpose needed
    gl_Position = projection * p;
}
)";

const char* const fragment_shader = R"(#version 330 core
in vec3 p_camera;                        // interpolated perspective-correctly (GL's default)
in vec3 n_camera;
uniform vec3 light_position[2];          // camera space
uniform vec3 light_colour[2];
uniform vec3 ambient;
uniform float ka;
uniform float kd;
uniform float ks;
uniform float shininess;
out vec4 colour;
void main() {
    vec3 n = normalize(n_camera);        // renormalised per pixel
    vec3 v = normalize(-p_camera);       // towards the eye at the camera-space origin
    vec3 c = ka * ambient;
    for (int i = 0; i < 2; ++i) {
        vec3 l = normalize(light_position[i] - p_camera);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;    // a light behind the surface adds no highlight either
        vec3 r = reflect(-l, n);         // 2 (n.l) n - l
        c += kd * light_colour[i] * n_dot_l
           + ks * light_colour[i] * pow(max(dot(r, v), 0.0), shininess);
    }
    colour = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";

// ---------------------------------------------------------------------------------------------
// EGL: a surfaceless display and a desktop GL 3.3 core context, released in reverse order.

std::string egl_error_text() {
    char text[32];
    std::snprintf(text, sizeof text, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
    return text;
}

bool has_extension(const char* list, const std::string& name) {
    if (list == nullptr) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

class EglContext {
public:
    EglContext() {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!has_extension(client, "EGL_MESA_platform_surfaceless"))
            throw motor::Error("", "EGL cannot be initialised: no EGL_MESA_platform_surfaceless "
                                   "(install libegl-mesa0 and libgl1-mesa-dri)");
        const auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (get_platform_display == nullptr)
            throw motor::Error("", "EGL cannot be initialised: no eglGetPlatformDisplayEXT");
        display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, nullptr, nullptr))
            throw motor::Error("", "EGL cannot be initialised on the surfaceless platform (" +
                                       egl_error_text() + ")");
        const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
        if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
            throw motor::Error("", "EGL display has no EGL_KHR_surfaceless_context");
        if (!eglBindAPI(EGL_OPENGL_API))
            throw motor::Error("", "EGL has no desktop OpenGL API (" + egl_error_text() + ")");

        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
            const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
            EGLint found = 0;
            if (!eglChooseConfig(display_, wanted, &config, 1, &found) || found < 1)
                throw motor::Error("", "EGL has no config for desktop OpenGL");
        }
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                     EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_NONE};
        context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, attributes);
        if (context_ == EGL_NO_CONTEXT)
            throw motor::Error("", "EGL cannot create an OpenGL 3.3 core context (" +
                                       egl_error_text() + ")");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw motor::Error("", "EGL cannot make the context current (" + egl_error_text() + ")");
    }
    ~EglContext() {
        if (context_ != EGL_NO_CONTEXT) {
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(display_, context_);
        }
        if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
    }
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

// ---------------------------------------------------------------------------------------------
// GL helpers.

void check_gl(const char* what) {
    if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
        char text[64];
        std::snprintf(text, sizeof text, "GL error 0x%04x after ", e);
        throw motor::Error("", text + std::string(what));
    }
}

GLuint compile(GLenum stage, const char* source) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {};
        glGetShaderInfoLog(shader, sizeof log, nullptr, log);
        std::string line(log);
        std::replace(line.begin(), line.end(), '\n', ' ');
        throw motor::Error("", "shader does not compile: " + line);
    }
    return shader;
}

GLuint link_program() {
    const GLuint program = glCreateProgram();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_shader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_shader);
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) throw motor::Error("", "shader program does not link");
    return program;
}

/// Which pixel gets a pixel centre that lies exactly on an edge shared by two triangles.
/// llvmpipe gives it to the triangle on the +y side in normalised device coordinates, so in the
/// picture (+y up) bottom edges are inside and top edges are not. Drawing the picture upside
/// down (clip-space y negated) and reading rows as stored turns that into Motor's top-left rule
/// without changing anything else; the plain GL path reads rows bottom first and flips them.
enum class FillRule { top_left, bottom_left };

/// Sets the uniforms: matrices in single precision (as GL takes them), lights moved to camera
/// space in double first.
void set_uniforms(GLuint program, int width, int height, FillRule rule) {
    const glm::dmat4 view = glm::translate(glm::dmat4(1.0), camera_translation);
    glm::dmat4 projection = glm::perspective(glm::radians(fovy_degrees),
                                             double(width) / double(height), near_plane, far_plane);
    if (rule == FillRule::top_left)
        projection = glm::scale(glm::dmat4(1.0), glm::dvec3(1.0, -1.0, 1.0)) * projection;
    const glm::mat4 view_f(view), projection_f(projection);
    glUseProgram(program);
    glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, glm::value_ptr(view_f));
    glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE,
                       glm::value_ptr(projection_f));
    glm::vec3 positions[2], colours[2];
    for (int i = 0; i < 2; ++i) {
        positions[i] = glm::vec3(glm::dvec3(view * glm::dvec4(lights[i].world, 1.0)));
        colours[i] = lights[i].colour;
    }
    glUniform3fv(glGetUniformLocation(program, "light_position"), 2, glm::value_ptr(positions[0]));
    glUniform3fv(glGetUniformLocation(program, "light_colour"), 2, glm::value_ptr(colours[0]));
    glUniform3fv(glGetUniformLocation(program, "ambient"), 1, glm::value_ptr(ambient_light));
    glUniform1f(glGetUniformLocation(program, "ka"), ka);
    glUniform1f(glGetUniformLocation(program, "kd"), kd);
    glUniform1f(glGetUniformLocation(program, "ks"), ks);
    glUniform1f(glGetUniformLocation(program, "shininess"), shininess);
    check_gl("setting uniforms");
}

/// A single-sampled framebuffer object: RGBA8 colour, 32-bit float depth.
GLuint make_framebuffer(int width, int height) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width > max_size || height > max_size)
        throw motor::Error("", "size " + std::to_string(width) + "x" + std::to_string(height) +
                                   " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_size));
    GLuint framebuffer = 0, buffers[2] = {};
    glGenFramebuffers(1, &framebuffer);
    glGenRenderbuffers(2, buffers);
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);  // samples = 0
    glBindRenderbuffer(GL_RENDERBUFFER, buffers[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers[1]);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw motor::Error("", "the framebuffer object is not complete");
    GLint samples = -1;
    glGetIntegerv(GL_SAMPLES, &samples);
    if (samples != 0)
        throw motor::Error("", "the framebuffer is multisampled (" + std::to_string(samples) + ")");
    check_gl("making the framebuffer");
    return framebuffer;
}

/// The fixed-function state of the benchmark scene (tests/gl/README.md lists it).
void set_state(int width, int height, FillRule rule, bool cull) {
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    // Drawing upside down (FillRule::top_left) mirrors the picture, so the mesh's
    // counter-clockwise front faces arrive clockwise.
    if (cull) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
        glFrontFace(rule == FillRule::top_left ? GL_CW : GL_CCW);
    } else {
        glDisable(GL_CULL_FACE);
    }
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);       // on by default; would be allowed to perturb the 8-bit values
    glDisable(GL_MULTISAMPLE);  // no effect on a single-sampled target; said for the reader
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);  // the colour is stored linear, as Motor's PNGs are
    glDisable(GL_DEPTH_CLAMP);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    check_gl("setting state");
}

/// Uploads the mesh into a vertex array object.
void upload(const SceneMesh& mesh) {
    GLuint vao = 0, buffers[2] = {};
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(float)),
                 mesh.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(GLuint)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    const GLsizei stride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    check_gl("uploading the mesh");
}

/// One frame: clear, draw, wait until the pixels are there.
void draw_frame(const SceneMesh& mesh) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
    glFinish();
}

/// Reads the colour attachment into an image whose row 0 is the top of the picture: GL's row 0
/// is its bottom row, unless the picture was drawn upside down (FillRule::top_left).
motor::Image read_image(int width, int height, FillRule rule) {
    std::vector<unsigned char> rgba(std::size_t(width) * height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    check_gl("glReadPixels");
    motor::Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const int row = rule == FillRule::top_left ? y : height - 1 - y;
            const unsigned char* p = &rgba[(std::size_t(row) * width + x) * 4];
            image.at(x, y) = {p[0], p[1], p[2]};
        }
    return image;
}

const char* gl_string(GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "(none)";
}

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program(
        "gl-reference",
        "The benchmark scene drawn by Mesa's llvmpipe through EGL (surfaceless): the OpenGL image "
        "Motor's renderers are held against, and the peer the scene benchmark times.",
        argc, argv, [](motor::Options& options) {
        const std::string& assets = options.assets();
        const std::string& mesh_name =
            options.text("mesh", "FILE", "meshes/bunny.obj", "the OBJ to draw, found like every asset");
        const auto& [width, height] = options.size("size", {400, 400}, "the image's size");
        const std::string& out =
            options.text("out", "FILE.png", "out/gl-reference/gl_reference.png", "the picture, row 0 at the top");
        const int& frames = options.integer("frames", 0, 0, 100000,
                                            "after the picture, time N frames (clear, draw, glFinish) after 3 warm-up "
                                            "frames and print frames=N median_ms=...");
        const int& min_ms = options.integer("min-ms", 0, 0, 600000,
                                            "with --frames: keep timing frames until N milliseconds have passed");
        const int& threads =
            options.integer("threads", 0, 0, 64, "llvmpipe's threads (LP_NUM_THREADS); 0 leaves it unset: one a core");
        const bool& cull = options.on_off("cull", false, "drop back faces (GL_CULL_FACE), as Motor's fast renderer does");
        const std::string& rule_name = options.choice("fill-rule", "top-left", {"top-left", "bottom-left"},
                                                      "who owns a pixel centre on an edge shared by two triangles");
        options.parse();
        const FillRule rule = rule_name == "top-left" ? FillRule::top_left : FillRule::bottom_left;

        // llvmpipe reads these when the context is made. The software rasterizer is forced
        // (unless the caller chose otherwise) so a machine with a GPU still draws the reference.
        if (threads > 0) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
        setenv("LIBGL_ALWAYS_SOFTWARE", "1", 0);
        setenv("GALLIUM_DRIVER", "llvmpipe", 0);

        motor::Stopwatch clock;
        const std::filesystem::path mesh_path = motor::find_asset(mesh_name, assets);
        const SceneMesh mesh = prepare_scene_mesh(motor::load_obj(mesh_path));
        motor::report_stage("load + normals", clock.ms(),
                            mesh_path.string() + ": " + std::to_string(mesh.vertex_count) +
                                " vertices, " + std::to_string(mesh.triangle_count) + " triangles");

        clock.restart();
        const EglContext egl;
        const std::string renderer = gl_string(GL_RENDERER);
        std::printf("GL_RENDERER: %s\nGL_VERSION: %s\nLP_NUM_THREADS: %s\n", renderer.c_str(),
                    gl_string(GL_VERSION),
                    std::getenv("LP_NUM_THREADS") ? std::getenv("LP_NUM_THREADS")
                                                  : "(unset: one thread per core)");
        if (renderer.find("llvmpipe") == std::string::npos)
            throw motor::Error("", "GL_RENDERER is '" + renderer + "', not Mesa's llvmpipe");
        make_framebuffer(width, height);
        set_state(width, height, rule, cull);
        set_uniforms(link_program(), width, height, rule);
        upload(mesh);
        motor::report_stage("EGL + GL set-up", clock.ms(), "GL 3.3 core, FBO RGBA8 + DEPTH32F");

        clock.restart();
        draw_frame(mesh);  // the first frame also compiles the shaders to machine code
        check_gl("drawing");
        motor::report_stage("first frame", clock.ms(),
                            std::to_string(width) + "x" + std::to_string(height));

        clock.restart();
        const motor::Image image = read_image(width, height, rule);
        motor::write_png(image, out);
        motor::report_stage("read + write PNG", clock.ms(), out);

        if (frames > 0) {
            for (int i = 0; i < 3; ++i) draw_frame(mesh);  // warm-up: caches, thread pool
            std::vector<double> samples;
            samples.reserve(std::size_t(frames));
            const motor::Stopwatch total;
            while (static_cast<int>(samples.size()) < frames ||
                   (total.ms() < min_ms && samples.size() < 100000)) {
                clock.restart();
                draw_frame(mesh);
                samples.push_back(clock.ms());
            }
            check_gl("timed frames");
            const motor::Timing t = motor::summarize(samples);
            std::printf("frames=%zu median_ms=%.3f min_ms=%.3f max_ms=%.3f\n", samples.size(),
                        t.median_ms, t.min_ms, t.max_ms);
        }
    });
}
