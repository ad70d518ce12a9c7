/* What bench/cuda_trace_kernel.cu takes from CUDA, as plain C++ for tests/cuda_trace_syntax.sh:
 * enough to check, without nvcc, that the traversal's C copy still compiles as the kernel's C++
 * (the launcher itself is left to nvcc). */
#include <stdint.h>
#define __device__
#define __forceinline__ inline
#define __global__
#define __launch_bounds__(n)
#define __restrict__ __restrict
static inline int __popc(unsigned v) { return __builtin_popcount(v); }
static inline int __ffs(int v) { return __builtin_ffs(v); }
static inline float __fadd_rn(float a, float b) { return a + b; }
static inline float __fmul_rn(float a, float b) { return a * b; }
static inline float __int_as_float(int v)
{
    float f;
    __builtin_memcpy(&f, &v, 4);
    return f;
}
struct cuda_stub_uint3 {
    unsigned x, y, z;
};
static const cuda_stub_uint3 blockIdx = {0, 0, 0}, blockDim = {8, 8, 1}, threadIdx = {0, 0, 0};
