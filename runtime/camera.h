// The camera of the thesis (3.3.5): a forward vector from spherical angles (u, v), with v
// kept inside (0.01, 3.14) so the view never flips, right = normalize(cross(forward, up)).
#pragma once

#include <glm/glm.hpp>

namespace sbrt {

struct CameraBasis {
  glm::vec3 eye{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  glm::vec3 right{1.0f, 0.0f, 0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float focal = 3.0f;  // 1 / tan(fov_y / 2): 3.0 is the thesis's canvas, 2 * atan(1/3)
};

// Spherical angles: u around the vertical axis, v from +Y (pi/2 looks at the horizon).
glm::vec3 forward_from_angles(float u, float v);
// The angles of a forward vector (inverse of forward_from_angles).
void angles_from_forward(const glm::vec3& forward, float* u, float* v);

CameraBasis camera_from_angles(const glm::vec3& eye, float u, float v, float fov_y_deg);
CameraBasis camera_look_at(const glm::vec3& eye, const glm::vec3& target, float fov_y_deg);

}  // namespace sbrt
