/* OSMesa: Mesa's off-screen GL, a core 4.5 (else 4.3) context on a 1x1 colour buffer. */
#include "gpu_platform.h"

#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct osmesa_state {
    OSMesaContext context;
    unsigned char pixel[16];
} osmesa_state;

static dv_gpu_proc osmesa_proc(const char *name) { return (dv_gpu_proc)OSMesaGetProcAddress(name); }

static void osmesa_close(dv_gpu_platform *p)
{
    osmesa_state *s = (osmesa_state *)p->state;
    if (!s) return;
    OSMesaDestroyContext(s->context);
    free(s);
    p->state = NULL;
}

int dv_gpu_osmesa_open(dv_gpu_platform *p, char *why, size_t why_size)
{
    static const int minors[] = {5, 3};
    osmesa_state *s = (osmesa_state *)calloc(1, sizeof *s);
    int i;
    if (!s) {
        snprintf(why, why_size, "out of memory");
        return 0;
    }
    for (i = 0; i < 2 && !s->context; i++) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, minors[i], 0};
        s->context = OSMesaCreateContextAttribs(attribs, NULL);
    }
    if (!s->context) {
        snprintf(why, why_size, "no OpenGL 4.3 core context");
        free(s);
        return 0;
    }
    if (!OSMesaMakeCurrent(s->context, s->pixel, GL_UNSIGNED_BYTE, 1, 1)) {
        snprintf(why, why_size, "cannot make the context current");
        OSMesaDestroyContext(s->context);
        free(s);
        return 0;
    }
    snprintf(p->name, sizeof p->name, "OSMesa");
    p->state = s;
    p->get_proc = osmesa_proc;
    p->close = osmesa_close;
    return 1;
}
