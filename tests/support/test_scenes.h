// Scene texts several tests start from.
#pragma once

#include <string>

namespace sb_test {

// One diffuse sphere under one light. Tests change one thing on one line of it, so expected
// positions are easy to check by eye: line 7 is the sphere, column 55 its radius.
inline const std::string kMinimalScene = R"({
  "name": "t",
  "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
  "materials": {"m": {"type": "diffuse"}},
  "lights": [{"position": [0, 5, 0]}],
  "objects": [
    {"type": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "m"}
  ]
})";

}  // namespace sb_test
