// Generated scenes for the equivalence suite: a seed gives one random, valid scene
// with every primitive and material kind in the mix, textures, motion, several lights, cameras
// inside and outside objects, coincident and touching objects, tiny and huge objects, tilted
// tori and nested glass. The same seed gives the same scene text on every machine (the
// generator uses its own integer PRNG, not <random>'s implementation-defined distributions).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb::gen {

// Which of the generator's patterns a scene holds, for the suite's summary.
struct SceneTraits {
  std::vector<std::string> patterns;  // "box_on_plane", "nested_glass", "camera_in_glass", ...
};

nlohmann::json generate_scene(std::uint64_t seed, SceneTraits* traits = nullptr);

// The scene as the text of a scene file (two-space indented JSON).
std::string generate_scene_text(std::uint64_t seed, SceneTraits* traits = nullptr);

}  // namespace sb::gen
