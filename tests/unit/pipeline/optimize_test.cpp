// The optimiser's exactness guard (tool/pipeline/optimize.h): float arithmetic is marked
// NoContraction while spirv-opt runs, so its folding rules keep the source's order of
// operations, and the marks are gone again from what SPIRV-Cross sees.
#include "pipeline/optimize.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <thread>
#include <vector>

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

// The optimiser's results are shared between requests for the same module and pass list,
// including requests made at the same moment on other threads: each gets the words a lone run
// gives, and a different pass list (another level) is not served another level's result.
TEST(OptimizeMemo, SameModuleFromManyThreadsGetsTheSameWords) {
  SpirvModule m = compile(
      "float a = 1.0; if (u > 0.5) a = 3.0; for (int i = 0; i < 4; ++i) a += u * float(i);"
      "o = vec4(a, a * a, 0, 1);");
  std::vector<std::optional<SpirvModule>> results(8);
  {
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < results.size(); ++i) {
      threads.emplace_back([&, i] {
        Diagnostics diags;
        results[i] =
            optimize_spirv(m, Target::Glsl330, i % 2 ? OptLevel::Speed : OptLevel::Size, diags);
      });
    }
    for (auto& t : threads) t.join();
  }
  Diagnostics diags;
  auto speed = optimize_spirv(m, Target::Glsl330, OptLevel::Speed, diags);
  auto size = optimize_spirv(m, Target::Glsl330, OptLevel::Size, diags);
  ASSERT_TRUE(speed && size) << format_diagnostics(diags);
  EXPECT_NE(speed->words, size->words);  // --if-conversion made the `if` a select
  for (std::size_t i = 0; i < results.size(); ++i) {
    ASSERT_TRUE(results[i]);
    EXPECT_EQ(results[i]->words, (i % 2 ? speed : size)->words) << i;
  }
}

// A module spirv-opt rejects reports its errors to every request, not only the first.
TEST(OptimizeMemo, FailuresAreReportedToEveryRequest) {
  SpirvModule broken = compile("o = vec4(u);");
  broken.words.resize(broken.words.size() / 2);  // cut in the middle of the functions
  for (int i = 0; i < 2; ++i) {
    Diagnostics diags;
    EXPECT_FALSE(optimize_spirv(broken, Target::Glsl330, OptLevel::Speed, diags));
    EXPECT_TRUE(diags.has_errors()) << i;
  }
}

}  // namespace
}  // namespace sb
