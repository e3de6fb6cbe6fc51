// The scene parser and validator (JSON with positions, limits, float32 ranges, names): no
// input may crash, hang or make it throw. fuzz_bake takes the accepted scenes further.
#include "fuzz/fuzz_support.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sb::Diagnostics diags;
  sb::parse_scene(sb::fuzz::as_text(data, size), "fuzz.json", diags);
  return 0;
}
