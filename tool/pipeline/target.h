// The GLSL dialects a variant can be emitted for, and everything a stage needs to know about
// one: the stages ask these traits, never which target it is, so a new target is one row of
// the table in target.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

enum class Target { Glsl120, Glsl330, Glsl100es, Glsl300es };
enum class OptLevel { None, Size, Speed };
// What a variant is compiled with unless the user asks otherwise: the CLI, the variant matrix,
// the CMake function and the report's "ships" column all take it from here. `none` because it
// measured best on llvmpipe and SwiftShader (bench/results/opt_levels.md): the driver inlines
// the master's functions itself; spirv-opt's inlining only grows the text it must compile.
constexpr OptLevel kDefaultOptLevel = OptLevel::None;
enum class Stage { Vertex, Fragment };

// How a fragment shader writes its colour.
enum class FragmentOutput {
  GlFragColor,  // the built-in (GLSL 1.20, ES 1.00); SPIRV-Cross writes gl_FragData[0]
  OutVariable,  // a declared `out vec4` (GLSL 1.30+, ES 3.00)
};

struct TargetInfo {
  Target target;
  const char* name;      // "glsl120": variant names, manifests, the CLI and the CMake function
  const char* platform;  // "GL 2.1": what the report calls the hosts it serves
  // The language: #version and whether it is GLSL ES.
  int version;  // 120
  bool es;
  // The oldest context that runs it.
  const char* api;  // "opengl" or "gles"
  int api_major, api_minor;
  // Constant arrays exist; without them (ES 1.00) the baker writes scene tables as functions.
  bool constant_arrays;
  // Local arrays may be indexed by any expression. Without it (Appendix A) only by constants
  // and loop indices: at `--opt none` the master's loops stay loops (SPIRV-Cross writes them
  // back and the fix-ups make them canonical); at the levels whose passes rewrite loops into SSA
  // form, the loops the master marks SB_UNROLL are unrolled so that every index is constant
  // (optimize.h, unrolls_loops).
  bool dynamic_indexing;
  // Any loop shape. Without it (Appendix A) the fix-ups rewrite what SPIRV-Cross emits into
  // `for (int i = C; i < C; i++)` form and refuse what they cannot.
  bool general_loops;
  // Validation runs glslang under the ES 1.00 Appendix A resource limits.
  bool appendix_a_limits;
  FragmentOutput fragment_output;
  // The fragment shader declares its precision: highp where GL_FRAGMENT_PRECISION_HIGH says
  // the host has it, else mediump.
  bool precision_block;
  // Hosts may lack highp in fragment shaders (ES 1.00; ES 3.00 requires it): the report also
  // measures the variant compiled mediump, which is what such a host shows.
  bool mediump_hosts;
  // The extension a host needs to sample a float (RGBA32F) data texture; "" where the version
  // has them (GL 3.0, ES 3.00). The manifest lists it for variants whose geometry is a texture.
  const char* float_texture_extension;
};

const TargetInfo& target_info(Target t);
std::optional<Target> target_from_name(std::string_view name);
// Every target, in the table's order.
const std::vector<Target>& all_targets();
// "glsl120, glsl330, glsl100es or glsl300es", for messages listing what is accepted.
std::string target_names_text();

// Every --opt level, in the order the CLI lists them (none, size, speed).
const std::vector<OptLevel>& all_opt_levels();
std::optional<OptLevel> opt_level_from_name(std::string_view name);
std::string_view opt_level_name(OptLevel level);
// "none, size or speed", for messages listing what is accepted.
std::string opt_level_names_text();

inline const char* stage_name(Stage s) {
  return s == Stage::Vertex ? "vertex" : "fragment";
}

}  // namespace sb
