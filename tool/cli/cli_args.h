// Arguments several subcommands share: what frame of a scene to draw (size, camera, time, live
// settings), as `render` and `reference` take it. Each resolve_* returns false and says why in
// *error on a bad value, with the message the user sees.
#pragma once

#include <CLI/CLI.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace sb {

// An output option's check, run while the arguments are parsed so that a refused output (a
// directory, a device, a missing folder: see check_output_file) stops the command before it
// writes anything. `sidecars` are suffixes of files written beside it ("OUT.map.json").
CLI::Validator output_file(std::vector<std::string> sidecars = {});
// The same for an output directory (created when missing).
CLI::Validator output_dir();

// A number option that must be finite (--time): "nan" and "inf" parse as doubles.
CLI::Validator finite_number();

inline constexpr const char* kCameraError =
    "--camera must be PX,PY,PZ:TX,TY,TZ: six finite numbers, the position apart from the target";

// `compile` and `build`: --minify (pipeline/minify.h says what it does).
inline constexpr const char* kMinifyHelp =
    "Minified output for the web: no comments or spare whitespace, locals renamed (uniforms, "
    "attributes and varyings keep their names)";

struct FrameArgs {
  std::string size = "800x600";
  std::string view;
  std::string camera;
  double time = 0.0;
  std::vector<std::string> sets;  // "shadows=off", "depth=3"
};

// Registers --size, --view, --camera, --time and --set, in that order.
void add_frame_options(CLI::App* cmd, FrameArgs* args);

// --size: "800x600", both sides 1..kMaxRenderSide (runtime/limits.h).
bool resolve_size(const FrameArgs& args, int* width, int* height, std::string* error);
// --camera, "PX,PY,PZ:TX,TY,TZ" (':' or ',' between the two points), in world coordinates as
// the scene file writes them. Leaves *camera alone when --camera is not given.
bool resolve_camera(const FrameArgs& args, CameraView* camera, std::string* error);
// The camera to render: --camera when given, else the named --view, else the scene's camera;
// in the loaded scene's coordinates (measured from its origin, see set_origin).
bool resolve_view(const Scene& scene, const FrameArgs& args, CameraView* view, std::string* error);
// resolve_size, then resolve_view.
bool resolve_size_and_view(const Scene& scene, const FrameArgs& args, int* width, int* height,
                           CameraView* view, std::string* error);
// Every --set into *settings (uniform name -> value).
bool resolve_settings(const FrameArgs& args, std::map<std::string, int>* settings,
                      std::string* error);

}  // namespace sb
