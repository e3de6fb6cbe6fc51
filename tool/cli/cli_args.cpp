#include "cli/cli_args.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/fsutil.h"
#include "render/render.h"
#include "runtime/limits.h"
#include "runtime/live_settings.h"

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

namespace {

bool parse_size(const std::string& text, int* width, int* height) {
  char x = 0;
  std::istringstream in(text);
  return (in >> *width >> x >> *height) && x == 'x' && in.eof() && *width > 0 && *height > 0 &&
         *width <= sbrt::kMaxRenderSide && *height <= sbrt::kMaxRenderSide;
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

}  // namespace

void add_frame_options(CLI::App* cmd, FrameArgs* args) {
  cmd->add_option("--size", args->size, "Image size WxH")->capture_default_str();
  auto* view = cmd->add_option("--view", args->view, "A named view of the scene");
  cmd->add_option("--camera", args->camera, "Camera PX,PY,PZ:TX,TY,TZ")->excludes(view);
  cmd->add_option("--time", args->time, "Scene time in seconds")->check(finite_number());
  cmd->add_option("--set", args->sets,
                  "Live setting SETTING=VALUE (" + sbrt::setting_names_text() +
                      "), e.g. shadows=off, depth=3, color_mode=BRB");
}

bool resolve_size(const FrameArgs& args, int* width, int* height, std::string* error) {
  if (parse_size(args.size, width, height)) return true;
  *error = "--size must be WxH with both sides in 1.." + std::to_string(sbrt::kMaxRenderSide) +
           ", e.g. 800x600";
  return false;
}

bool resolve_camera(const FrameArgs& args, CameraView* camera, std::string* error) {
  if (args.camera.empty() || parse_camera(args.camera, camera)) return true;
  *error = kCameraError;
  return false;
}

bool resolve_view(const Scene& scene, const FrameArgs& args, CameraView* view, std::string* error) {
  *view = scene.camera;
  if (!args.view.empty()) {
    const CameraView* named = scene.find_view(args.view);
    if (!named) {
      *error = "the scene has no view \"" + args.view + "\"";
      return false;
    }
    *view = *named;
  }
  if (args.camera.empty()) return true;
  if (!resolve_camera(args, view, error)) return false;
  view->position -= scene.origin;
  view->target -= scene.origin;
  return true;
}

bool resolve_size_and_view(const Scene& scene, const FrameArgs& args, int* width, int* height,
                           CameraView* view, std::string* error) {
  return resolve_size(args, width, height, error) && resolve_view(scene, args, view, error);
}

bool resolve_settings(const FrameArgs& args, std::map<std::string, int>* settings,
                      std::string* error) {
  for (const auto& s : args.sets) {
    // The runtime's parser, so that --set takes what the viewer's --set takes.
    const auto o = sbrt::parse_setting_override(s, error);
    if (!o) return false;
    (*settings)[sbrt::setting_uniform(o->setting)] = o->value;
  }
  return true;
}

}  // namespace sb
