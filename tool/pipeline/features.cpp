#include "pipeline/features.h"

namespace sb {

const std::array<FeatureInfo, kFeatureCount>& feature_table() {
  static constexpr std::array<FeatureInfo, kFeatureCount> kTable = {{
      {Feature::kSpheres, "SB_HAS_SPHERES", "spheres"},
      {Feature::kMoving, "SB_HAS_MOVING", "moving_objects"},
      {Feature::kPlanes, "SB_HAS_PLANES", "planes"},
      {Feature::kDiscs, "SB_HAS_DISCS", "discs"},
      {Feature::kTriangles, "SB_HAS_TRIANGLES", "triangles"},
      {Feature::kTorus, "SB_HAS_TORUS", "torus"},
      {Feature::kTextures, "SB_HAS_TEXTURES", "textures"},
      {Feature::kNormalMaps, "SB_HAS_NORMAL_MAPS", "normal_maps"},
      {Feature::kSkyTexture, "SB_HAS_SKY_TEXTURE", "skybox"},
      {Feature::kGlass, "SB_HAS_GLASS", "glass"},
      {Feature::kMetal, "SB_HAS_METAL", "metal"},
      {Feature::kGlow, "SB_HAS_GLOW", "glow"},
      {Feature::kShadows, "SB_SHADOWS", "shadows"},
      // Shadow loops over the static and the moving spheres' casters.
      {Feature::kSphereCasters, "SB_HAS_SPHERE_CASTERS", nullptr},
      {Feature::kGroupedSpheres, "SB_GROUPED_SPHERES", nullptr},
      {Feature::kMovingCasters, "SB_HAS_MOVING_CASTERS", nullptr},
      // The bounded objects are found through a baked BVH (shaders_src/bvh.glsl); the manifest
      // records the choice as its own field, "acceleration".
      {Feature::kBvh, "SB_HAS_BVH", nullptr},
      {Feature::kBvhOrdered, "SB_BVH_ORDERED", nullptr},
      // The glow and normal-map settings can be on (pinned on, or live).
      {Feature::kGlowOn, "SB_GLOW_ON", nullptr},
      {Feature::kNormalMapsOn, "SB_NORMAL_MAPS_ON", nullptr},
      // The variant computes in mediump (its secondary-ray offsets follow fp16's spacing).
      {Feature::kMediump, "SB_MEDIUMP", nullptr},
      // A compiled variant leaves a pixel whose colour is not a number unwritten (discard).
      {Feature::kDiscardNan, "SB_DISCARD_NAN", nullptr},
      // The sphere rows are (P, k), measured from the surface (sb::surface_spheres).
      {Feature::kSurfaceSpheres, "SB_SURFACE_SPHERES", nullptr},
  }};
  // A row out of enum order would give a flag another feature's value.
  static_assert(
      [] {
        for (std::size_t i = 0; i < kFeatureCount; ++i) {
          if (static_cast<std::size_t>(kTable[i].feature) != i) return false;
        }
        return true;
      }(),
      "feature_table() must list the features in enum order");
  return kTable;
}

FeatureFlags FeatureSet::flags() const {
  FeatureFlags out;
  for (const FeatureInfo& f : feature_table()) out[f.flag] = has(f.feature);
  return out;
}

std::vector<std::string> FeatureSet::manifest_names() const {
  std::vector<std::string> out;
  for (const FeatureInfo& f : feature_table()) {
    if (f.manifest != nullptr && has(f.feature)) out.push_back(f.manifest);
  }
  return out;
}

}  // namespace sb
