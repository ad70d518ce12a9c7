/* glsl/dacvox.glsl's C copy compiled by nvcc: one kernel tracing a camera frame's primary rays,
 * one invocation per pixel in 8 x 4 blocks like the CLI's render shader. Built once per
 * structure by bench/cuda_trace.sh (the include guard allows one per file):
 *   -DCT_NAME=ours    + the blob's specialisation (cuda_trace_prep's ours.defines)
 *   -DCT_NAME=svdag32 -DDACVOX_SVDAG32 + its depth
 * The bridge is libdacvox/traverse_shared.h's, for the device: the same source, the same
 * steps and reads; the level descriptors come from the level table the C copy reads. */
#include <math.h>
#include <stdint.h>

#include "../libdacvox/traverse_vec.h"

typedef struct dvt_buf {
    const uint32_t *__restrict__ words;
    const uint32_t *__restrict__ level;
} dvt_buf;

#define DVT_C_INLINE static __device__ __forceinline__
DVT_C_INLINE uint32_t dvt_popcount(uint32_t v) { return (uint32_t)__popc(v); }
DVT_C_INLINE uint32_t dvt_popcount8(uint32_t v) { return (uint32_t)__popc(v); }
DVT_C_INLINE uint32_t dvt_find_lsb(uint32_t v) { return (uint32_t)(__ffs((int)v) - 1); }
DVT_C_INLINE int32_t dvt_as_int(uint32_t v) { return (int32_t)v; }
#define DVT_AS_INT(v) dvt_as_int(v)
#define DVT_READ(w) (buf->words[(w)])
#define DVT_READ_HDR(w) (buf->words[(w)])
#define DVT_STEP() ((void)0)
#define DVT_LEVEL(k, f) (buf->level[(k) * DVT_LEVEL_WORDS + (f)])

#define DACVOX_C 1
#include "../glsl/dacvox.glsl"

#define CT_CAT2(a, b) a##b
#define CT_CAT(a, b) CT_CAT2(a, b)

/* origin, dir00, du, dv: dacvox_ray_frame's floats */
struct ct_frame {
    float v[12];
};

/* Pixel (x, y)'s answer: 0 for a miss, 256 + the colour for a hit. */
extern "C" __global__ void __launch_bounds__(32) CT_CAT(ct_trace_, CT_NAME)(const uint32_t *__restrict__ words,
                                                                          const uint32_t *__restrict__ level,
                                                                          ct_frame f, uint32_t width, uint32_t height,
                                                                          uint32_t *__restrict__ out)
{
    uint32_t x = blockIdx.x * blockDim.x + threadIdx.x, y = blockIdx.y * blockDim.y + threadIdx.y;
    dvt_buf b;
    dvt_vec3 o, d;
    dvt_hit h;
    if (x >= width || y >= height) return;
    b.words = words;
    b.level = level;
    o.x = f.v[0];
    o.y = f.v[1];
    o.z = f.v[2];
    /* dir00 + x du, then + y dv, per axis: the CLI shader's and dacvox_camera_ray's order */
    d.x = __fadd_rn(__fadd_rn(f.v[3], __fmul_rn((float)x, f.v[6])), __fmul_rn((float)y, f.v[9]));
    d.y = __fadd_rn(__fadd_rn(f.v[4], __fmul_rn((float)x, f.v[7])), __fmul_rn((float)y, f.v[10]));
    d.z = __fadd_rn(__fadd_rn(f.v[5], __fmul_rn((float)x, f.v[8])), __fmul_rn((float)y, f.v[11]));
    h = dvt_trace(&b, o, d, __int_as_float(0x7F800000), 0u);
    out[y * width + x] = h.hit != 0u ? 256u + h.color : 0u;
}

#ifdef __CUDACC__ /* tests/cuda_trace_syntax.sh checks the rest as C++, without nvcc */
extern "C" void CT_CAT(ct_launch_, CT_NAME)(const uint32_t *words, const uint32_t *level, const float frame[12],
                                            uint32_t width, uint32_t height, uint32_t *out)
{
    ct_frame f;
    dim3 block(8, 4), grid((width + 7) / 8, (height + 3) / 4);
    for (int i = 0; i < 12; i++) f.v[i] = frame[i];
    CT_CAT(ct_trace_, CT_NAME)<<<grid, block>>>(words, level, f, width, height, out);
}
#endif
