#include "cli/cli_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/fsutil.h"

namespace sb {

CLI::Validator output_file(std::vector<std::string> sidecars) {
  return CLI::Validator(
      [sidecars](std::string& path) {
        std::string error;
        if (!check_output_file(path, &error)) return error;
        for (const auto& suffix : sidecars) {
          if (!check_output_file(path + suffix, &error)) return error;
        }
        return std::string();
      },
      "OUTPUT");
}

CLI::Validator output_dir() {
  return CLI::Validator(
      [](std::string& path) {
        std::string error;
        return check_output_dir(path, &error) ? std::string() : error;
      },
      "DIR");
}

CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return std::isfinite(v) && end != text.c_str() && *end == '\0'
                   ? std::string()
                   : "must be a finite number, got \"" + text + "\"";
      },
      "NUMBER");
}

bool parse_size(const std::string& text, int* width, int* height) {
  char x = 0;
  std::istringstream in(text);
  return (in >> *width >> x >> *height) && x == 'x' && in.eof() && *width > 0 && *height > 0 &&
         *width <= 8192 && *height <= 8192;
}

bool parse_camera(std::string text, CameraView* view) {
  std::replace(text.begin(), text.end(), ':', ',');
  std::istringstream in(text);
  double v[6];
  char comma = 0;
  for (int i = 0; i < 6; ++i) {
    if (!(in >> v[i])) return false;
    if (i < 5 && !(in >> comma && comma == ',')) return false;
  }
  for (double x : v) {
    if (!std::isfinite(x)) return false;
  }
  view->position = {v[0], v[1], v[2]};
  view->target = {v[3], v[4], v[5]};
  return (in >> std::ws).eof() && glm::length(view->target - view->position) >= 1e-9;
}

std::optional<CameraView> choose_view(const Scene& scene, const std::string& view,
                                      const std::string& camera, std::string* error) {
  CameraView chosen = scene.camera;
  if (!view.empty()) {
    const CameraView* v = scene.find_view(view);
    if (!v) {
      *error = "the scene has no view \"" + view + "\"";
      return std::nullopt;
    }
    chosen = *v;
  }
  if (!camera.empty()) {
    if (!parse_camera(camera, &chosen)) {
      *error = kCameraError;
      return std::nullopt;
    }
    // --camera is given in world coordinates, as the scene file writes them; the loaded scene
    // is measured from its origin (see set_origin).
    chosen.position -= scene.origin;
    chosen.target -= scene.origin;
  }
  return chosen;
}

}  // namespace sb
