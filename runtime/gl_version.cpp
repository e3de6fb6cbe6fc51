#include "runtime/gl_version.h"

#include <algorithm>
#include <charconv>

namespace sbrt {
namespace {

bool consume_prefix(std::string_view* s, std::string_view prefix) {
  if (!s->starts_with(prefix)) return false;
  s->remove_prefix(prefix.size());
  return true;
}

std::string_view skip_spaces(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

// Parses an unsigned decimal at *p; from_chars alone would also accept a minus sign.
bool parse_digits(const char** p, const char* end, int* value) {
  if (*p == end || **p < '0' || **p > '9') return false;
  const auto [next, ec] = std::from_chars(*p, end, *value);
  if (ec != std::errc()) return false;
  *p = next;
  return true;
}

struct MajorMinor {
  int major = 0;
  int minor = 0;
  int minor_digits = 0;
};

// Parses "<major>.<minor>" at the start of s; anything after it (".0 NVIDIA ...") is ignored.
bool parse_major_minor(std::string_view s, MajorMinor* out) {
  const char* p = s.data();
  const char* end = p + s.size();
  MajorMinor mm;
  if (!parse_digits(&p, end, &mm.major) || p == end || *p != '.') return false;
  const char* minor_begin = ++p;
  if (!parse_digits(&p, end, &mm.minor)) return false;
  mm.minor_digits = static_cast<int>(p - minor_begin);
  *out = mm;
  return true;
}

bool parse_context_version(std::string_view v, ContextInfo* out) {
  v = skip_spaces(v);
  MajorMinor mm;
  if (consume_prefix(&v, "OpenGL ES")) {
    // "OpenGL ES-CM 1.1" / "ES-CL": the fixed-function profiles have no shaders to run.
    if (!consume_prefix(&v, " ") || !parse_major_minor(skip_spaces(v), &mm)) return false;
    if (mm.major < 2) return false;
    out->es = true;
  } else if (consume_prefix(&v, "WebGL ")) {
    if (!parse_major_minor(skip_spaces(v), &mm) || mm.major < 1) return false;
    // WebGL N.0 is specified against OpenGL ES (N+1).0.
    mm.major += 1;
    mm.minor = 0;
    out->es = true;
  } else {
    if (!parse_major_minor(v, &mm) || mm.major < 1) return false;
    out->es = false;
  }
  out->major = mm.major;
  out->minor = mm.minor;
  out->core_profile = !out->es && v.find("(Core Profile)") != std::string_view::npos;
  return true;
}

bool parse_glsl_version(std::string_view v, ContextInfo* out) {
  v = skip_spaces(v);
  if (!consume_prefix(&v, "OpenGL ES GLSL ES ")) consume_prefix(&v, "WebGL GLSL ES ");
  MajorMinor mm;
  if (!parse_major_minor(skip_spaces(v), &mm) || mm.minor_digits > 2) return false;
  out->glsl_major = mm.major;
  // "1.0" and "1.0.16" mean #version 100, "4.6" would mean 460: minors are two digits.
  out->glsl_minor = mm.minor_digits == 1 ? mm.minor * 10 : mm.minor;
  return true;
}

}  // namespace

bool parse_gl_version(std::string_view gl_version, std::string_view glsl_version,
                      ContextInfo* out) {
  ContextInfo parsed;
  if (!parse_context_version(gl_version, &parsed)) return false;
  if (!parse_glsl_version(glsl_version, &parsed)) return false;
  out->es = parsed.es;
  out->major = parsed.major;
  out->minor = parsed.minor;
  out->glsl_major = parsed.glsl_major;
  out->glsl_minor = parsed.glsl_minor;
  out->core_profile = parsed.core_profile;
  return true;
}

bool at_least(const ContextInfo& info, int major, int minor) {
  return info.major > major || (info.major == major && info.minor >= minor);
}

bool has_extension(const ContextInfo& info, std::string_view name) {
  return std::find(info.extensions.begin(), info.extensions.end(), name) != info.extensions.end();
}

}  // namespace sbrt
