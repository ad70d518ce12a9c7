// GPU probe of the DAC and rank-directory readers: random-access throughput on one GPU of
// plain and DAC encodings of the same sequences, with the device readers generated from the
// C reference readers by bench/dac_gpu_probe.sh (a mechanical rewrite: the readers are in the
// C/GLSL common subset, so only qualifiers and popcount change). Not part of the build.
#include <cstdio>
#include <cstdlib>
#include <vector>

extern "C" {
#include "dac.h"
#include "rank.h"
}

#include "dac_gpu_mirror.inc"

#define CUDA_OK(x)                                                                        \
    do {                                                                                  \
        cudaError_t e_ = (x);                                                             \
        if (e_ != cudaSuccess) {                                                          \
            std::fprintf(stderr, "%s:%d: %s\n", __FILE__, __LINE__, cudaGetErrorString(e_)); \
            std::exit(1);                                                                 \
        }                                                                                 \
    } while (0)

__host__ __device__ static uint32_t mix(uint32_t x)
{
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// Each thread follows a chain of accesses whose next index depends on the value read (the
// latency-bound pattern of a traversal), or reads independent random indices.
__global__ void dac_chains(const uint32_t *words, dv_dac_desc d, uint32_t mask, int steps, int dependent,
                           uint32_t *out)
{
    uint32_t t = blockIdx.x * blockDim.x + threadIdx.x, i = mix(t) & mask, acc = 0;
    for (int s = 0; s < steps; s++) {
        uint32_t v = gpu_dac_get(words, d, i);
        acc += v;
        i = dependent ? mix(i ^ v) & mask : mix(t * (uint32_t)steps + (uint32_t)s + 1u) & mask;
    }
    out[t] = acc;
}

__global__ void raw_chains(const uint32_t *words, uint32_t mask, int steps, uint32_t *out)
{
    uint32_t t = blockIdx.x * blockDim.x + threadIdx.x, i = mix(t) & mask, acc = 0;
    for (int s = 0; s < steps; s++) {
        uint32_t v = words[i];
        acc += v;
        i = mix(i ^ v) & mask;
    }
    out[t] = acc;
}

__global__ void rank_chains(const uint32_t *words, dv_rank_desc d, uint32_t mask, int steps, uint32_t *out)
{
    uint32_t t = blockIdx.x * blockDim.x + threadIdx.x, i = mix(t) & mask, acc = 0;
    for (int s = 0; s < steps; s++) {
        uint32_t m, b;
        gpu_rank_mask_and_base(words, d, i, &m, &b);
        acc += m + b;
        i = mix(i ^ b ^ m) & mask;
    }
    out[t] = acc;
}

__global__ void dac_all(const uint32_t *words, dv_dac_desc d, uint32_t n, uint32_t *out)
{
    uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n) out[i] = gpu_dac_get(words, d, i);
}

static const int threads = 256, blocks = 4096, steps = 64;

template <typename Launch>
static double best_seconds(Launch launch)
{
    cudaEvent_t a, b;
    float best = 1e30f;
    CUDA_OK(cudaEventCreate(&a));
    CUDA_OK(cudaEventCreate(&b));
    launch(); // warm-up
    for (int r = 0; r < 5; r++) {
        float ms;
        CUDA_OK(cudaEventRecord(a));
        launch();
        CUDA_OK(cudaEventRecord(b));
        CUDA_OK(cudaEventSynchronize(b));
        CUDA_OK(cudaEventElapsedTime(&ms, a, b));
        if (ms < best) best = ms;
    }
    CUDA_OK(cudaGetLastError());
    return best / 1e3;
}

static uint32_t draw(uint64_t *s, int dist)
{
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    uint64_t r = *s * 0x2545F4914F6CDD1Dull;
    uint32_t x = (uint32_t)(r >> 32), y = (uint32_t)r;
    switch (dist) {
    case 0: return (UINT32_MAX / (x | 1u) - 1u) % 50000u; // Zipf-like level pointers
    case 1: return x >> (y % 32);                          // geometric bit length
    case 2: return y % 1000 ? (x & 15u) : x;               // 4-bit, 0.1% outliers
    default: return x >> 18;                               // uniform 14-bit (plain's home ground)
    }
}

int main(int argc, char **argv)
{
    const unsigned log2n = argc > 1 ? (unsigned)std::atoi(argv[1]) : 26;
    const uint32_t n = 1u << log2n, mask = n - 1;
    const char *names[] = {"zipf<50k", "geometric", "4bit+0.1%", "uniform 14-bit"};
    const double lambdas[] = {0.0, 2.0, 8.0};
    std::vector<uint32_t> v(n), back(n);
    uint32_t *d_words, *d_out, *d_all;
    size_t cap = (size_t)n * 2 + 1024;
    const double accesses = (double)threads * blocks * steps;
    cudaDeviceProp prop;
    CUDA_OK(cudaGetDeviceProperties(&prop, 0));
    std::printf("device: %s, %d SMs, L2 %d MB; n = 2^%u values; %d threads x %d accesses\n", prop.name,
                prop.multiProcessorCount, prop.l2CacheSize >> 20, log2n, threads * blocks, steps);
    CUDA_OK(cudaMalloc(&d_words, cap * 4));
    CUDA_OK(cudaMalloc(&d_out, (size_t)threads * blocks * 4));
    CUDA_OK(cudaMalloc(&d_all, (size_t)n * 4));
    std::vector<uint32_t> words(cap);

    {   // raw dependent 32-bit reads over a buffer of n words: the ceiling
        for (size_t i = 0; i < n; i++) words[i] = (uint32_t)i * 2654435761u;
        CUDA_OK(cudaMemcpy(d_words, words.data(), (size_t)n * 4, cudaMemcpyHostToDevice));
        double s = best_seconds([&] { raw_chains<<<blocks, threads>>>(d_words, mask, steps, d_out); });
        std::printf("raw dependent reads over %u MB: %.1f G reads/s\n", n >> 18, accesses / s / 1e9);
    }
    {   // rank directory over n random masks
        std::vector<uint8_t> m(n);
        uint64_t st = 99;
        for (size_t i = 0; i < n; i++) m[i] = (uint8_t)(draw(&st, 3) | 1u);
        dv_rank_desc rd;
        size_t rw = (size_t)dv_rank_words(n);
        if (dv_rank_serialize(m.data(), n, words.data(), cap, 0, &rd, NULL) != DACVOX_OK) return 1;
        CUDA_OK(cudaMemcpy(d_words, words.data(), rw * 4, cudaMemcpyHostToDevice));
        double s = best_seconds([&] { rank_chains<<<blocks, threads>>>(d_words, rd, mask, steps, d_out); });
        std::printf("rank directory (%.3f bytes/node), dependent mask+base: %.1f G queries/s\n",
                    4.0 * (double)rw / n, accesses / s / 1e9);
    }
    std::printf("%-15s %-10s %11s %9s %14s %14s\n", "sequence", "plan", "bits/value", "reads", "dependent G/s",
                "independent G/s");
    for (int dist = 0; dist < 4; dist++) {
        uint64_t st = 12345 + dist;
        for (size_t i = 0; i < n; i++) v[i] = draw(&st, dist);
        dv_dac_histogram h;
        dv_dac_histogram_build(v.data(), n, &h);
        for (int p = -1; p < 3; p++) {
            dv_dac_plan plan;
            dv_dac_options opt;
            dv_dac_desc d;
            dv_dac_options_defaults(&opt);
            if (p < 0) {
                if (dv_dac_plan_plain(&h, &plan, NULL) != DACVOX_OK) return 1;
            } else {
                opt.access_cost = lambdas[p];
                if (dv_dac_plan_optimal(&h, &opt, &plan, NULL) != DACVOX_OK) return 1;
            }
            if (plan.words > cap || dv_dac_serialize(v.data(), n, &plan, words.data(), cap, 0, &d, NULL) != DACVOX_OK)
                return 1;
            CUDA_OK(cudaMemcpy(d_words, words.data(), (size_t)plan.words * 4, cudaMemcpyHostToDevice));
            dac_all<<<(n + 255) / 256, 256>>>(d_words, d, n, d_all);
            CUDA_OK(cudaMemcpy(back.data(), d_all, (size_t)n * 4, cudaMemcpyDeviceToHost));
            for (size_t i = 0; i < n; i++)
                if (back[i] != v[i]) {
                    std::printf("MISMATCH %s plan %d at %zu: %u vs %u\n", names[dist], p, i, back[i], v[i]);
                    return 1;
                }
            double dep = best_seconds([&] { dac_chains<<<blocks, threads>>>(d_words, d, mask, steps, 1, d_out); });
            double ind = best_seconds([&] { dac_chains<<<blocks, threads>>>(d_words, d, mask, steps, 0, d_out); });
            char label[32];
            if (p < 0) std::snprintf(label, sizeof label, "plain");
            else std::snprintf(label, sizeof label, "dac l=%g", lambdas[p]);
            std::printf("%-15s %-10s %11.3f %9.2f %14.2f %14.2f   widths", names[dist], label,
                        32.0 * (double)plan.words / n, plan.reads, accesses / dep / 1e9, accesses / ind / 1e9);
            for (unsigned l = 0; l < plan.levels; l++) std::printf(" %u", plan.widths[l]);
            std::printf("\n");
        }
    }
    std::printf("all values read back on the GPU equal the input\n");
    return 0;
}
