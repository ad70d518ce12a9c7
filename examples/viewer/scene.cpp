#include "scene.hpp"

#include "baseline_bridge.h"

#include <cstdlib>
#include <memory>

namespace viewer {

static bool ends_with(const std::string &s, const char *suffix)
{
    std::string t(suffix);
    return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

static std::array<std::uint32_t, 256> packed(const dacvox_tracer &tr)
{
    std::array<std::uint32_t, 256> p{};
    for (std::size_t i = 0; i < 256; i++)
        p[i] = std::uint32_t(tr.palette[i].r) | std::uint32_t(tr.palette[i].g) << 8 |
               std::uint32_t(tr.palette[i].b) << 16;
    return p;
}

loaded_scene load_scene(const std::string &path)
{
    loaded_scene s;
    s.name = path.substr(path.find_last_of('/') + 1);
    dacvox_error e{};
    // The voxels of the scene, for the baseline (a .dacvox gives them back by decoding).
    dacvox_voxel *decoded = nullptr;
    std::unique_ptr<dacvox_voxel, void (*)(dacvox_voxel *)> own(nullptr, [](dacvox_voxel *v) { dacvox_free(nullptr, v); });
    dacvox::view<dacvox_voxel> voxels;
    std::optional<dacvox::scene> vox;
    if (ends_with(path, ".vox")) {
        vox = dacvox::scene::read_vox(path);
        s.blob = dacvox::blob::from_scene(*vox);
        voxels = vox->voxels();
    } else {
        s.blob = dacvox::blob::read_file(path);
        std::uint64_t n = 0;
        dacvox::check(dacvox_blob_decode_voxels(s.blob->data(), s.blob->size(), nullptr, &decoded, &n, &e), e);
        own.reset(decoded);
        voxels = dacvox::view<dacvox_voxel>(decoded, static_cast<std::size_t>(n));
    }
    dacvox_blob_stats st = s.blob->stats();
    for (int i = 0; i < 3; i++) {
        s.bbox_min[i] = st.bbox_min[i];
        s.bbox_max[i] = st.bbox_max[i];
    }
    s.voxels = st.voxels;

    dacvox_traversal tr;
    dacvox::check(dacvox_traversal_init(&tr, s.blob->data(), s.blob->size(), &e), e);
    dacvox_tracer tracer;
    dacvox_tracer_blob(&tracer, &tr);
    s.palette = packed(tracer);
    dacvox_tracer_blob(&tracer, nullptr); // no traversal: every entry is the renderer's grey
    s.grey_palette = packed(tracer);

    if (!voxels.empty()) {
        std::uint32_t *words = nullptr;
        std::size_t n = 0;
        dacvox::check(viewer_svdag32_from_voxels(voxels.data(), voxels.size(), &words, &n, &e), e);
        s.svdag32.assign(words, words + n);
        std::free(words);
    }
    return s;
}

} // namespace viewer
