/* Times glsl/dacvox.glsl's C copy under CUDA on cuda_trace_prep's files, our blob and SVDAG32 in
 * turns frame by frame (bench's way), and checks that both see the same hits:
 *   cuda_trace DIR [ROUNDS]
 * prints per structure G rays/s over ROUNDS (default 3) passes of the frames, after one warm-up
 * pass, and ours / SVDAG32. Built by bench/cuda_trace.sh. */
#include <cuda_runtime.h>

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <vector>

extern "C" void ct_launch_ours(const uint32_t *words, const uint32_t *level, const float frame[12], uint32_t width,
                               uint32_t height, uint32_t *out);
extern "C" void ct_launch_svdag32(const uint32_t *words, const uint32_t *level, const float frame[12], uint32_t width,
                                  uint32_t height, uint32_t *out);

static std::vector<uint32_t> read_words(const char *dir, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "rb");
    std::vector<uint32_t> w;
    if (!f) {
        fprintf(stderr, "cuda_trace: cannot read %s\n", path);
        exit(1);
    }
    uint32_t v;
    while (fread(&v, 4, 1, f) == 1) w.push_back(v);
    fclose(f);
    return w;
}

static void check(cudaError_t e, const char *what)
{
    if (e != cudaSuccess) {
        fprintf(stderr, "cuda_trace: %s: %s\n", what, cudaGetErrorString(e));
        exit(1);
    }
}

static uint32_t *upload(const std::vector<uint32_t> &w)
{
    uint32_t *d = NULL;
    check(cudaMalloc(&d, w.size() * 4 + 4), "cudaMalloc");
    check(cudaMemcpy(d, w.data(), w.size() * 4, cudaMemcpyHostToDevice), "upload");
    return d;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: cuda_trace DIR [ROUNDS]\n");
        return 2;
    }
    const char *dir = argv[1];
    int rounds = argc > 2 ? atoi(argv[2]) : 3;
    unsigned width = 0, height = 0, frames = 0;
    {
        char path[1024];
        snprintf(path, sizeof path, "%s/info.txt", dir);
        FILE *f = fopen(path, "r");
        if (!f || fscanf(f, "%u %u %u", &width, &height, &frames) != 3) {
            fprintf(stderr, "cuda_trace: no %s\n", path);
            return 1;
        }
        fclose(f);
    }
    std::vector<uint32_t> frame_words = read_words(dir, "frames.bin");
    if (frame_words.size() != (size_t)frames * 12) {
        fprintf(stderr, "cuda_trace: frames.bin holds %zu words, not %u frames\n", frame_words.size(), frames);
        return 1;
    }
    const float *frame = (const float *)frame_words.data();
    std::vector<uint32_t> ours = read_words(dir, "ours.bin"), svdag32 = read_words(dir, "svdag32.bin"),
                          levels = read_words(dir, "levels.bin");
    /* the kernels read without checks: what cuda_trace_prep wrote, whole (a blob is exactly the
     * header's total words long; the level table 20 levels of 16 words) */
    if (ours.size() < 32 || ours[5] != ours.size() || svdag32.empty() || levels.size() != 20 * 16 || !width ||
        !height) {
        fprintf(stderr, "cuda_trace: %s does not hold cuda_trace_prep's files\n", dir);
        return 1;
    }
    uint32_t *words[2] = {upload(ours), upload(svdag32)};
    uint32_t *level = upload(levels);
    size_t pixels = (size_t)width * height;
    uint32_t *out[2];
    for (int k = 0; k < 2; k++) check(cudaMalloc(&out[k], pixels * 4), "cudaMalloc");
    cudaEvent_t e0, e1;
    cudaEventCreate(&e0);
    cudaEventCreate(&e1);
    double seconds[2] = {0, 0};
    uint64_t hits[2] = {0, 0}, differ = 0;
    std::vector<uint32_t> a(pixels), b(pixels);
    for (int r = -1; r < rounds; r++) {
        for (unsigned i = 0; i < frames; i++) {
            for (int k = 0; k < 2; k++) {
                cudaEventRecord(e0);
                if (k == 0) ct_launch_ours(words[0], level, frame + 12 * i, width, height, out[0]);
                else ct_launch_svdag32(words[1], level, frame + 12 * i, width, height, out[1]);
                cudaEventRecord(e1);
                check(cudaEventSynchronize(e1), "trace");
                float ms = 0;
                cudaEventElapsedTime(&ms, e0, e1);
                if (r >= 0) seconds[k] += ms * 1e-3;
            }
            if (r == 0) {
                /* the same hits: SVDAG32 has no colours, so the flags */
                check(cudaMemcpy(a.data(), out[0], pixels * 4, cudaMemcpyDeviceToHost), "download");
                check(cudaMemcpy(b.data(), out[1], pixels * 4, cudaMemcpyDeviceToHost), "download");
                for (size_t p = 0; p < pixels; p++) {
                    hits[0] += a[p] != 0;
                    hits[1] += b[p] != 0;
                    differ += (a[p] != 0) != (b[p] != 0);
                }
            }
        }
    }
    cudaDeviceProp prop;
    cudaGetDeviceProperties(&prop, 0);
    double rays = (double)pixels * frames * rounds;
    printf("%s, %ux%u, %u frames x %d rounds\n", prop.name, width, height, frames, rounds);
    printf("ours    %8.3f G rays/s  hit %.1f%%\n", rays / seconds[0] * 1e-9, 100.0 * hits[0] / ((double)pixels * frames));
    printf("svdag32 %8.3f G rays/s  hit %.1f%%\n", rays / seconds[1] * 1e-9, 100.0 * hits[1] / ((double)pixels * frames));
    printf("ours / svdag32 %.3f; pixels whose hit differs: %llu\n", seconds[1] / seconds[0], (unsigned long long)differ);
    return differ != 0;
}
