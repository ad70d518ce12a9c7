/* A program that uses libdacvox only through its installed package. */
#include <dacvox/dacvox.h>

#include <stdio.h>

int main(void)
{
    dacvox_generator g;
    dacvox_voxel *v = NULL;
    uint64_t n = 0;
    dacvox_error e;
    dacvox_generator_defaults(&g, DACVOX_GEN_MENGER);
    g.level = 2;
    if (dacvox_generate_voxels(&g, &v, &n, &e) != DACVOX_OK) {
        fprintf(stderr, "consumer: %s\n", e.message);
        return 1;
    }
    dacvox_free(NULL, v);
    printf("dacvox %s: menger 2 has %llu voxels\n", dacvox_version_string(), (unsigned long long)n);
    return n == 400 ? 0 : 1;
}
