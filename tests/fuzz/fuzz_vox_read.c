/* libFuzzer target for the .vox reader: each input is read with hidden instances excluded
 * and included, for the static frame and for a frame chosen from the input, then destroyed.
 * Limits are lowered so that a valid-looking input cannot make one run slow. */
#include "dacvox/dacvox.h"

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const int32_t frames[2] = {DACVOX_FRAME_STATIC, 0};
    int hidden, k;
    for (hidden = 0; hidden < 2; hidden++) {
        for (k = 0; k < 2; k++) {
            dacvox_vox_options o;
            dacvox_scene *scene = NULL;
            dacvox_error err;
            dacvox_vox_options_defaults(&o);
            o.include_hidden = hidden;
            o.frame = k == 0 ? frames[0] : (int32_t)(size % 7);
            o.max_voxels = (uint64_t)1 << 22;
            o.max_nodes = (uint32_t)1 << 16;
            if (dacvox_vox_read_memory(data, size, &o, &scene, &err) == DACVOX_OK) dacvox_scene_destroy(scene);
        }
    }
    return 0;
}
