// runtime/camera.cpp against bases worked out by hand: the float64 reference uses the same
// camera, so a mistake there would cancel in every image comparison; these cases do not.
#include "runtime/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/glm.hpp>

namespace {

constexpr float kTol = 1e-6f;

void expect_vec(const glm::vec3& a, const glm::vec3& b, const char* what) {
  EXPECT_NEAR(a.x, b.x, kTol) << what;
  EXPECT_NEAR(a.y, b.y, kTol) << what;
  EXPECT_NEAR(a.z, b.z, kTol) << what;
}

TEST(Camera, LookingDownMinusZ) {
  sbrt::CameraBasis c = sbrt::camera_look_at({0, 0, 5}, {0, 0, 0}, 90.0f);
  expect_vec(c.eye, {0, 0, 5}, "eye");
  expect_vec(c.forward, {0, 0, -1}, "forward");
  expect_vec(c.right, {1, 0, 0}, "right");
  expect_vec(c.up, {0, 1, 0}, "up");
  EXPECT_NEAR(c.focal, 1.0f, kTol);  // 1 / tan(45 degrees)
}

TEST(Camera, LookingAlongPlusX) {
  // u = atan2(1, 0) = pi/2 and v = pi/2: forward (1, 0, 0); right = forward x Y = (0, 0, 1).
  sbrt::CameraBasis c = sbrt::camera_look_at({0, 0, 0}, {4, 0, 0}, 60.0f);
  expect_vec(c.forward, {1, 0, 0}, "forward");
  expect_vec(c.right, {0, 0, 1}, "right");
  expect_vec(c.up, {0, 1, 0}, "up");
  EXPECT_NEAR(c.focal, 1.0f / std::tan(30.0f * 3.14159265f / 180.0f), kTol);
}

TEST(Camera, ThesisCanvasIsFocalThree) {
  // The scene format's default field of view, 2 atan(1/3), is the thesis's focal length 3.
  sbrt::CameraBasis c = sbrt::camera_look_at({0, 3, 12}, {0, 1.2f, 0}, 36.8698976458f);
  EXPECT_NEAR(c.focal, 3.0f, 1e-5f);
  // Looking down by atan(1.8 / 12): forward is (0, -1.8, -12) normalised.
  glm::vec3 f = glm::normalize(glm::vec3(0, -1.8f, -12));
  expect_vec(c.forward, f, "forward");
  expect_vec(c.right, {1, 0, 0}, "right");
  expect_vec(c.up, glm::normalize(glm::vec3(0, 12, -1.8f)), "up");
}

TEST(Camera, StraightDownIsClampedShortOfThePole) {
  // v is kept within (0.01, 3.14): the basis stays orthonormal and upright (up.y > 0).
  sbrt::CameraBasis c = sbrt::camera_look_at({0, 10, 0}, {0, 0, 0}, 45.0f);
  EXPECT_NEAR(c.forward.y, std::cos(3.14f), kTol);
  EXPECT_GT(c.up.y, 0.0f);
  EXPECT_NEAR(glm::length(c.right), 1.0f, kTol);
  EXPECT_NEAR(glm::dot(c.right, c.forward), 0.0f, kTol);
  EXPECT_NEAR(glm::dot(c.up, c.forward), 0.0f, kTol);
}

TEST(Camera, AnglesRoundTripAndBasesAreOrthonormal) {
  for (float u : {-3.0f, -1.0f, 0.0f, 0.5f, 2.5f}) {
    for (float v : {0.2f, 1.0f, 1.5707964f, 2.9f}) {
      glm::vec3 f = sbrt::forward_from_angles(u, v);
      EXPECT_NEAR(glm::length(f), 1.0f, kTol);
      float u2 = 0, v2 = 0;
      sbrt::angles_from_forward(f, &u2, &v2);
      EXPECT_NEAR(v2, v, 1e-5f);
      EXPECT_NEAR(std::remainder(u2 - u, 6.2831853f), 0.0f, 1e-5f);
      sbrt::CameraBasis c = sbrt::camera_from_angles({1, 2, 3}, u, v, 50.0f);
      EXPECT_NEAR(glm::dot(c.right, c.up), 0.0f, kTol);
      EXPECT_NEAR(glm::dot(c.right, c.forward), 0.0f, kTol);
      EXPECT_NEAR(glm::length(c.up), 1.0f, kTol);
      EXPECT_NEAR(c.right.y, 0.0f, kTol) << "the view stays upright";
      // Right-handed: right x up = -forward (the camera looks down its -Z).
      expect_vec(glm::cross(c.right, c.up), -c.forward, "handedness");
    }
  }
}

}  // namespace
