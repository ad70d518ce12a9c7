// dacvox.hpp - a thin header-only C++17 wrapper over libdacvox's C API.
//
// Nothing here has logic of its own: RAII owners for the C objects, read-only views of their
// arrays, and one exception type. Errors are exceptions (dacvox::error, a std::runtime_error
// carrying the C dacvox_error), chosen over an expected-style return because every call that
// fails here is a "cannot go on" event for the caller (bad file, out of memory), and the C API
// stays available for code that wants status codes.
//
//     dacvox::scene s = dacvox::scene::read_vox("castle.vox");
//     dacvox::blob b = dacvox::blob::from_scene(s);
//     b.write_file("castle.dacvox");
//     glBufferData(GL_SHADER_STORAGE_BUFFER, b.bytes(), b.data(), GL_STATIC_DRAW);
#ifndef DACVOX_DACVOX_HPP
#define DACVOX_DACVOX_HPP

#include "dacvox/dacvox.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dacvox {

// A failed call: what() is "<message> (<where>, offset N)"; details() is the C error.
class error : public std::runtime_error {
public:
    explicit error(const dacvox_error &e) : std::runtime_error(describe(e)), err_(e) {}
    dacvox_status status() const noexcept { return err_.status; }
    const dacvox_error &details() const noexcept { return err_; }

private:
    static std::string describe(const dacvox_error &e)
    {
        std::string s = e.message[0] ? e.message : dacvox_status_string(e.status);
        if (e.where[0] || e.offset != DACVOX_NO_OFFSET) {
            s += " (";
            s += e.where;
            if (e.offset != DACVOX_NO_OFFSET) s += std::string(e.where[0] ? ", " : "") + "offset " + std::to_string(e.offset);
            s += ")";
        }
        return s;
    }
    dacvox_error err_;
};

// Throws dacvox::error unless st is DACVOX_OK.
inline void check(dacvox_status st, dacvox_error &e)
{
    if (st != DACVOX_OK) {
        e.status = st;
        throw error(e);
    }
}

// A read-only contiguous view (std::span is C++20).
template <typename T>
class view {
public:
    view() = default;
    view(const T *data, std::size_t size) : data_(data), size_(size) {}
    const T *data() const noexcept { return data_; }
    std::size_t size() const noexcept { return size_; }
    bool empty() const noexcept { return size_ == 0; }
    const T *begin() const noexcept { return data_; }
    const T *end() const noexcept { return data_ + size_; }
    const T &operator[](std::size_t i) const noexcept { return data_[i]; }

private:
    const T *data_ = nullptr;
    std::size_t size_ = 0;
};

// A parsed MagicaVoxel scene (dacvox_scene).
class scene {
public:
    static scene read_vox(const std::string &path, const dacvox_vox_options *options = nullptr)
    {
        dacvox_error e{};
        dacvox_scene *s = nullptr;
        check(dacvox_vox_read_file(path.c_str(), options, &s, &e), e);
        return scene(s);
    }
    static scene generate(const dacvox_generator &gen)
    {
        dacvox_error e{};
        dacvox_scene *s = nullptr;
        check(dacvox_generate_scene(&gen, &s, &e), e);
        return scene(s);
    }
    static scene from_voxels(view<dacvox_voxel> voxels, const dacvox_rgba *palette = nullptr)
    {
        dacvox_error e{};
        dacvox_scene *s = nullptr;
        check(dacvox_scene_from_voxels(voxels.data(), voxels.size(), palette, nullptr, &s, &e), e);
        return scene(s);
    }
    scene(scene &&o) noexcept : s_(std::exchange(o.s_, nullptr)) {}
    scene &operator=(scene &&o) noexcept
    {
        std::swap(s_, o.s_);
        return *this;
    }
    scene(const scene &) = delete;
    scene &operator=(const scene &) = delete;
    ~scene() { dacvox_scene_destroy(s_); }

    const dacvox_scene *get() const noexcept { return s_; }
    const dacvox_scene *operator->() const noexcept { return s_; }
    view<dacvox_voxel> voxels() const { return {s_->voxels, static_cast<std::size_t>(s_->num_voxels)}; }

private:
    explicit scene(dacvox_scene *s) : s_(s) {}
    dacvox_scene *s_;
};

// A built DAG (dacvox_dag).
class dag {
public:
    static dag build(view<dacvox_voxel> voxels, const dacvox_build_options *options = nullptr)
    {
        dacvox_error e{};
        dacvox_dag *d = nullptr;
        check(dacvox_dag_build_voxels(voxels.data(), voxels.size(), options, &d, &e), e);
        return dag(d);
    }
    dag(dag &&o) noexcept : d_(std::exchange(o.d_, nullptr)) {}
    dag &operator=(dag &&o) noexcept
    {
        std::swap(d_, o.d_);
        return *this;
    }
    dag(const dag &) = delete;
    dag &operator=(const dag &) = delete;
    ~dag() { dacvox_dag_destroy(d_); }

    const dacvox_dag *get() const noexcept { return d_; }
    std::uint32_t levels() const noexcept { return dacvox_dag_levels(d_); }
    std::uint64_t voxel_count() const noexcept { return dacvox_dag_voxel_count(d_); }

private:
    explicit dag(dacvox_dag *d) : d_(d) {}
    dacvox_dag *d_;
};

// A validated .dacvox blob: the file's words and the GPU buffer's contents.
class blob {
public:
    static blob read_file(const std::string &path, const dacvox_blob_read_options *options = nullptr)
    {
        dacvox_error e{};
        blob b;
        check(dacvox_blob_read_file(path.c_str(), options, &b.words_, &b.count_, &e), e);
        return b;
    }
    static blob from_scene(const scene &s, const dacvox_build_options *build = nullptr,
                           const dacvox_blob_options *options = nullptr)
    {
        dacvox_error e{};
        blob b;
        check(dacvox_blob_from_scene(s.get(), build, options, &b.words_, &b.count_, &e), e);
        return b;
    }
    static blob encode(const dag &d, const dacvox_rgba *palette = nullptr, const dacvox_blob_options *options = nullptr)
    {
        dacvox_error e{};
        blob b;
        check(dacvox_blob_encode(d.get(), palette, nullptr, 0, options, &b.words_, &b.count_, &e), e);
        return b;
    }
    blob(blob &&o) noexcept : words_(std::exchange(o.words_, nullptr)), count_(std::exchange(o.count_, 0)) {}
    blob &operator=(blob &&o) noexcept
    {
        std::swap(words_, o.words_);
        std::swap(count_, o.count_);
        return *this;
    }
    blob(const blob &) = delete;
    blob &operator=(const blob &) = delete;
    ~blob() { dacvox_free(nullptr, words_); }

    const std::uint32_t *data() const noexcept { return words_; }
    std::size_t size() const noexcept { return count_; } // words
    std::size_t bytes() const noexcept { return count_ * sizeof(std::uint32_t); }
    view<std::uint32_t> words() const noexcept { return {words_, count_}; }

    void write_file(const std::string &path) const
    {
        dacvox_error e{};
        check(dacvox_blob_write_file(path.c_str(), words_, count_, &e), e);
    }
    dacvox_blob_stats stats() const
    {
        dacvox_error e{};
        dacvox_blob_stats st{};
        check(dacvox_blob_get_stats(words_, count_, &st, &e), e);
        return st;
    }
    // The #define lines that specialise glsl/dacvox.glsl for this blob (before the include).
    std::string glsl_defines() const
    {
        dacvox_error e{};
        char text[DACVOX_GLSL_DEFINES_SIZE];
        check(dacvox_blob_glsl_defines(words_, count_, text, sizeof text, &e), e);
        return text;
    }
    // palette[c] for c = 0..255 (the blob's entries, zeros above them or without a palette).
    void palette(dacvox_rgba out[256]) const noexcept { dacvox_blob_get_palette(words_, out); }
    std::uint32_t lookup(std::int32_t x, std::int32_t y, std::int32_t z) const noexcept
    {
        return dacvox_blob_lookup(words_, x, y, z);
    }
    // The cells of the cube of side `side` (1..DACVOX_BUILD_MAX_BRICK_SIDE) with minimum corner
    // (x, y, z): side^3 palette indices, x fastest, then y, then z (dacvox_blob_decode_cube).
    std::vector<std::uint8_t> cube(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t side) const
    {
        dacvox_error e{};
        std::uint64_t occupied = 0;
        std::uint8_t none = 0;
        if (side == 0 || side > DACVOX_BUILD_MAX_BRICK_SIDE) // the library's own message, nothing allocated
            check(dacvox_blob_decode_cube(words_, x, y, z, side, &none, &occupied, &e), e);
        std::vector<std::uint8_t> cells(std::size_t(side) * side * side);
        check(dacvox_blob_decode_cube(words_, x, y, z, side, cells.data(), &occupied, &e), e);
        return cells;
    }

private:
    blob() = default;
    std::uint32_t *words_ = nullptr;
    std::size_t count_ = 0;
};

// Camera helpers: an orbit around a box, and the float frame a shader evaluates per pixel.
inline dacvox_camera orbit_camera(const std::int32_t bbox_min[3], const std::int32_t bbox_max[3], std::uint32_t width,
                                  std::uint32_t height, double azimuth_deg, double elevation_deg,
                                  double distance_scale = 1.0, double fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV)
{
    dacvox_error e{};
    dacvox_camera cam{};
    cam.fov_y_deg = fov_y_deg;
    cam.width = width;
    cam.height = height;
    check(dacvox_camera_orbit(&cam, bbox_min, bbox_max, azimuth_deg, elevation_deg, distance_scale, &e), e);
    return cam;
}

inline dacvox_ray_frame ray_frame(const dacvox_camera &cam)
{
    dacvox_error e{};
    dacvox_ray_frame f{};
    check(dacvox_camera_frame(&cam, &f, &e), e);
    return f;
}

} // namespace dacvox

#endif // DACVOX_DACVOX_HPP
