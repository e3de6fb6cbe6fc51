// Helpers of the scale and time fidelity tests (issue 29) and the whole-render stability tests:
// a scene with every length multiplied by k, and its renders through the raw float32 master and
// the float64 reference.
#pragma once

#include <string>

#include "core/image.h"
#include "pipeline/bake.h"
#include "reference/reference.h"
#include "scene/scene.h"

namespace sbst {

// The scene with every length (positions, radii, sizes, motions, glow extents, the camera and
// its views, the lights) multiplied by k, in double: the same scene in other units.
sb::Scene scaled(const sb::Scene& scene, double k);

sb::Scene load_scene_file(const std::string& path);
// variants/NAME.json
sb::Scene load_shipped(const std::string& name);
// tests/data/stiff/NAME.json
sb::Scene load_stiff(const std::string& name);

// `baked` drawn on OSMesa from `view` (a black image, and a failure, when it does not render);
// *frame_ms gets the median time of `frames` more frames.
sb::Image render_baked(const sb::Scene& scene, const sb::BakedShader& baked,
                       const sb::CameraView& view, int w, int h, double time = 0.0, int frames = 0,
                       double* frame_ms = nullptr);

// The raw master (bake, then OSMesa) and the float64 reference, at the scene's camera.
sb::Image render_master(const sb::Scene& scene, int w, int h, double time = 0.0);
sb::Image render_float64(const sb::Scene& scene, int w, int h, double time = 0.0);

// a against b: PSNR and the share of pixels with a channel over 2/255 (the stiff bound's
// threshold).
sb::ImageDiff diff2(const sb::Image& a, const sb::Image& b);

}  // namespace sbst
