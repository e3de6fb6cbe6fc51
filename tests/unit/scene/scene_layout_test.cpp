// The scene layout, which the baker prints and the float64 reference traces: the order of the
// rows (the shadow loops rely on casters coming first), boxes as triangles, the glow rows, the
// trace bound, and the feature table that names the baker's flags for the shader and the
// manifest.
#include "scene/scene_layout.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/diagnostics.h"
#include "pipeline/features.h"
#include "runtime/live_settings.h"

namespace sb {
namespace {

// Two emissive spheres around two casters, one of them moving, an emissive moving sphere, a
// box and a triangle; `settings` is the scene's "settings" object.
Scene mixed_scene(const std::string& settings) {
  const std::string text = R"({
  "name": "mixed",
  "camera": {"position": [0, 2, 10], "target": [0, 0, 0]},
  "origin": "world",
  "settings": )" + settings +
                           R"(,
  "materials": {
    "sun": {"type": "emissive", "glow": {"color": [1, 0.5, 0.25], "extent": 3}},
    "glass": {"type": "glass"},
    "red": {"type": "diffuse", "color": [1, 0, 0]}
  },
  "lights": [{"position": [0, 5, 0]}],
  "objects": [
    {"type": "sphere", "centre": [0, 9, 0], "radius": 2, "material": "sun"},
    {"type": "sphere", "centre": [1, 0, 0], "radius": 1, "material": "red"},
    {"type": "sphere", "centre": [0, 4, 0], "radius": 0.5, "material": "sun",
     "motion": {"type": "bob", "amplitude": 1, "period": 2}},
    {"type": "sphere", "centre": [2, 0, 0], "radius": 0.25, "material": "glass",
     "motion": {"type": "bob", "amplitude": 1, "period": 4}},
    {"type": "box", "centre": [0, 0, -3], "size": [1, 2, 3], "material": "red"},
    {"type": "sphere", "centre": [3, 0, 0], "radius": 1, "material": "glass"},
    {"type": "triangle", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "material": "glass"}
  ]
})";
  Diagnostics diags;
  auto scene = parse_scene(text, "mixed.json", diags);
  EXPECT_TRUE(scene) << format_diagnostics(diags);
  return scene ? *scene : Scene{};
}

const char* kPinned = R"({"max_depth": {"value": 3}, "glow": {"value": false}})";
const char* kLive = R"({"max_depth": {"value": 3, "mode": "live"}, "glow": {"value": true}})";

TEST(SceneLayoutTest, CastersComeBeforeEmissivesInSceneOrder) {
  const Scene scene = mixed_scene(kPinned);
  const SceneLayout layout = layout_scene(scene);
  ASSERT_EQ(layout.spheres.size(), 3u);
  EXPECT_EQ(layout.sphere_casters, 2u);
  // The casters (red, then glass) in scene order, then the sun that came first in the file.
  EXPECT_EQ(layout.spheres[0].sphere, glm::dvec4(1, 0, 0, 1));
  EXPECT_EQ(layout.spheres[1].sphere, glm::dvec4(3, 0, 0, 1));
  EXPECT_EQ(layout.spheres[2].sphere, glm::dvec4(0, 9, 0, 2));
  // Each row keeps the line of the object it came from, for the source map.
  EXPECT_EQ(layout.spheres[2].loc.line, scene.objects[0].loc.line);
  EXPECT_LT(layout.spheres[0].loc.line, layout.spheres[1].loc.line);

  ASSERT_EQ(layout.moving.size(), 2u);
  EXPECT_EQ(layout.moving_casters, 1u);
  EXPECT_EQ(layout.moving[0].base.w, 0.25);  // the glass sphere, although it came second
  EXPECT_EQ(layout.moving[1].base.w, 0.5);
}

TEST(SceneLayoutTest, BoxesBecomeTheirTrianglesInSceneOrder) {
  const Scene scene = mixed_scene(kPinned);
  const SceneLayout layout = layout_scene(scene);
  ASSERT_EQ(layout.triangles.size(), 13u);
  const auto box = box_triangles(scene.objects[4]);
  for (std::size_t i = 0; i < box.size(); ++i) {
    EXPECT_EQ(layout.triangles[i].v0, box[i][0]);
    EXPECT_EQ(layout.triangles[i].e1, box[i][1] - box[i][0]);
    EXPECT_EQ(layout.triangles[i].e2, box[i][2] - box[i][0]);
    EXPECT_EQ(layout.triangles[i].loc.line, scene.objects[4].loc.line);
  }
  EXPECT_EQ(layout.triangles[12].e2, glm::dvec3(0, 1, 0));
}

TEST(SceneLayoutTest, GlowRowsOnlyWhereGlowCanBeOn) {
  EXPECT_TRUE(layout_scene(mixed_scene(kPinned)).glows.empty());
  const SceneLayout live = layout_scene(mixed_scene(kLive));
  // The static sun only: moving spheres have no halo.
  ASSERT_EQ(live.glows.size(), 1u);
  EXPECT_EQ(live.glows[0].sphere, glm::dvec4(0, 9, 0, 2));
  EXPECT_EQ(live.glows[0].color, glm::dvec4(1, 0.5, 0.25, 3));
}

TEST(SceneLayoutTest, TraceStepsCoverEveryGlassSplit) {
  // Pinned depth 3 with glass: a ray tree of 2^3 - 1 segments.
  SceneLayout pinned = layout_scene(mixed_scene(kPinned));
  EXPECT_EQ(pinned.max_depth, 3);
  EXPECT_EQ(pinned.stack_size, 2);  // levels 2 and 3 may wait
  EXPECT_EQ(pinned.trace_steps, 7);
  // A live depth can be raised to the runtime's limit, 8, so the stack is sized for it...
  SceneLayout live = layout_scene(mixed_scene(kLive));
  EXPECT_EQ(live.max_depth, 8);
  EXPECT_EQ(live.stack_size, 7);
  EXPECT_EQ(live.trace_steps, 255);
  // ...or to the scene's "max".
  SceneLayout capped = layout_scene(mixed_scene(
      R"({"max_depth": {"value": 3, "mode": "live", "max": 5}, "glow": {"value": true}})"));
  EXPECT_EQ(capped.max_depth, 5);
  EXPECT_EQ(capped.stack_size, 4);
  EXPECT_EQ(capped.trace_steps, 31);
  EXPECT_EQ(depth_override_error(mixed_scene(kLive), {{"cfg_depth", 8}}), "");
  EXPECT_EQ(
      depth_override_error(mixed_scene(R"({"max_depth": {"value": 3, "mode": "live", "max": 5}})"),
                           {{"cfg_depth", 6}}),
      "depth 6 is deeper than scene \"mixed\" allows: its max_depth has \"max\": 5");
  // Depth 1 traces primary rays only; the stack keeps one (unused) entry.
  SceneLayout one = layout_scene(mixed_scene(R"({"max_depth": {"value": 1}})"));
  EXPECT_EQ(one.stack_size, 1);
  EXPECT_EQ(one.trace_steps, 1);
  // Without glass no surface splits a ray: one segment per level.
  Scene no_glass = mixed_scene(kPinned);
  for (Material& m : no_glass.materials) {
    if (m.kind == MaterialKind::Glass) m.kind = MaterialKind::Mirror;
  }
  EXPECT_EQ(layout_scene(no_glass).trace_steps, 3);
}

TEST(SceneLayoutTest, BasisIsOrthonormalForEveryAxis) {
  for (glm::dvec3 n : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(1, 0, 0),
                       glm::normalize(glm::dvec3(0.3, 1, 0.2))}) {
    glm::dvec3 u, v;
    orthonormal_basis(n, &u, &v);
    EXPECT_NEAR(glm::length(u), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(u, n), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(v, n), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(u, v), 0.0, 1e-12);
  }
}

TEST(FeatureTableTest, NamesAreUniqueAndEveryFlagReachesThePreprocessor) {
  std::set<std::string> flags, manifest;
  for (const FeatureInfo& f : feature_table()) {
    EXPECT_TRUE(flags.insert(f.flag).second) << f.flag;
    if (f.manifest != nullptr) {
      EXPECT_TRUE(manifest.insert(f.manifest).second) << f.manifest;
    }
  }
  FeatureSet set;
  set.set(Feature::kGlass, true);
  set.set(Feature::kShadows, true);
  set.set(Feature::kMediump, true);
  const FeatureFlags defined = set.flags();
  EXPECT_EQ(defined.size(), kFeatureCount);
  EXPECT_TRUE(defined.at("SB_HAS_GLASS"));
  EXPECT_FALSE(defined.at("SB_HAS_METAL"));
  // Only the listed features reach the manifest, in the table's order.
  EXPECT_EQ(set.manifest_names(), (std::vector<std::string>{"glass", "shadows"}));
}

}  // namespace
}  // namespace sb
