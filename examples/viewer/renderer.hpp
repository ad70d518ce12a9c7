// The viewer's GL side: the scene buffers, two compute programs (our blob, the SVDAG32
// baseline) that trace into a texture, and the fullscreen triangle that shows it.
#ifndef DACVOX_VIEWER_RENDERER_HPP
#define DACVOX_VIEWER_RENDERER_HPP

#include "scene.hpp"

#include <epoxy/gl.h>

#include <string>
#include <vector>

namespace viewer {

enum class structure { ours = 0, svdag32 = 1 };

class renderer {
public:
    // Compiles the programs (the include read from glsl_path; ours again at each upload of a blob
    // that needs another specialisation); throws std::runtime_error with the driver's log.
    explicit renderer(const std::string &glsl_path);
    ~renderer();
    renderer(const renderer &) = delete;
    renderer &operator=(const renderer &) = delete;

    void upload(const loaded_scene &s);
    // The lines our blob's program was compiled with at the last upload (its specialisation).
    const std::string &specialization() const { return spec_; }
    // Traces one frame of the camera (its size is the target's) into the texture, then draws
    // it over the current framebuffer. Returns the GPU time of the trace in seconds (the
    // previous frame's, to avoid a stall; 0 until one is known).
    double draw(const dacvox_camera &cam, structure which);
    // The last traced image, top row first, RGBA8.
    std::vector<std::uint8_t> read_image(std::uint32_t *width, std::uint32_t *height) const;

private:
    void resize(std::uint32_t w, std::uint32_t h);
    GLuint trace_program(const char *defines) const;
    std::string include_, spec_, spec_sv_; // the GLSL include; the specialisations of trace_[0], trace_[1]
    GLuint trace_[2] = {0, 0}, display_ = 0, vao_ = 0, texture_ = 0, query_ = 0;
    GLuint scene_[2] = {0, 0}, palette_[2] = {0, 0};
    bool have_[2] = {false, false}, query_pending_ = false;
    std::uint32_t width_ = 0, height_ = 0;
    double last_seconds_ = 0.0;
};

} // namespace viewer

#endif
