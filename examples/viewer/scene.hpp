// What the viewer draws: a scene's .dacvox blob and its SVDAG32 baseline, with the palettes
// and bounds the renderer and the cameras need.
#ifndef DACVOX_VIEWER_SCENE_HPP
#define DACVOX_VIEWER_SCENE_HPP

#include "dacvox.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace viewer {

struct loaded_scene {
    std::string name;                                // file name, for the title bar
    std::optional<dacvox::blob> blob;                // ours
    std::vector<std::uint32_t> svdag32;              // the baseline of the same geometry
    std::array<std::uint32_t, 256> palette{};        // ours: r | g << 8 | b << 16, as dacvox_render
    std::array<std::uint32_t, 256> grey_palette{};   // the baseline has no colours
    std::int32_t bbox_min[3] = {0, 0, 0}, bbox_max[3] = {0, 0, 0};
    std::uint64_t voxels = 0;
};

// Reads a .dacvox (validated), or converts a .vox with default options; throws dacvox::error.
loaded_scene load_scene(const std::string &path);

} // namespace viewer

#endif
