#include "png_write.hpp"

#include <png.h>

#include <cstring>

namespace viewer {

bool write_png(const std::string &path, const std::uint8_t *rgba, std::uint32_t width, std::uint32_t height,
               std::string *why)
{
    png_image img;
    std::memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    img.width = width;
    img.height = height;
    img.format = PNG_FORMAT_RGBA;
    if (png_image_write_to_file(&img, path.c_str(), 0, rgba, 0, nullptr)) return true;
    if (why) *why = img.message;
    return false;
}

} // namespace viewer
