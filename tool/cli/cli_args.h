// Arguments several subcommands share: image sizes, cameras and the scene view to render.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"

namespace sb {

// "800x600": both sides 1..8192.
bool parse_size(const std::string& text, int* width, int* height);
// "PX,PY,PZ:TX,TY,TZ" (':' or ',' between the two points): eye position and target.
bool parse_camera(std::string text, CameraView* view);
// The camera to render: --camera when given, else the named --view, else the scene's camera.
// On a bad value returns std::nullopt and says why in *error.
std::optional<CameraView> choose_view(const Scene& scene, const std::string& view,
                                      const std::string& camera, std::string* error);

}  // namespace sb
