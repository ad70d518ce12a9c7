/* The CUDA runtime calls bench/cuda_trace.cu makes, declared only, so that tests/cuda_trace_syntax.sh
 * checks the host side as C++ without the CUDA toolkit (nothing here is linked or run). */
#ifndef DACVOX_CUDA_RUNTIME_STUB_H
#define DACVOX_CUDA_RUNTIME_STUB_H
#include <stddef.h>
typedef int cudaError_t;
enum { cudaSuccess = 0 };
enum cudaMemcpyKind { cudaMemcpyHostToDevice, cudaMemcpyDeviceToHost };
typedef struct cuda_stub_event *cudaEvent_t;
struct cudaDeviceProp {
    char name[256];
};
const char *cudaGetErrorString(cudaError_t e);
template <class T> cudaError_t cudaMalloc(T **p, size_t bytes);
cudaError_t cudaMemcpy(void *to, const void *from, size_t bytes, cudaMemcpyKind kind);
cudaError_t cudaEventCreate(cudaEvent_t *e);
cudaError_t cudaEventRecord(cudaEvent_t e);
cudaError_t cudaEventSynchronize(cudaEvent_t e);
cudaError_t cudaEventElapsedTime(float *ms, cudaEvent_t from, cudaEvent_t to);
cudaError_t cudaGetDeviceProperties(cudaDeviceProp *p, int device);
#endif
