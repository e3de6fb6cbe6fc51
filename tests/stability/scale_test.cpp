// Fidelity across units (issue 29): the same scene in millimetres, metres or kilometres is the
// same picture. Truths that do not come from the tracer's own rules: the scene at k against
// itself at k = 1 (both float32), a huge ground sphere against a plane, and shadows where the
// geometry puts them; beside them the float64 reference at every k.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fidelity.h"
#include "gensuite/scene_gen.h"
#include "probe.h"

namespace sbst {
namespace {

const std::vector<double> kScales = {1e-3, 1e-2, 0.1, 10.0, 100.0, 1e3, 3e3, 1e4};

std::string scale_name(double k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", k);
  return buf;
}

// Every k: >= 40 dB against float64 and at most 0.5% of pixels over 2/255 against the same
// scene at k = 1 (float32 both), and within the stiff bound of float64 too.
void check_scales(const std::string& name, const sb::Scene& base, const std::vector<double>& ks,
                  int w, int h) {
  sb::Image at_one = render_master(base, w, h);
  for (double k : ks) {
    sb::Scene s = scaled(base, k);
    sb::Image img = render_master(s, w, h);
    sb::ImageDiff vs_ref = diff2(img, render_float64(s, w, h));
    sb::ImageDiff vs_one = diff2(img, at_one);
    if (std::getenv("SB_STABILITY_IMAGES")) {
      std::string stem = "/tmp/fidelity-" + name.substr(name.rfind(' ') + 1) + "-" + scale_name(k);
      sb::write_png_atomic(stem + ".png", img, nullptr);
      sb::write_png_atomic(stem + "-ref.png", render_float64(s, w, h), nullptr);
    }
    std::string row =
        name + " x" + scale_name(k) + ", " + std::to_string(w) + "x" + std::to_string(h);
    print_row(row, "raw vs float64: PSNR (dB)", vs_ref.psnr, vs_ref.psnr, ">= 40",
              vs_ref.psnr >= 40.0 ? "pass" : "FAIL");
    print_row(row, "raw vs float64: share > 2/255", vs_ref.share_over, vs_ref.share_over,
              "<= 0.005", vs_ref.share_over <= 0.005 ? "pass" : "FAIL");
    print_row(row, "raw vs raw at x1: share > 2/255", vs_one.share_over, vs_one.share_over,
              "<= 0.005", vs_one.share_over <= 0.005 ? "pass" : "FAIL");
    EXPECT_GE(vs_ref.psnr, 40.0) << row << ": " << sb::format_diff(vs_ref);
    EXPECT_LE(vs_ref.share_over, 0.005) << row << ": " << sb::format_diff(vs_ref);
    EXPECT_LE(vs_one.share_over, 0.005) << row << " vs x1: " << sb::format_diff(vs_one);
  }
}

TEST(Fidelity, TorusAtEveryScale) {
  check_scales("stiff scale_torus", load_stiff("scale_torus"), kScales, 96, 72);
}

TEST(Fidelity, MixedLayoutAtExtremeScales) {
  check_scales("stiff scale_mixed", load_stiff("scale_mixed"), {1e-3, 1e4}, 96, 72);
}

// docs/fidelity.md's envelope: coordinates, measured from the default camera, within about 1e3
// times the size of the objects they hold. The mixed layout's camera moved back along its line
// of sight to 1e3 (unit-sized box, spheres and torus, 1e3 to 6.7e3 times their sizes away), its
// field of view narrowed to keep the framing: within the stiff bound of float64. At 1e4 the row
// is printed, not asserted: the edge the docs' "about" leaves open.
TEST(Fidelity, ObjectsAThousandTimesTheirSizeFromTheCamera) {
  for (double distance : {1e3, 1e4}) {
    sb::Scene s = load_stiff("scale_mixed");
    sb::CameraView& c = s.camera;
    const double near = glm::length(c.position - c.target);
    c.position = c.target + (c.position - c.target) * (distance / near);
    const double half = std::tan(glm::radians(c.fov_y_deg) / 2.0) * near / distance;
    c.fov_y_deg = glm::degrees(2.0 * std::atan(half));
    const sb::ImageDiff d = diff2(render_master(s, 96, 72), render_float64(s, 96, 72));
    const bool asserted = distance == 1e3;
    const std::string row = "stiff scale_mixed, camera " + scale_name(distance) + " away, 96x72";
    auto verdict = [&](bool pass) { return !asserted ? "measured" : pass ? "pass" : "FAIL"; };
    print_row(row, "raw vs float64: PSNR (dB)", d.psnr, d.psnr, ">= 40", verdict(d.psnr >= 40.0));
    print_row(row, "raw vs float64: share > 2/255", d.share_over, d.share_over, "<= 0.005",
              verdict(d.share_over <= 0.005));
    if (!asserted) continue;
    EXPECT_GE(d.psnr, 40.0) << row << ": " << sb::format_diff(d);
    EXPECT_LE(d.share_over, 0.005) << row << ": " << sb::format_diff(d);
  }
}
}  // namespace
}  // namespace sbst
