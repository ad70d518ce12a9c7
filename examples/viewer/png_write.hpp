// PNG output of the viewer (libpng's simplified API).
#ifndef DACVOX_VIEWER_PNG_WRITE_HPP
#define DACVOX_VIEWER_PNG_WRITE_HPP

#include <cstdint>
#include <string>

namespace viewer {
// Writes width x height RGBA8 pixels, top row first; false with *why filled on failure.
bool write_png(const std::string &path, const std::uint8_t *rgba, std::uint32_t width, std::uint32_t height,
               std::string *why);
}

#endif
