/* EGL platforms: a hardware EGL device (EGL_EXT_platform_device), Mesa's surfaceless platform
 * and the default display, each with a configless, surfaceless GL 4.3 core context (a 1x1
 * pbuffer and a chosen config where those extensions are missing). */
#include "gpu_platform.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct egl_state {
    EGLDisplay display;
    EGLContext context;
    EGLSurface surface;
} egl_state;

static dv_gpu_proc egl_proc(const char *name) { return (dv_gpu_proc)eglGetProcAddress(name); }

static int has_extension(const char *list, const char *ext)
{
    size_t n = strlen(ext);
    const char *p = list;
    while (p && (p = strstr(p, ext)) != NULL) {
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return 1;
        p += n;
    }
    return 0;
}

/* Releases the EGL objects of s (not s itself). */
static void egl_release(egl_state *s)
{
    eglMakeCurrent(s->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (s->surface != EGL_NO_SURFACE) eglDestroySurface(s->display, s->surface);
    if (s->context != EGL_NO_CONTEXT) eglDestroyContext(s->display, s->context);
    eglTerminate(s->display);
}

static void egl_close(dv_gpu_platform *p)
{
    egl_state *s = (egl_state *)p->state;
    if (!s) return;
    egl_release(s);
    free(s);
    p->state = NULL;
}

/* The display of the first EGL device that is not Mesa's software device. */
static EGLDisplay hardware_device_display(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display, char *why, size_t why_size)
{
    PFNEGLQUERYDEVICESEXTPROC query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC query_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    EGLDeviceEXT devices[16];
    EGLint n = 0, i;
    if (!query_devices || !query_string || !query_devices(16, devices, &n)) {
        snprintf(why, why_size, "no EGL device enumeration");
        return EGL_NO_DISPLAY;
    }
    for (i = 0; i < n; i++) {
        const char *ext = query_string(devices[i], EGL_EXTENSIONS);
        if (ext && has_extension(ext, "EGL_MESA_device_software")) continue;
        return get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], NULL);
    }
    snprintf(why, why_size, "%d EGL device(s), none of them hardware", (int)n);
    return EGL_NO_DISPLAY;
}

int dv_gpu_egl_open(dv_gpu_platform *p, const char *which, char *why, size_t why_size)
{
    static const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
    const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    egl_state s;
    EGLint major, minor;
    const char *ext;
    EGLConfig config = (EGLConfig)0;

    memset(&s, 0, sizeof s);
    s.display = EGL_NO_DISPLAY;
    s.context = EGL_NO_CONTEXT;
    s.surface = EGL_NO_SURFACE;
    if (strcmp(which, "default") == 0) {
        s.display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    } else if (!get_display || !client || !has_extension(client, "EGL_EXT_platform_base")) {
        snprintf(why, why_size, "EGL has no platform displays");
        return 0;
    } else if (strcmp(which, "surfaceless") == 0) {
        if (!has_extension(client, "EGL_MESA_platform_surfaceless")) {
            snprintf(why, why_size, "no EGL_MESA_platform_surfaceless");
            return 0;
        }
        s.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    } else {
        if (!has_extension(client, "EGL_EXT_platform_device")) {
            snprintf(why, why_size, "no EGL_EXT_platform_device");
            return 0;
        }
        s.display = hardware_device_display(get_display, why, why_size);
        if (s.display == EGL_NO_DISPLAY) return 0;
    }
    if (s.display == EGL_NO_DISPLAY || !eglInitialize(s.display, &major, &minor)) {
        snprintf(why, why_size, "no display (EGL error 0x%x)", (unsigned)eglGetError());
        return 0;
    }
    ext = eglQueryString(s.display, EGL_EXTENSIONS);
    if (!eglBindAPI(EGL_OPENGL_API)) {
        snprintf(why, why_size, "EGL %d.%d without desktop OpenGL", (int)major, (int)minor);
        eglTerminate(s.display);
        return 0;
    }
    if (!ext || !has_extension(ext, "EGL_KHR_no_config_context")) {
        static const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                                EGL_NONE};
        EGLint found = 0;
        if (!eglChooseConfig(s.display, config_attribs, &config, 1, &found) || found < 1) {
            snprintf(why, why_size, "no EGL config for desktop OpenGL");
            eglTerminate(s.display);
            return 0;
        }
    }
    s.context = eglCreateContext(s.display, config, EGL_NO_CONTEXT, context_attribs);
    if (s.context == EGL_NO_CONTEXT) {
        snprintf(why, why_size, "no OpenGL 4.3 core context (EGL error 0x%x)", (unsigned)eglGetError());
        eglTerminate(s.display);
        return 0;
    }
    if (!ext || !has_extension(ext, "EGL_KHR_surfaceless_context")) {
        static const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
        s.surface = eglCreatePbufferSurface(s.display, config, pbuffer_attribs);
    }
    if (!eglMakeCurrent(s.display, s.surface, s.surface, s.context)) {
        snprintf(why, why_size, "cannot make the context current (EGL error 0x%x)", (unsigned)eglGetError());
        egl_release(&s);
        return 0;
    }
    p->state = malloc(sizeof s);
    if (!p->state) {
        snprintf(why, why_size, "out of memory");
        egl_release(&s);
        return 0;
    }
    memcpy(p->state, &s, sizeof s);
    snprintf(p->name, sizeof p->name, "EGL %s", which);
    p->get_proc = egl_proc;
    p->close = egl_close;
    return 1;
}
