// The viewer's two cameras, both turned into a dacvox_camera so that dacvox_camera_frame gives
// the shader the same rays the CPU renderer would cast.
#ifndef DACVOX_VIEWER_CAMERA_HPP
#define DACVOX_VIEWER_CAMERA_HPP

#include "dacvox.hpp"

#include <glm/glm.hpp>

namespace viewer {

// Around the scene's box, as dacvox_camera_orbit (drag: azimuth/elevation, wheel: distance).
struct orbit_camera {
    double azimuth = 30.0, elevation = 20.0, distance = 1.0; // `dacvox render`'s default view
};

// Free flight (WASD + QE, drag to look); yaw around z, pitch above the horizon, in degrees.
struct fly_camera {
    glm::dvec3 eye{0.0};
    double yaw = 0.0, pitch = 0.0;
    glm::dvec3 forward() const;
    glm::dvec3 right() const;
};

dacvox_camera make_camera(const orbit_camera &o, const std::int32_t bmin[3], const std::int32_t bmax[3],
                          std::uint32_t width, std::uint32_t height);
dacvox_camera make_camera(const fly_camera &f, std::uint32_t width, std::uint32_t height);
// A fly camera where the orbit camera is, looking the same way.
fly_camera fly_from(const dacvox_camera &c);

} // namespace viewer

#endif
