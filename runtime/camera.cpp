#include "runtime/camera.h"

#include <algorithm>
#include <cmath>

namespace sbrt {

constexpr float kMinV = 0.01f;
constexpr float kMaxV = 3.14f;

glm::vec3 forward_from_angles(float u, float v) {
  v = std::clamp(v, kMinV, kMaxV);
  return glm::vec3(std::sin(v) * std::sin(u), std::cos(v), -std::sin(v) * std::cos(u));
}

void angles_from_forward(const glm::vec3& forward, float* u, float* v) {
  glm::vec3 f = glm::normalize(forward);
  *v = std::clamp(std::acos(std::clamp(f.y, -1.0f, 1.0f)), kMinV, kMaxV);
  *u = std::atan2(f.x, -f.z);
}

CameraBasis camera_from_angles(const glm::vec3& eye, float u, float v, float fov_y_deg) {
  CameraBasis c;
  c.eye = eye;
  c.forward = forward_from_angles(u, v);
  c.right = glm::normalize(glm::cross(c.forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  // The thesis keeps up = (0, 1, 0); an orthonormal up keeps the canvas square to the view
  // when looking up or down, which a float64 reference can reproduce exactly.
  c.up = glm::cross(c.right, c.forward);
  c.focal = 1.0f / std::tan(glm::radians(fov_y_deg) * 0.5f);
  return c;
}

CameraBasis camera_look_at(const glm::vec3& eye, const glm::vec3& target, float fov_y_deg) {
  float u = 0.0f, v = 0.0f;
  angles_from_forward(target - eye, &u, &v);
  return camera_from_angles(eye, u, v, fov_y_deg);
}

}  // namespace sbrt
