// Which of a manifest's variants a context can run, best first, and why.
//
// The rules: a variant runs only on its own API (desktop OpenGL or OpenGL ES); the context's
// version must reach the variant's ("host": {"version"}), and its GLSL version the variant's
// #version; a core profile cannot run GLSL below 1.40 (GLSL 1.20 is compatibility-only); where
// the driver lists the #version lines it accepts (GL 4.3+), the variant's must be among them;
// every extension the variant needs must be offered. Among the runnable ones the higher
// #version comes first (desktop: glsl330 before glsl120; ES: glsl300es before glsl100es), then
// manifest order.
#ifndef SHADERBAKE_RUNTIME_VARIANT_SELECT_H_
#define SHADERBAKE_RUNTIME_VARIANT_SELECT_H_

#include <string>
#include <vector>

#include "runtime/gl_program.h"
#include "runtime/variant_manifest.h"

namespace sbrt {

struct RankedVariant {
  const ManifestVariant* variant = nullptr;
  std::string why;  // runnable: what of the host it relies on; rejected: what it lacks
};

struct VariantRanking {
  std::vector<RankedVariant> runnable;  // best first
  std::vector<RankedVariant> rejected;  // in manifest order
};

// "OpenGL 2.1, GLSL 1.20", "OpenGL 4.5 core profile, GLSL 4.50",
// "OpenGL ES 2.0, GLSL ES 1.00, fragment highp", or why the strings could not be read.
std::string describe_host(const ContextInfo& info);

// Empty when the context can run the variant, else what it lacks ("needs OpenGL 3.3").
std::string host_lacks(const ManifestVariant& variant, const ContextInfo& info);

// Ranks the candidates (pointers into a VariantManifest) for the context.
VariantRanking rank_variants(const std::vector<const ManifestVariant*>& candidates,
                             const ContextInfo& info);

// The variants of one scene ("" = every variant), in manifest order.
std::vector<const ManifestVariant*> variants_of_scene(const VariantManifest& manifest,
                                                      const std::string& scene);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_VARIANT_SELECT_H_
