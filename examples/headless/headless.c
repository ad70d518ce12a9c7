/*
 * dacvox_headless: the smallest complete GPU integration of a .dacvox blob.
 *
 *     dacvox_headless scene.dacvox out.png [WIDTH HEIGHT [AZIMUTH_DEG]]
 *
 * 1. read and validate the blob (dacvox_blob_read_file);
 * 2. make a GL 4.3 context without a window (EGL surfaceless, else OSMesa);
 * 3. upload the blob as it is into one shader storage buffer;
 * 4. compile a compute shader = our head + glsl/dacvox.glsl + our main;
 * 5. dispatch one invocation per pixel and read the image back; write a PNG.
 * The view is `dacvox render --orbit AZIMUTH`'s (elevation 20) and the shading dacvox_render_rect's
 * (default options), so the PNG matches `dacvox render` of the same size.
 */
#include <dacvox/dacvox.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <GL/osmesa.h>
#include <png.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- the GL entry points we use, loaded by name (no loader library needed) ---- */
#define GL_FUNCTIONS(X)                                                                                         \
    X(PFNGLGETSTRINGPROC, GetString) X(PFNGLCREATESHADERPROC, CreateShader)                                   \
    X(PFNGLSHADERSOURCEPROC, ShaderSource) X(PFNGLCOMPILESHADERPROC, CompileShader)                           \
    X(PFNGLGETSHADERIVPROC, GetShaderiv) X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                       \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram) X(PFNGLATTACHSHADERPROC, AttachShader)                           \
    X(PFNGLLINKPROGRAMPROC, LinkProgram) X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                               \
    X(PFNGLUSEPROGRAMPROC, UseProgram) X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                     \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv) X(PFNGLUNIFORM1UIPROC, Uniform1ui) X(PFNGLUNIFORM1FPROC, Uniform1f)    \
    X(PFNGLGENBUFFERSPROC, GenBuffers) X(PFNGLBINDBUFFERPROC, BindBuffer) X(PFNGLBUFFERDATAPROC, BufferData)  \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase) X(PFNGLDISPATCHCOMPUTEPROC, DispatchCompute)                   \
    X(PFNGLMEMORYBARRIERPROC, MemoryBarrier) X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)

#define DECLARE(type, name) type name;
static struct {
    GL_FUNCTIONS(DECLARE)
} gl; /* a struct: GL/osmesa.h declares some gl* functions itself */

typedef void (*gl_proc)(void);
typedef gl_proc (*proc_loader)(const char *name);

static int load_gl(proc_loader load)
{
#define LOAD(type, name) if (!(gl.name = (type)load("gl" #name))) return 0;
    GL_FUNCTIONS(LOAD)
    return 1;
}

static gl_proc egl_loader(const char *name) { return (gl_proc)eglGetProcAddress(name); }
static gl_proc osmesa_loader(const char *name) { return (gl_proc)OSMesaGetProcAddress(name); }

/* ---- a context without a window ---- */
static int context_egl_surfaceless(void)
{
    static const EGLint version[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    EGLDisplay dpy;
    EGLContext ctx;
    if (!get_display) return 0;
    dpy = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, NULL, NULL) || !eglBindAPI(EGL_OPENGL_API)) return 0;
    /* EGL_KHR_no_config_context (Mesa has it): no config, and no surface to draw to. */
    ctx = eglCreateContext(dpy, (EGLConfig)0, EGL_NO_CONTEXT, version);
    return ctx != EGL_NO_CONTEXT && eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx) && load_gl(egl_loader);
}

static int context_osmesa(void)
{
    static const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                                  OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    static unsigned char pixel[4]; /* OSMesa wants a colour buffer; compute never touches it */
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    return ctx && OSMesaMakeCurrent(ctx, pixel, GL_UNSIGNED_BYTE, 1, 1) && load_gl(osmesa_loader);
}

/* ---- the compute shader: rays from the camera frame, shading as dacvox_render_rect ---- */
/* 8 x 4 pixels per work group, one NVIDIA warp: the fastest shape for our blob measured there
 * (docs/PERFORMANCE.md) */
static const char *const SHADER_HEAD =
    "#version 430\n"
    "layout(local_size_x = 8, local_size_y = 4) in;\n"
    "layout(std430, binding = 0) readonly buffer Scene { uint words[]; } scene;\n"
    "layout(std430, binding = 1) writeonly buffer Image { uint pixels[]; };\n"
    "layout(std430, binding = 2) readonly buffer Palette { uint palette[]; };\n"
    "uniform vec3 origin, dir00, du, dv, light;\n"
    "uniform uint width, height, background;\n"
    "uniform float ambient;\n"
    "#define DACVOX_BUFFER scene.words\n";

static const char *const SHADER_MAIN =
    "uint shade(uint rgb, uint shift, float k) {\n"
    "    precise float v = float((rgb >> shift) & 255u) * k + 0.5;\n" /* round as the CPU does */
    "    return uint(clamp(v, 0.0, 255.0)) << shift;\n"
    "}\n"
    "void main() {\n"
    "    uvec2 p = gl_GlobalInvocationID.xy;\n"
    "    if (p.x >= width || p.y >= height) return;\n"
    "    precise vec3 dir = (dir00 + float(p.x) * du) + float(p.y) * dv;\n" /* dacvox_camera_ray */
    "    dacvox_hit h = dacvox_first_hit(origin, dir, uintBitsToFloat(0x7F800000u));\n"
    "    uint rgb = background;\n"
    "    if (h.hit != 0u) {\n"
    "        precise float k = 1.0;\n" /* a ray starting inside a cell has no normal: full light */
    "        if (h.normal != ivec3(0))\n"
    "            k = ambient + (1.0 - ambient) * max(0.0, dot(vec3(h.normal), light));\n"
    "        uint c = palette[h.color & 255u];\n"
    "        rgb = shade(c, 0u, k) | shade(c, 8u, k) | shade(c, 16u, k);\n"
    "    }\n"
    "    pixels[p.y * width + p.x] = rgb | 0xFF000000u;\n"
    "}\n";

static char *read_text(const char *path)
{
    FILE *f = fopen(path, "rb");
    char *text = NULL;
    long n;
    if (!f) return NULL;
    if (fseek(f, 0, SEEK_END) == 0 && (n = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0 &&
        (text = (char *)malloc((size_t)n + 1)) != NULL) {
        if (fread(text, 1, (size_t)n, f) == (size_t)n) {
            text[n] = '\0';
        } else {
            free(text);
            text = NULL;
        }
    }
    fclose(f);
    return text;
}

/* defines: dacvox_blob_glsl_defines' lines, which specialise the include for this blob. */
static GLuint compile_program(const char *defines, const char *include_text)
{
    const char *sources[4];
    GLuint shader = gl.CreateShader(GL_COMPUTE_SHADER), program;
    GLint ok = 0;
    char log[2048];
    sources[0] = SHADER_HEAD;
    sources[1] = defines;
    sources[2] = include_text;
    sources[3] = SHADER_MAIN;
    gl.ShaderSource(shader, 4, sources, NULL);
    gl.CompileShader(shader);
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        gl.GetShaderInfoLog(shader, (GLsizei)sizeof log, NULL, log);
        fprintf(stderr, "dacvox_headless: shader: %s\n", log);
        return 0;
    }
    program = gl.CreateProgram();
    gl.AttachShader(program, shader);
    gl.LinkProgram(program);
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    return ok ? program : 0;
}

static GLuint upload(GLuint binding, const void *data, size_t bytes, GLenum usage)
{
    GLuint buffer;
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    gl.BufferData(GL_SHADER_STORAGE_BUFFER, (GLsizeiptr)bytes, data, usage);
    gl.BindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer);
    return buffer;
}

static int fail(const char *what, const dacvox_error *e)
{
    fprintf(stderr, "dacvox_headless: %s: %s\n", what, e ? e->message : "failed");
    return 1;
}

int main(int argc, char **argv)
{
    uint32_t *words = NULL, *pixels;
    size_t num_words;
    dacvox_error err;
    dacvox_blob_stats stats;
    dacvox_traversal traversal;
    dacvox_tracer tracer;
    dacvox_camera cam;
    dacvox_ray_frame frame;
    dacvox_render_options shading;
    uint32_t palette[256], i;
    float light[3], len;
    const char *glsl_path = getenv("DACVOX_GLSL") ? getenv("DACVOX_GLSL") : DACVOX_GLSL_FILE;
    char *include_text;
    char defines[DACVOX_GLSL_DEFINES_SIZE];
    GLuint program, image;
    png_image png;

    if (argc != 3 && argc != 5 && argc != 6) {
        fprintf(stderr, "usage: dacvox_headless scene.dacvox out.png [WIDTH HEIGHT [AZIMUTH_DEG]]\n");
        return 2;
    }
    memset(&cam, 0, sizeof cam);
    cam.width = argc >= 5 ? (uint32_t)strtoul(argv[3], NULL, 10) : 256u;
    cam.height = argc >= 5 ? (uint32_t)strtoul(argv[4], NULL, 10) : 192u;
    cam.fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;

    /* 1. The blob, validated: the shader may then trust every word of it. */
    if (dacvox_blob_read_file(argv[1], NULL, &words, &num_words, &err) != DACVOX_OK) return fail(argv[1], &err);
    if (dacvox_blob_get_stats(words, num_words, &stats, &err) != DACVOX_OK ||
        dacvox_camera_orbit(&cam, stats.bbox_min, stats.bbox_max, argc == 6 ? atof(argv[5]) : 30.0, 20.0, 1.0,
                            &err) != DACVOX_OK ||
        dacvox_camera_frame(&cam, &frame, &err) != DACVOX_OK || dacvox_traversal_init(&traversal, words, num_words, &err) != DACVOX_OK)
        return fail("camera", &err);
    /* The shader leaves out what this blob does not use (glsl/README.md, "Specialising"). */
    if (dacvox_blob_glsl_defines(words, num_words, defines, sizeof defines, &err) != DACVOX_OK) return fail("defines", &err);
    /* The colours dacvox_render uses (grey for a geometry-only blob), packed r | g << 8 | b << 16. */
    dacvox_tracer_blob(&tracer, &traversal);
    for (i = 0; i < 256; i++)
        palette[i] = (uint32_t)tracer.palette[i].r | (uint32_t)tracer.palette[i].g << 8 |
                     (uint32_t)tracer.palette[i].b << 16;
    dacvox_render_options_defaults(&shading);
    len = sqrtf(shading.light_dir[0] * shading.light_dir[0] + shading.light_dir[1] * shading.light_dir[1] +
                shading.light_dir[2] * shading.light_dir[2]);
    for (i = 0; i < 3; i++) light[i] = shading.light_dir[i] / len;

    /* 2. A context. */
    if (!context_egl_surfaceless() && !context_osmesa()) {
        fprintf(stderr, "dacvox_headless: no OpenGL 4.3 context (EGL surfaceless or OSMesa)\n");
        return 77;
    }
    fprintf(stderr, "dacvox_headless: %s, %s\n", (const char *)gl.GetString(GL_RENDERER),
            (const char *)gl.GetString(GL_VERSION));

    /* 3. + 4. The blob is the buffer; the include reads it through DACVOX_BUFFER. */
    if (!(include_text = read_text(glsl_path))) {
        fprintf(stderr, "dacvox_headless: cannot read %s\n", glsl_path);
        return 1;
    }
    if (!(program = compile_program(defines, include_text))) return 1;
    free(include_text);
    upload(0, words, num_words * sizeof *words, GL_STATIC_DRAW);
    image = upload(1, NULL, (size_t)cam.width * cam.height * 4u, GL_STREAM_READ);
    upload(2, palette, sizeof palette, GL_STATIC_DRAW);

    gl.UseProgram(program);
    gl.Uniform3fv(gl.GetUniformLocation(program, "origin"), 1, frame.origin);
    gl.Uniform3fv(gl.GetUniformLocation(program, "dir00"), 1, frame.dir00);
    gl.Uniform3fv(gl.GetUniformLocation(program, "du"), 1, frame.du);
    gl.Uniform3fv(gl.GetUniformLocation(program, "dv"), 1, frame.dv);
    gl.Uniform3fv(gl.GetUniformLocation(program, "light"), 1, light);
    gl.Uniform1f(gl.GetUniformLocation(program, "ambient"), shading.ambient);
    gl.Uniform1ui(gl.GetUniformLocation(program, "width"), cam.width);
    gl.Uniform1ui(gl.GetUniformLocation(program, "height"), cam.height);
    gl.Uniform1ui(gl.GetUniformLocation(program, "background"), (uint32_t)shading.background.r |
                                                                  (uint32_t)shading.background.g << 8 |
                                                                  (uint32_t)shading.background.b << 16);

    /* 5. One invocation per pixel, then the image back (r, g, b, a bytes in memory order). */
    gl.DispatchCompute((cam.width + 7u) / 8u, (cam.height + 3u) / 4u, 1);
    gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    pixels = (uint32_t *)malloc((size_t)cam.width * cam.height * 4u);
    if (!pixels) return 1;
    gl.BindBuffer(GL_SHADER_STORAGE_BUFFER, image);
    gl.GetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, (GLsizeiptr)((size_t)cam.width * cam.height * 4u), pixels);

    memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = cam.width;
    png.height = cam.height;
    png.format = PNG_FORMAT_RGBA; /* little-endian r | g << 8 | b << 16 | a << 24 is r, g, b, a */
    if (!png_image_write_to_file(&png, argv[2], 0, pixels, 0, NULL)) {
        fprintf(stderr, "dacvox_headless: %s: %s\n", argv[2], png.message);
        return 1;
    }
    free(pixels);
    dacvox_free(NULL, words);
    return 0;
}
