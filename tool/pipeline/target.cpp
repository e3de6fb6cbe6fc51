#include "pipeline/target.h"

namespace sb {
namespace {

const TargetInfo kTargets[] = {
    {Target::Glsl120, "glsl120", 120, false, "opengl", 2, 1},
    {Target::Glsl330, "glsl330", 330, false, "opengl", 3, 3},
    {Target::Glsl100es, "glsl100es", 100, true, "gles", 2, 0},
    {Target::Glsl300es, "glsl300es", 300, true, "gles", 3, 0},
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
  static const std::vector<Target> kAll = {Target::Glsl120, Target::Glsl330, Target::Glsl100es,
                                           Target::Glsl300es};
  return kAll;
}

std::optional<OptLevel> opt_level_from_name(std::string_view name) {
  if (name == "none") return OptLevel::None;
  if (name == "size") return OptLevel::Size;
  if (name == "speed") return OptLevel::Speed;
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
  return "speed";
}

}  // namespace sb
