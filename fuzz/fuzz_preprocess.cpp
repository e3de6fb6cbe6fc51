// The preprocessor on a shader file of fuzzed text, in a folder holding one include file:
// #if expressions, #include (confinement included) and the conditional stack.
#include <fstream>

#include "fuzz/fuzz_support.h"
#include "pipeline/preprocess.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto dir = sb::fuzz::scratch_dir() / "shader";
  static const bool ready = [&] {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "inc.glsl") << "#if SB_A\nfloat a;\n#endif\n";
    return true;
  }();
  (void)ready;
  std::ofstream(dir / "main.frag", std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  const sb::FeatureFlags flags{{"SB_A", true}, {"SB_B", false}};
  const sb::VirtualInclude generated = [](const std::string& name) {
    std::optional<std::vector<sb::SourceLine>> lines;
    if (name == "scene") lines = std::vector<sb::SourceLine>{sb::SourceLine{"float s;", {}}};
    return lines;
  };
  sb::Diagnostics diags;
  sb::preprocess(dir / "main.frag", flags, generated, diags);
  return 0;
}
