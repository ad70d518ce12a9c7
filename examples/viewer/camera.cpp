#include "camera.hpp"

#include <algorithm>
#include <cmath>

namespace viewer {

static double rad(double deg) { return deg * 3.14159265358979323846 / 180.0; }

glm::dvec3 fly_camera::forward() const
{
    // yaw 0 looks along +y, as dacvox_camera_orbit's azimuth 0.
    return {-std::sin(rad(yaw)) * std::cos(rad(pitch)), std::cos(rad(yaw)) * std::cos(rad(pitch)), std::sin(rad(pitch))};
}

glm::dvec3 fly_camera::right() const { return glm::normalize(glm::cross(forward(), glm::dvec3(0, 0, 1))); }

dacvox_camera make_camera(const orbit_camera &o, const std::int32_t bmin[3], const std::int32_t bmax[3],
                          std::uint32_t width, std::uint32_t height)
{
    return dacvox::orbit_camera(bmin, bmax, width, height, o.azimuth, std::clamp(o.elevation, -89.0, 89.0),
                                std::max(o.distance, 0.01));
}

dacvox_camera make_camera(const fly_camera &f, std::uint32_t width, std::uint32_t height)
{
    dacvox_camera c{};
    glm::dvec3 t = f.eye + f.forward();
    for (int i = 0; i < 3; i++) {
        c.eye[i] = f.eye[i];
        c.target[i] = t[i];
    }
    c.up[2] = 1.0;
    c.fov_y_deg = DACVOX_CAMERA_DEFAULT_FOV;
    c.width = width;
    c.height = height;
    return c;
}

fly_camera fly_from(const dacvox_camera &c)
{
    fly_camera f;
    f.eye = {c.eye[0], c.eye[1], c.eye[2]};
    glm::dvec3 d = glm::normalize(glm::dvec3(c.target[0], c.target[1], c.target[2]) - f.eye);
    f.pitch = std::asin(std::clamp(d.z, -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    f.yaw = std::atan2(-d.x, d.y) * 180.0 / 3.14159265358979323846;
    return f;
}

} // namespace viewer
