// The runtime's manifest loader (what an application runs on a variant directory it was
// given): fuzzed manifest.json beside the files a real build writes.
#include <fstream>
#include <vector>

#include "fuzz/fuzz_support.h"
#include "runtime/variant_manifest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto dir = sb::fuzz::scratch_dir() / "variants";
  static const bool ready = [&] {
    std::filesystem::create_directories(dir / "textures");
    for (const char* f : {"lite-glsl330.frag", "lite-glsl330.vert", "textures/checker-64x64.png"}) {
      std::ofstream(dir / f) << "x";
    }
    return true;
  }();
  (void)ready;
  std::ofstream(dir / "manifest.json", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  std::vector<std::string> errors;
  sbrt::load_variant_manifest(dir, &errors, sbrt::ManifestCheck{true});
  return 0;
}
