// The baker on every scene the parser accepts: an accepted scene must bake or be refused with
// a diagnostic, never crash or throw. (A bake reads and expands the master shader, about a
// thousand times slower than a parse: fuzz_scene covers the parser alone at speed.)
#include "fuzz/fuzz_support.h"
#include "pipeline/bake.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sb::Diagnostics diags;
  auto scene = sb::parse_scene(sb::fuzz::as_text(data, size), "fuzz.json", diags);
  if (!scene) return 0;
  sb::BakeOptions options{sb::default_shader_dir()};
  sb::bake_scene(*scene, options, diags);
  return 0;
}
