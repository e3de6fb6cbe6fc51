// The optimiser's exactness guard (tool/pipeline/optimize.h): float arithmetic is marked
// NoContraction while spirv-opt runs, so its folding rules keep the source's order of
// operations, and the marks are gone again from what SPIRV-Cross sees.
#include "pipeline/optimize.h"

#include <gtest/gtest.h>

#include <string>

#include "pipeline/spirv_compile.h"

namespace sb {
namespace {

SpirvModule compile(const std::string& body) {
  SourceText src;
  src.lines.push_back(
      {"#version 450\nlayout(location = 0) out vec4 o;\n"
       "layout(location = 0) uniform float u;\nvoid main() {\n" +
           body + "\n}\n",
       {}});
  Diagnostics diags;
  auto module = compile_to_spirv(src, Stage::Fragment, {}, diags);
  EXPECT_TRUE(module) << format_diagnostics(diags);
  return module ? *module : SpirvModule{};
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

TEST(OptimizeGuard, MarksEveryFloatOperationAndStripsTheMarksAgain) {
  SpirvModule m = compile("float a = u * 2.0 + 1.0; o = vec4(a - u * u, -a, a / u, 1.0);");
  std::vector<std::uint32_t> marked = mark_float_arithmetic_exact(m.words);
  SpirvModule marked_module{marked};
  std::string text = disassemble_spirv(marked_module);
  // u*2, +1, u*u, a-(u*u), -a, a/u: six float results.
  EXPECT_EQ(count(text, "NoContraction"), 6) << text;
  EXPECT_EQ(strip_no_contraction(marked), m.words);
}

TEST(OptimizeGuard, FoldingKeepsTheSourcesOrderOfOperations) {
  // Unguarded, spirv-opt folds (u * 2) * 3 into u * 6, which rounds differently.
  SpirvModule m = compile("o = vec4((u * 2.0) * 3.0);");
  Diagnostics diags;
  auto optimized = optimize_spirv(m, Target::Glsl330, OptLevel::Speed, diags);
  ASSERT_TRUE(optimized) << format_diagnostics(diags);
  std::string text = disassemble_spirv(*optimized);
  EXPECT_EQ(count(text, "OpFMul"), 2) << text;
  EXPECT_EQ(count(text, "NoContraction"), 0) << text;
}

}  // namespace
}  // namespace sb
