// Truths that do not come from the tracer's own rules (issue 29): shadows where the geometry
// puts them (a sphere over a ground, one point light straight above: the umbra is a disc of a
// radius known in closed form), a huge ground sphere against a plane, a thin ring close up,
// generated scenes at other scales and times, and a time of 1e6 s against the same phase.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fidelity.h"
#include "gensuite/scene_gen.h"
#include "probe.h"
#include "runtime/camera.h"
#include "runtime/frame.h"
#include "scene/scene_layout.h"

namespace sbst {
namespace {

using glm::dvec3;

// A unit sphere at height 2 over the ground y = 0 (a plane, or a sphere of radius `ground`
// touching it at the origin), lit by one light at height 10 straight above: the umbra on the
// ground is the disc of radius 10 tan(asin(1/8)) around the origin.
sb::Scene shadow_scene(double ground) {
  std::string g = ground > 0.0
                      ? "{\"type\": \"sphere\", \"centre\": [0, " + std::to_string(-ground) +
                            ", 0], \"radius\": " + std::to_string(ground) + ", \"material\": \"g\"}"
                      : "{\"type\": \"plane\", \"point\": [0, 0, 0], \"normal\": [0, 1, 0], "
                        "\"material\": \"g\"}";
  std::string text =
      R"({"name": "shadow_truth", "camera": {"position": [0, 7, 7], "target": [0, 0, 0]},
    "materials": {"g": {"type": "diffuse", "color": [0.8, 0.8, 0.8], "specular": 0},
                  "r": {"type": "diffuse", "color": [0.8, 0.2, 0.2]}},
    "lights": [{"position": [0, 10, 0], "color": [0.9, 0.9, 0.9]}],
    "objects": [{"type": "sphere", "centre": [0, 2, 0], "radius": 1, "material": "r"}, )" +
      g + "]}";
  sb::Diagnostics diags;
  auto s = sb::parse_scene(text, "shadow_truth.json", diags);
  EXPECT_TRUE(s) << sb::format_diagnostics(diags);
  return s ? *s : sb::Scene{};
}

// Pixels whose primary ray meets the ground (y = 0, analytically, in double and in units of
// the unscaled scene) well inside the umbra (< 0.8 of its radius) or well outside it (> 1.25),
// missing the sphere; the image's green channel there must be the ambient term in the umbra
// and brighter than it outside.
void check_shadow(const std::string& name, const sb::Scene& unit_scene, double k, int w, int h) {
  sb::Scene s = scaled(unit_scene, k);
  sb::Image img = render_master(s, w, h);
  sbrt::CameraBasis cam = sbrt::camera_look_at(glm::vec3(unit_scene.camera.position),
                                               glm::vec3(unit_scene.camera.target),
                                               static_cast<float>(unit_scene.camera.fov_y_deg));
  const double umbra = 10.0 * std::tan(std::asin(1.0 / 8.0));
  int inside = 0, outside = 0, wrong = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double nx = 2.0 * (x + 0.5) / w - 1.0, ny = 1.0 - 2.0 * (y + 0.5) / h;
      dvec3 d = glm::normalize(dvec3(cam.forward) * double(cam.focal) +
                               dvec3(cam.right) * (double(w) / h * nx) + dvec3(cam.up) * ny);
      dvec3 o = dvec3(cam.eye);
      if (d.y >= 0.0) continue;
      dvec3 p = o - d * (o.y + unit_scene.origin.y) / d.y;
      dvec3 c = dvec3(0.0, 2.0, 0.0) - unit_scene.origin;
      double b = glm::dot(c - o, d);
      if (glm::length(c - o - b * d) < 1.05) continue;  // the sphere itself
      double r = std::hypot(p.x + unit_scene.origin.x, p.z + unit_scene.origin.z);
      int green = img.rgba[(static_cast<std::size_t>(y) * w + x) * 4 + 1];
      int ambient = static_cast<int>(std::lround(0.1 * 0.8 * 255.0));
      if (r < 0.8 * umbra) {
        ++inside;
        wrong += std::abs(green - ambient) > 2;
      } else if (r > 1.25 * umbra && r < 4.0 * umbra) {
        ++outside;
        wrong += green <= ambient + 20;
      }
    }
  }
  std::string row = name + " x" + std::to_string(k);
  print_row(row, "umbra / lit pixels misjudged", inside, outside, "== 0",
            wrong == 0 ? "pass" : "FAIL");
  EXPECT_GT(inside, 20) << row;
  EXPECT_GT(outside, 20) << row;
  EXPECT_EQ(wrong, 0) << row << ": " << inside << " umbra and " << outside << " lit pixels";
}

TEST(Fidelity, ShadowsWhereGeometrySaysAtEveryScale) {
  for (double k : {1e-3, 1.0, 1e4}) {
    check_shadow("analytic umbra, plane ground", shadow_scene(0), k, 96, 72);
  }
}

// A ground sphere far larger than the scene (issue 29): the sphere table measures ray origins
// from the surface point nearest the camera (sb::sphere_surface_row), so its rays leave from
// the scene's own precision and it casts the shadows a plane does. The truths are the plane
// and the closed-form umbra, neither of which shares the tracer's sphere or offset rules.
// r = 1e5 is reported beside them: its horizon lies sqrt(2 h / r) = 6e-3 rad below the
// plane's, a row of pixels the float64 reference draws too (the sphere's own geometry).
TEST(Fidelity, ShadowsOnAHugeGroundSphere) {
  for (double r : {1e5, 1e6, 6.371e6}) {
    check_shadow("analytic umbra, ground sphere r=" + std::to_string(r), shadow_scene(r), 1.0, 96,
                 72);
  }
  sb::Scene sphere_ground = load_stiff("ground_sphere");
  sb::Scene plane_ground = sphere_ground;
  sb::Object& g = plane_ground.objects[0];
  g.type = sb::ObjectType::Plane;
  g.point = g.centre + dvec3(0.0, g.radius, 0.0);
  g.normal = dvec3(0.0, 1.0, 0.0);
  sb::Image plane = render_master(plane_ground, 96, 72);
  sb::Image plane64 = render_float64(plane_ground, 96, 72);
  for (double r : {1e5, 1e6, 6.371e6}) {
    sb::Scene s = sphere_ground;
    s.objects[0].centre = g.point - dvec3(0.0, r, 0.0);
    s.objects[0].radius = r;
    sb::Image img = render_master(s, 96, 72);
    if (std::getenv("SB_STABILITY_IMAGES")) {
      sb::write_png_atomic("/tmp/fidelity-ground-" + std::to_string(r) + ".png", img, nullptr);
      sb::write_png_atomic("/tmp/fidelity-ground-plane.png", plane, nullptr);
    }
    sb::ImageDiff d = diff2(img, plane);
    sb::ImageDiff d64 = diff2(render_float64(s, 96, 72), plane64);
    std::string row = "stiff ground_sphere r=" + std::to_string(r);
    print_row(row + " vs a plane",
              "share > 2/255 (float64's: " + std::to_string(d64.share_over) + ")", d.share_over,
              d.share_over, "<= 0.005 from r = 1e6",
              r < 1e6 ? "report" : (d.share_over <= 0.005 ? "pass" : "FAIL"));
    if (r >= 1e6) {
      EXPECT_LE(d.share_over, 0.005) << row << " vs a plane: " << sb::format_diff(d);
    } else {
      sb::ImageDiff own = diff2(img, render_float64(s, 96, 72));
      check_row(row + ", raw vs float64", "share of pixels > 2/255", own.share_over, own.share_over,
                at_most(0.005), Thesis::Passes);
    }
  }
}

// A gold ring whose tube is 1% of its radius, seen close: reflection rays graze the tube.
TEST(Fidelity, ThinRingCloseUp) {
  sb::Scene s = load_stiff("thin_ring");
  sb::ImageDiff d = diff2(render_master(s, 120, 90), render_float64(s, 120, 90));
  check_row("stiff thin_ring, raw vs float64, 120x90", "PSNR (dB)", d.psnr, d.psnr, at_least(40.0),
            Thesis::Passes);
  check_row("stiff thin_ring, raw vs float64, 120x90", "share of pixels > 2/255", d.share_over,
            d.share_over, at_most(0.005), Thesis::Passes);
}

// Time: the host reduces it modulo the scene's period in double (sbrt::phase_time), so a frame
// at t = 1e6 s is the frame at the same phase early on, and matches float64 at t = 1e6.
TEST(Fidelity, TimeStaysPrecise) {
  sb::Scene s = load_stiff("moving");
  const double period = sb::time_period(s);
  ASSERT_GT(period, 0.0);
  EXPECT_LT(period, sb::kMaxTimePeriod);
  for (double t : {1e4, 1e6}) {
    sb::Image late = render_master(s, 96, 72, t);
    sb::ImageDiff same = diff2(late, render_master(s, 96, 72, sbrt::phase_time(t, period)));
    EXPECT_EQ(same.max_diff, 0) << "t = " << t << ": " << sb::format_diff(same);
    sb::ImageDiff d = diff2(late, render_float64(s, 96, 72, t));
    std::string row = "stiff moving at t=" + std::to_string(t) + ", raw vs float64 at t";
    check_row(row, "PSNR (dB)", d.psnr, d.psnr, at_least(40.0), Thesis::Passes);
    check_row(row, "share of pixels > 2/255", d.share_over, d.share_over, at_most(0.005),
              Thesis::Passes);
  }
}

// A generated family (the gensuite's seeded scenes: every primitive and material, textures,
// motion, tiny and huge objects): each at 1e-3 and 1e4 against itself at 1, and at times up
// to 1e6 against float64.
TEST(Fidelity, GeneratedScenesAtOtherScalesAndTimes) {
  for (std::uint64_t seed : {3u, 11u, 29u}) {
    sb::Diagnostics diags;
    auto parsed = sb::parse_scene(sb::gen::generate_scene_text(seed), "gen.json", diags);
    ASSERT_TRUE(parsed) << sb::format_diagnostics(diags);
    const int w = 64, h = 48;
    sb::Image at_one = render_master(*parsed, w, h);
    for (double k : {1e-3, 1e4}) {
      sb::ImageDiff d = diff2(render_master(scaled(*parsed, k), w, h), at_one);
      std::string row = "generated seed " + std::to_string(seed) + " x" + std::to_string(k);
      print_row(row, "raw vs raw at x1: share > 2/255", d.share_over, d.share_over, "<= 0.02",
                d.share_over <= 0.02 ? "pass" : "FAIL");
      EXPECT_LE(d.share_over, 0.02) << row << ": " << sb::format_diff(d);
    }
    for (double t : {0.0, 1e6}) {
      sb::ImageDiff d = diff2(render_master(*parsed, w, h, t), render_float64(*parsed, w, h, t));
      std::string row = "generated seed " + std::to_string(seed) + " t=" + std::to_string(t);
      print_row(row, "raw vs float64: share > 2/255", d.share_over, d.share_over, "<= 0.02",
                d.share_over <= 0.02 ? "pass" : "FAIL");
      EXPECT_LE(d.share_over, 0.02) << row << ": " << sb::format_diff(d);
    }
  }
}

}  // namespace
}  // namespace sbst
