// The feature flags, in one table: what the baker decides about a scene (which primitives,
// materials and settings it uses), the name the master shader's `#if`s test, and the name the
// manifest lists among a variant's kept features. The baker sets features by enum, so a flag
// cannot be misspelt; the preprocessor rejects any `#if` name that is not in this table.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/preprocess.h"

namespace sb {

enum class Feature {
  // Listed in the manifest, in this order.
  kSpheres,
  kMoving,
  kPlanes,
  kDiscs,
  kTriangles,
  kTorus,
  kTextures,
  kNormalMaps,
  kSkyTexture,
  kGlass,
  kMetal,
  kGlow,
  kShadows,
  // The shader's own: how the scene loops are laid out, and settings the baker resolves.
  kSphereCasters,
  kGroupedSpheres,
  kMovingCasters,
  kBvh,
  kBvhOrdered,
  kGlowOn,
  kNormalMapsOn,
  kMediump,
  kDiscardNan,
  kSurfaceSpheres,
};

struct FeatureInfo {
  Feature feature;
  const char* flag;      // the preprocessor's name: "SB_HAS_GLASS"
  const char* manifest;  // the manifest's name ("glass"), or nullptr when it is not listed
};

constexpr std::size_t kFeatureCount = static_cast<std::size_t>(Feature::kSurfaceSpheres) + 1;

// Every feature, in enum order.
const std::array<FeatureInfo, kFeatureCount>& feature_table();

// Which features a baked scene has; every one is either on or off.
class FeatureSet {
 public:
  void set(Feature f, bool on) { on_[static_cast<std::size_t>(f)] = on; }
  bool has(Feature f) const { return on_[static_cast<std::size_t>(f)]; }
  // Every flag by its preprocessor name, for the master's `#if`s.
  FeatureFlags flags() const;
  // The manifest names of the features that are on, in table order.
  std::vector<std::string> manifest_names() const;

 private:
  std::array<bool, kFeatureCount> on_{};
};

}  // namespace sb
