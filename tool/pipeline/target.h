// The GLSL dialects a variant can be emitted for.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sb {

enum class Target { Glsl120, Glsl330, Glsl100es, Glsl300es };
enum class OptLevel { None, Size, Speed };
enum class Stage { Vertex, Fragment };

struct TargetInfo {
  Target target;
  const char* name;  // "glsl120"
  int version;       // 120
  bool es;
  const char* api;           // "opengl" or "gles"
  int api_major, api_minor;  // the oldest context that runs it
};

const TargetInfo& target_info(Target t);
std::optional<Target> target_from_name(std::string_view name);
const std::vector<Target>& all_targets();

std::optional<OptLevel> opt_level_from_name(std::string_view name);
std::string_view opt_level_name(OptLevel level);

inline const char* stage_name(Stage s) {
  return s == Stage::Vertex ? "vertex" : "fragment";
}

}  // namespace sb
