// Arguments several subcommands share: image sizes, cameras and the scene view to render.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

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

// "800x600": both sides 1..8192.
bool parse_size(const std::string& text, int* width, int* height);
inline constexpr const char* kSizeError =
    "--size must be WxH with both sides in 1..8192, e.g. 800x600";
// "PX,PY,PZ:TX,TY,TZ" (':' or ',' between the two points): eye position and target, finite and
// apart (as a scene file's camera must be).
bool parse_camera(std::string text, CameraView* view);
inline constexpr const char* kCameraError =
    "--camera must be PX,PY,PZ:TX,TY,TZ: six finite numbers, the position apart from the target";
// The camera to render: --camera when given, else the named --view, else the scene's camera.
// On a bad value returns std::nullopt and says why in *error.
std::optional<CameraView> choose_view(const Scene& scene, const std::string& view,
                                      const std::string& camera, std::string* error);

}  // namespace sb
