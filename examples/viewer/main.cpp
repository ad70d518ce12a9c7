// dacvox_viewer: an interactive viewer of .vox / .dacvox scenes traced on the GPU by the
// glsl/dacvox.glsl include (see README "For engine developers").
//
//   dacvox_viewer [scene.vox|scene.dacvox] [--size WxH] [--no-vsync]
//                 [--baseline] [--frames N --camera orbit:DEG[:ELEV[:DIST]] --screenshot out.png]
// (--frames: scripted, exits after N frames; --baseline: start on SVDAG32.)
//
// Mouse drag: orbit (or look, in fly mode); wheel: zoom (or fly speed); Tab: orbit / fly;
// WASD, Q/E: fly; B: our blob / the SVDAG32 baseline; P: screenshot; R: reset view; Esc: quit.
// Drop a file on the window to open it.
#include "camera.hpp"
#include "png_write.hpp"
#include "renderer.hpp"
#include "scene.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

struct options {
    std::string path;
    int width = 960, height = 720;
    bool vsync = true;
    long frames = 0;          // > 0: scripted
    double orbit_deg = 30.0, orbit_elevation = 20.0, orbit_distance = 1.0; // --camera orbit:DEG[:ELEV[:DIST]]
    std::string screenshot;
    bool baseline = false;    // start on the SVDAG32 baseline (as after B)
};

struct app {
    options opt;
    std::unique_ptr<viewer::renderer> gpu;
    std::unique_ptr<viewer::loaded_scene> scene;
    viewer::structure which = viewer::structure::ours;
    viewer::orbit_camera orbit;
    viewer::fly_camera fly;
    bool flying = false, dragging = false;
    double last_x = 0, last_y = 0, fly_speed = 1.0;
    int shots = 0;
    std::string pending_load;
};

[[noreturn]] void usage()
{
    std::fprintf(stderr, "usage: dacvox_viewer [scene.vox|scene.dacvox] [--size WxH] [--no-vsync]\n"
                         "                     [--baseline] [--frames N] [--camera orbit:DEG[:ELEV[:DIST]]] [--screenshot out.png]\n");
    std::exit(2);
}

options parse(int argc, char **argv)
{
    options o;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) usage();
            return argv[++i];
        };
        if (a == "--size") {
            if (std::sscanf(next().c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width < 1 || o.height < 1) usage();
        } else if (a == "--no-vsync") {
            o.vsync = false;
        } else if (a == "--frames") {
            o.frames = std::strtol(next().c_str(), nullptr, 10);
        } else if (a == "--camera") {
            std::string c = next();
            if (c.rfind("orbit:", 0) != 0) usage();
            if (std::sscanf(c.c_str() + 6, "%lf:%lf:%lf", &o.orbit_deg, &o.orbit_elevation, &o.orbit_distance) < 1)
                usage();
        } else if (a == "--baseline") {
            o.baseline = true;
        } else if (a == "--screenshot") {
            o.screenshot = next();
        } else if (!a.empty() && a[0] == '-') {
            usage();
        } else {
            o.path = a;
        }
    }
    return o;
}

void load(app &a, const std::string &path)
{
    try {
        auto s = std::make_unique<viewer::loaded_scene>(viewer::load_scene(path));
        a.gpu->upload(*s);
        {
            // what our shader was compiled for, on one line (the shared stack included)
            std::string spec = a.gpu->specialization();
            for (char &c : spec)
                if (c == '\n') c = ';';
            std::fprintf(stderr, "dacvox_viewer: %s: our shader for %s\n", path.c_str(), spec.c_str());
        }
        a.scene = std::move(s);
        a.orbit = viewer::orbit_camera{};
        a.orbit.azimuth = a.opt.orbit_deg;
        a.orbit.elevation = a.opt.orbit_elevation;
        a.orbit.distance = a.opt.orbit_distance;
        a.flying = false;
        int ext = 1;
        for (int i = 0; i < 3; i++) ext = std::max(ext, a.scene->bbox_max[i] - a.scene->bbox_min[i] + 1);
        a.fly_speed = ext * 0.5; // cells per second: crosses the scene in about two seconds
    } catch (const std::exception &e) {
        std::fprintf(stderr, "dacvox_viewer: %s: %s\n", path.c_str(), e.what());
    }
}

dacvox_camera current_camera(const app &a, std::uint32_t w, std::uint32_t h)
{
    if (a.flying) return viewer::make_camera(a.fly, w, h);
    return viewer::make_camera(a.orbit, a.scene->bbox_min, a.scene->bbox_max, w, h);
}

bool screenshot(app &a, const std::string &path)
{
    std::uint32_t w = 0, h = 0;
    std::vector<std::uint8_t> px = a.gpu->read_image(&w, &h);
    std::string why;
    if (!viewer::write_png(path, px.data(), w, h, &why)) {
        std::fprintf(stderr, "dacvox_viewer: %s: %s\n", path.c_str(), why.c_str());
        return false;
    }
    std::fprintf(stderr, "dacvox_viewer: wrote %s (%ux%u)\n", path.c_str(), w, h);
    return true;
}

app &of(GLFWwindow *w) { return *static_cast<app *>(glfwGetWindowUserPointer(w)); }

void on_key(GLFWwindow *w, int key, int, int action, int)
{
    app &a = of(w);
    if (action != GLFW_PRESS) return;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, 1);
    if (key == GLFW_KEY_B)
        a.which = a.which == viewer::structure::ours ? viewer::structure::svdag32 : viewer::structure::ours;
    if (key == GLFW_KEY_P) screenshot(a, "dacvox_screenshot_" + std::to_string(a.shots++) + ".png");
    if (key == GLFW_KEY_R) {
        a.orbit = viewer::orbit_camera{};
        a.flying = false;
    }
    if (key == GLFW_KEY_TAB && a.scene) {
        int fw, fh;
        glfwGetFramebufferSize(w, &fw, &fh);
        if (!a.flying) a.fly = viewer::fly_from(current_camera(a, std::uint32_t(std::max(fw, 1)), std::uint32_t(std::max(fh, 1))));
        a.flying = !a.flying;
    }
}

void on_button(GLFWwindow *w, int button, int action, int)
{
    app &a = of(w);
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    a.dragging = action == GLFW_PRESS;
    glfwGetCursorPos(w, &a.last_x, &a.last_y);
}

void on_cursor(GLFWwindow *w, double x, double y)
{
    app &a = of(w);
    if (!a.dragging) return;
    double dx = x - a.last_x, dy = y - a.last_y; // window units: the same feel at any DPI
    a.last_x = x;
    a.last_y = y;
    if (a.flying) {
        a.fly.yaw -= dx * 0.2;
        a.fly.pitch = std::clamp(a.fly.pitch - dy * 0.2, -89.0, 89.0);
    } else {
        a.orbit.azimuth -= dx * 0.3;
        a.orbit.elevation = std::clamp(a.orbit.elevation + dy * 0.3, -89.0, 89.0);
    }
}

void on_scroll(GLFWwindow *w, double, double dy)
{
    app &a = of(w);
    double f = dy > 0 ? 1.0 / 1.15 : 1.15;
    if (a.flying) a.fly_speed /= f;
    else a.orbit.distance = std::clamp(a.orbit.distance * f, 0.05, 50.0);
}

void on_drop(GLFWwindow *w, int count, const char **paths)
{
    if (count > 0) of(w).pending_load = paths[0]; // loaded between frames, not inside the callback
}

void fly_move(app &a, GLFWwindow *w, double dt)
{
    if (!a.flying) return;
    glm::dvec3 m(0.0);
    if (glfwGetKey(w, GLFW_KEY_W) == GLFW_PRESS) m += a.fly.forward();
    if (glfwGetKey(w, GLFW_KEY_S) == GLFW_PRESS) m -= a.fly.forward();
    if (glfwGetKey(w, GLFW_KEY_D) == GLFW_PRESS) m += a.fly.right();
    if (glfwGetKey(w, GLFW_KEY_A) == GLFW_PRESS) m -= a.fly.right();
    if (glfwGetKey(w, GLFW_KEY_E) == GLFW_PRESS) m.z += 1.0;
    if (glfwGetKey(w, GLFW_KEY_Q) == GLFW_PRESS) m.z -= 1.0;
    a.fly.eye += m * (a.fly_speed * dt);
}

std::string status_line(const app &a, double frame_s, double gpu_s, std::uint32_t pixels)
{
    char t[512];
    if (!a.scene) {
        std::snprintf(t, sizeof t, "dacvox viewer - drop a .vox or .dacvox file here");
    } else {
        bool base = a.which == viewer::structure::svdag32;
        // Some drivers' timer queries do not see the dispatch (llvmpipe's: docs/PERFORMANCE.md):
        // like bench, trust the timer only when it sees at least 2% of the frame.
        bool timer = gpu_s >= 1e-6 && gpu_s >= 0.02 * frame_s;
        double s = timer ? gpu_s : frame_s;
        double mrays = s > 0 ? pixels / s * 1e-6 : 0.0;
        std::snprintf(t, sizeof t, "%s - %s | ours %zu B, SVDAG32 %zu B | %.2f ms/frame, %.1f Mrays/s (%s) | %s",
                      a.scene->name.c_str(), base ? "[SVDAG32]" : "[ours]", a.scene->blob->bytes(),
                      a.scene->svdag32.size() * 4, frame_s * 1e3, mrays, timer ? "GPU timer" : "frame time",
                      a.flying ? "fly" : "orbit");
    }
    return t;
}

} // namespace

int main(int argc, char **argv)
{
    app a;
    a.opt = parse(argc, argv);
    if (a.opt.baseline) a.which = viewer::structure::svdag32;
    if (!glfwInit()) {
        std::fprintf(stderr, "dacvox_viewer: no display (glfwInit failed)\n");
        return 77;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    GLFWwindow *win = glfwCreateWindow(a.opt.width, a.opt.height, "dacvox viewer", nullptr, nullptr);
    if (!win) {
        std::fprintf(stderr, "dacvox_viewer: no OpenGL 4.3 core context\n");
        glfwTerminate();
        return 77;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(a.opt.vsync && a.opt.frames == 0 ? 1 : 0);
    int rc = 0;
    try {
        const char *glsl = std::getenv("DACVOX_GLSL");
        a.gpu = std::make_unique<viewer::renderer>(glsl ? glsl : DACVOX_GLSL_FILE);
        glfwSetWindowUserPointer(win, &a);
        glfwSetKeyCallback(win, on_key);
        glfwSetMouseButtonCallback(win, on_button);
        glfwSetCursorPosCallback(win, on_cursor);
        glfwSetScrollCallback(win, on_scroll);
        glfwSetDropCallback(win, on_drop);
        if (!a.opt.path.empty()) load(a, a.opt.path);
        if (a.opt.frames > 0 && !a.scene) throw std::runtime_error("scripted mode needs a scene");
        double prev = glfwGetTime(), title_at = 0;
        for (long frame = 0; !glfwWindowShouldClose(win); frame++) {
            glfwPollEvents();
            if (!a.pending_load.empty()) {
                load(a, a.pending_load);
                a.pending_load.clear();
            }
            double now = glfwGetTime(), dt = now - prev;
            prev = now;
            fly_move(a, win, dt);
            // High DPI: trace at the framebuffer's pixel size, not the window's.
            int fw = 0, fh = 0;
            glfwGetFramebufferSize(win, &fw, &fh);
            double gpu_s = 0;
            if (fw > 0 && fh > 0 && a.scene) {
                gpu_s = a.gpu->draw(current_camera(a, std::uint32_t(fw), std::uint32_t(fh)), a.which);
            } else if (fw > 0 && fh > 0) {
                glViewport(0, 0, fw, fh);
                glClearColor(0.16f, 0.18f, 0.23f, 1.0f);
                glClear(GL_COLOR_BUFFER_BIT);
            }
            glfwSwapBuffers(win);
            std::string status = status_line(a, dt, gpu_s, std::uint32_t(fw) * std::uint32_t(fh));
            if (now - title_at > 0.25) {
                glfwSetWindowTitle(win, status.c_str());
                title_at = now;
            }
            if (a.opt.frames > 0 && frame + 1 >= a.opt.frames) {
                std::printf("%s\n", status.c_str()); // the title bar's last figures, for logs
                if (!a.opt.screenshot.empty() && !screenshot(a, a.opt.screenshot)) rc = 1;
                break;
            }
        }
    } catch (const std::exception &e) {
        std::fprintf(stderr, "dacvox_viewer: %s\n", e.what());
        rc = 1;
    }
    a.gpu.reset();
    glfwDestroyWindow(win);
    glfwTerminate();
    return rc;
}
