#include "renderer.hpp"

#include "baseline_bridge.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace viewer {

// Rays from dacvox_camera_frame's floats and shading as dacvox_render_rect (default options,
// no shadows), so a screenshot matches `dacvox render` of the same view.
// 8 x 4 pixels per work group, one NVIDIA warp: as dacvox render --gpu, the fastest shape there
// for our blob (docs/PERFORMANCE.md).
static const char *const TRACE_HEAD = R"(#version 430
layout(local_size_x = 8, local_size_y = 4) in;
layout(std430, binding = 0) readonly buffer Scene { uint words[]; } scene;
layout(std430, binding = 1) readonly buffer Palette { uint palette[]; };
layout(rgba8, binding = 0) writeonly uniform image2D target;
uniform vec3 origin, dir00, du, dv, light;
uniform uint background;
uniform float ambient;
#define DACVOX_BUFFER scene.words
)";

static const char *const TRACE_MAIN = R"(
uint shade(uint rgb, uint shift, float k) {
    precise float v = float((rgb >> shift) & 255u) * k + 0.5;
    return uint(clamp(v, 0.0, 255.0));
}
void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (any(greaterThanEqual(p, imageSize(target)))) return;
    precise vec3 dir = (dir00 + float(p.x) * du) + float(p.y) * dv;
    dacvox_hit h = dacvox_first_hit(origin, dir, uintBitsToFloat(0x7F800000u));
    uint c = background;
    precise float k = 1.0;
    if (h.hit != 0u) {
        if (h.normal != ivec3(0)) k = ambient + (1.0 - ambient) * max(0.0, dot(vec3(h.normal), light));
        c = palette[h.color & 255u];
    }
    uvec3 rgb = h.hit != 0u ? uvec3(shade(c, 0u, k), shade(c, 8u, k), shade(c, 16u, k))
                            : uvec3(c & 255u, (c >> 8) & 255u, (c >> 16) & 255u);
    imageStore(target, p, vec4(vec3(rgb) / 255.0, 1.0)); // rgba8 stores round(v * 255): exact
}
)";

// Row 0 of the texture is the image's top row; the window's row 0 is its bottom.
static const char *const DISPLAY_VS = R"(#version 430
out vec2 uv;
void main() {
    vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    uv = vec2(p.x, 1.0 - p.y);
    gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
static const char *const DISPLAY_FS = R"(#version 430
in vec2 uv;
out vec4 color;
uniform sampler2D image;
void main() { color = texture(image, uv); }
)";

static std::string read_text(const std::string &path)
{
    std::ifstream f(path, std::ios::binary);
    if (!f) throw std::runtime_error("cannot read the GLSL include " + path);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

static GLuint compile(GLenum kind, std::initializer_list<const char *> parts)
{
    std::vector<const char *> src(parts);
    GLuint sh = glCreateShader(kind);
    glShaderSource(sh, GLsizei(src.size()), src.data(), nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(sh, sizeof log, nullptr, log);
        throw std::runtime_error(std::string("shader: ") + log);
    }
    return sh;
}

static GLuint link(std::initializer_list<GLuint> shaders)
{
    GLuint p = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(p, s);
    glLinkProgram(p);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("shader program does not link");
    return p;
}

// A trace program with these defines before the include, its constant uniforms set.
GLuint renderer::trace_program(const char *defines) const
{
    GLuint p = link({compile(GL_COMPUTE_SHADER, {TRACE_HEAD, defines, include_.c_str(), TRACE_MAIN})});
    dacvox_render_options o;
    dacvox_render_options_defaults(&o);
    float len = std::sqrt(o.light_dir[0] * o.light_dir[0] + o.light_dir[1] * o.light_dir[1] + o.light_dir[2] * o.light_dir[2]);
    float light[3] = {o.light_dir[0] / len, o.light_dir[1] / len, o.light_dir[2] / len};
    glProgramUniform3fv(p, glGetUniformLocation(p, "light"), 1, light);
    glProgramUniform1f(p, glGetUniformLocation(p, "ambient"), o.ambient);
    glProgramUniform1ui(p, glGetUniformLocation(p, "background"),
                        GLuint(o.background.r) | GLuint(o.background.g) << 8 | GLuint(o.background.b) << 16);
    return p;
}

renderer::renderer(const std::string &glsl_path) : include_(read_text(glsl_path))
{
    // Ours is compiled at upload, specialised for the blob; this generic one stands until then.
    trace_[0] = trace_program("");
    trace_[1] = trace_program("#define DACVOX_SVDAG32 1\n");
    display_ = link({compile(GL_VERTEX_SHADER, {DISPLAY_VS}), compile(GL_FRAGMENT_SHADER, {DISPLAY_FS})});
    glGenVertexArrays(1, &vao_);
    glGenQueries(1, &query_);
    glGenBuffers(2, scene_);
    glGenBuffers(2, palette_);
}

renderer::~renderer()
{
    glDeleteProgram(trace_[0]);
    glDeleteProgram(trace_[1]);
    glDeleteProgram(display_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteQueries(1, &query_);
    glDeleteBuffers(2, scene_);
    glDeleteBuffers(2, palette_);
    glDeleteTextures(1, &texture_);
}

void renderer::upload(const loaded_scene &s)
{
    // Our program leaves out what this blob does not use (glsl/README.md, "Specialising").
    std::string spec = s.blob->glsl_defines();
    if (spec != spec_) {
        GLuint p = trace_program(spec.c_str());
        glDeleteProgram(trace_[0]);
        trace_[0] = p;
        spec_ = spec;
    }
    // The blob goes into the buffer exactly as it is in the file.
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, scene_[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(s.blob->bytes()), s.blob->data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, palette_[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof s.palette, s.palette.data(), GL_STATIC_DRAW);
    have_[0] = true;
    have_[1] = !s.svdag32.empty();
    if (have_[1]) {
        // like for like: the baseline's stack sized for its scene too
        std::string sv = "#define DACVOX_SVDAG32 1\n#define DACVOX_INNER_LEVELS " +
                         std::to_string(viewer_svdag32_inner_levels(s.svdag32.data())) + "\n";
        if (sv != spec_sv_) {
            GLuint p = trace_program(sv.c_str());
            glDeleteProgram(trace_[1]);
            trace_[1] = p;
            spec_sv_ = sv;
        }
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, scene_[1]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(s.svdag32.size() * 4), s.svdag32.data(), GL_STATIC_DRAW);
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, palette_[1]);
        glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof s.grey_palette, s.grey_palette.data(), GL_STATIC_DRAW);
    }
}

void renderer::resize(std::uint32_t w, std::uint32_t h)
{
    if (w == width_ && h == height_ && texture_) return;
    glDeleteTextures(1, &texture_);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, GLsizei(w), GLsizei(h));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    width_ = w;
    height_ = h;
}

double renderer::draw(const dacvox_camera &cam, structure which)
{
    int k = which == structure::svdag32 && have_[1] ? 1 : 0;
    resize(cam.width, cam.height);
    if (query_pending_) {
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &ns);
        last_seconds_ = double(ns) * 1e-9;
        query_pending_ = false;
    }
    if (have_[0]) {
        dacvox_ray_frame f = dacvox::ray_frame(cam);
        GLuint p = trace_[k];
        glUseProgram(p);
        glUniform3fv(glGetUniformLocation(p, "origin"), 1, f.origin);
        glUniform3fv(glGetUniformLocation(p, "dir00"), 1, f.dir00);
        glUniform3fv(glGetUniformLocation(p, "du"), 1, f.du);
        glUniform3fv(glGetUniformLocation(p, "dv"), 1, f.dv);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, scene_[k]);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, palette_[k]);
        glBindImageTexture(0, texture_, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
        glBeginQuery(GL_TIME_ELAPSED, query_);
        glDispatchCompute((width_ + 7) / 8, (height_ + 3) / 4, 1);
        glEndQuery(GL_TIME_ELAPSED);
        query_pending_ = true;
        glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
    }
    glViewport(0, 0, GLsizei(width_), GLsizei(height_));
    glClearColor(0.16f, 0.18f, 0.23f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (have_[0]) {
        glUseProgram(display_);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture_);
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    return last_seconds_;
}

std::vector<std::uint8_t> renderer::read_image(std::uint32_t *width, std::uint32_t *height) const
{
    std::vector<std::uint8_t> px(std::size_t(width_) * height_ * 4);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
    *width = width_;
    *height = height_;
    return px;
}

} // namespace viewer
