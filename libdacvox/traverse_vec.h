/* The structs glsl/dacvox.glsl's C copy uses for GLSL's vec3, ivec3 and uvec3, for every
 * compiler of that copy: libdacvox/traverse_shared.h (C99) and bench/cuda_trace_kernel.cu (nvcc). */
#ifndef DACVOX_TRAVERSE_VEC_H
#define DACVOX_TRAVERSE_VEC_H

#include <stdint.h>

typedef struct dvt_vec3 {
    float x, y, z;
} dvt_vec3;
typedef struct dvt_ivec3 {
    int32_t x, y, z;
} dvt_ivec3;
typedef struct dvt_uvec3 {
    uint32_t x, y, z;
} dvt_uvec3;

#endif
