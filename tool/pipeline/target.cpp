#include "pipeline/target.h"

namespace sb {
namespace {

// One row per target, in the enum's order. GLSL ES 1.00 is the odd one: its Appendix A
// removes constant arrays, loops of any shape and dynamic indexing.
const TargetInfo kTargets[] = {
    {.target = Target::Glsl120,
     .name = "glsl120",
     .platform = "GL 2.1",
     .version = 120,
     .es = false,
     .api = "opengl",
     .api_major = 2,
     .api_minor = 1,
     .constant_arrays = true,
     .dynamic_indexing = true,
     .general_loops = true,
     .appendix_a_limits = false,
     .fragment_output = FragmentOutput::GlFragColor,
     .precision_block = false,
     .mediump_hosts = false,
     .float_texture_extension = "GL_ARB_texture_float"},
    {.target = Target::Glsl330,
     .name = "glsl330",
     .platform = "GL 3.3",
     .version = 330,
     .es = false,
     .api = "opengl",
     .api_major = 3,
     .api_minor = 3,
     .constant_arrays = true,
     .dynamic_indexing = true,
     .general_loops = true,
     .appendix_a_limits = false,
     .fragment_output = FragmentOutput::OutVariable,
     .precision_block = false,
     .mediump_hosts = false,
     .float_texture_extension = ""},
    {.target = Target::Glsl100es,
     .name = "glsl100es",
     .platform = "WebGL 1 / GLES 2",
     .version = 100,
     .es = true,
     .api = "gles",
     .api_major = 2,
     .api_minor = 0,
     .constant_arrays = false,
     .dynamic_indexing = false,
     .general_loops = false,
     .appendix_a_limits = true,
     .fragment_output = FragmentOutput::GlFragColor,
     .precision_block = true,
     .mediump_hosts = true,
     .float_texture_extension = "GL_OES_texture_float"},
    {.target = Target::Glsl300es,
     .name = "glsl300es",
     .platform = "WebGL 2 / GLES 3",
     .version = 300,
     .es = true,
     .api = "gles",
     .api_major = 3,
     .api_minor = 0,
     .constant_arrays = true,
     .dynamic_indexing = true,
     .general_loops = true,
     .appendix_a_limits = false,
     .fragment_output = FragmentOutput::OutVariable,
     .precision_block = true,
     .mediump_hosts = false,
     .float_texture_extension = ""},
};

}  // namespace

const TargetInfo& target_info(Target t) {
  return kTargets[static_cast<int>(t)];
}

std::optional<Target> target_from_name(std::string_view name) {
  for (const auto& t : kTargets) {
    if (name == t.name) return t.target;
  }
  return std::nullopt;
}

const std::vector<Target>& all_targets() {
  static const std::vector<Target> kAll = [] {
    std::vector<Target> all;
    for (const auto& t : kTargets) all.push_back(t.target);
    return all;
  }();
  return kAll;
}

namespace {

// "a, b or c".
std::string or_list(const std::vector<std::string_view>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += names[i];
  }
  return text;
}

}  // namespace

std::string target_names_text() {
  std::vector<std::string_view> names;
  for (const auto& t : kTargets) names.push_back(t.name);
  return or_list(names);
}

const std::vector<OptLevel>& all_opt_levels() {
  static const std::vector<OptLevel> kAll = {OptLevel::None, OptLevel::Size, OptLevel::Speed};
  return kAll;
}

std::optional<OptLevel> opt_level_from_name(std::string_view name) {
  for (OptLevel level : all_opt_levels()) {
    if (name == opt_level_name(level)) return level;
  }
  return std::nullopt;
}

std::string_view opt_level_name(OptLevel level) {
  switch (level) {
    case OptLevel::None:
      return "none";
    case OptLevel::Size:
      return "size";
    case OptLevel::Speed:
      return "speed";
  }
  return "none";
}

std::string opt_level_names_text() {
  std::vector<std::string_view> names;
  for (OptLevel level : all_opt_levels()) names.push_back(opt_level_name(level));
  return or_list(names);
}

}  // namespace sb
