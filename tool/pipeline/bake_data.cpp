// The data texture: past "geometry"'s threshold every table becomes rows of one float texture,
// read through the same NAME_at(i) accessors (sb_data_at), and the texture's size and sampler.
#include <cctype>
#include <cstdlib>

#include "core/limits.h"
#include "pipeline/primitives.h"
#include "pipeline/scene_baker.h"

namespace sb {
namespace {

// The numbers of a row's GLSL text ("mat3(vec3(1.5, 0.0, -2.0), ...)", "7"), in order. The
// text is the baker's own (glsl_float's shortest round-trip literals), so each parses back to
// the very float32 the constant would have been.
std::vector<float> literal_numbers(const std::string& text) {
  std::vector<float> out;
  const char* p = text.c_str();
  while (*p != '\0') {
    const auto c = static_cast<unsigned char>(*p);
    if (std::isalpha(c) || c == '_') {
      while (std::isalnum(static_cast<unsigned char>(*p)) || *p == '_') ++p;
      continue;
    }
    char* end = nullptr;
    const float v = std::strtof(p, &end);
    if (end != p && (std::isdigit(c) || c == '-' || c == '.')) {
      out.push_back(v);
      p = end;
    } else {
      ++p;
    }
  }
  return out;
}

std::size_t numbers_per_row(const std::string& type) {
  if (type == "mat3") return 9;
  if (type == "mat4") return 16;
  if (type == "vec4") return 4;
  if (type == "vec3") return 3;
  if (type == "vec2") return 2;
  return 1;  // int, float
}

}  // namespace

// Texels per row of a table in the data texture, and the numbers a row holds.
int texels_per_row(const std::string& type, const std::string& name) {
  if (name == kNodeTable) return 2;
  return type == "mat3" ? 3 : type == "mat4" ? 4 : 1;
}

// "texture" moves every table into the data texture, and so does "auto" past kAutoCodeObjects
// bounded objects. The flat loops over 10^4 rows would be unusable, so the hierarchy comes
// with it.
void SceneBaker::choose_geometry() {
  std::size_t bounded = 0;
  for (const PrimitiveInfo& p : primitive_table()) {
    if (p.bounded) bounded += layout_rows(layout_, p.primitive);
  }
  const Geometry mode = scene_.geometry.value;
  data_mode_ = mode == Geometry::Texture || (mode == Geometry::Auto && bounded > kAutoCodeObjects);
  const SourceLoc at = or_scene(scene_.geometry.loc);
  if (mode == Geometry::Code && bounded > kMaxCodeObjects) {
    error_loc_ = at;
    error_ = "\"geometry\": \"code\" with " + std::to_string(bounded) +
             " bounded objects, over the limit of " + std::to_string(kMaxCodeObjects) +
             " in code (\"auto\" or \"texture\" puts them in a data texture)";
    return;
  }
  if (!data_mode_) return;
  if (scene_.acceleration.value == Acceleration::None) {
    error_loc_ = or_scene(scene_.acceleration.loc);
    error_ = "geometry in a texture needs the BVH, and acceleration is \"none\" (" +
             std::to_string(bounded) + " bounded objects; up to " +
             std::to_string(kAutoCodeObjects) + " stay in the code)";
    return;
  }
  if (options_.mediump) {
    error_loc_ = at;
    error_ = "geometry in a texture needs highp to address it; a mediump variant cannot";
    return;
  }
  line("uniform sampler2D sb_data;", at);
  line("const float SB_DATA_W = " + std::to_string(kDataTextureWidth) + ".0;", at);
  data_rows_line_ = lines_.size();
  line("", at);  // SB_DATA_H, once the tables' size is known (finish_data_texture)
  line("vec4 sb_data_at(int i) {", at);
  line("  float f = float(i);", at);
  line("  float y = floor(f / SB_DATA_W);", at);
  line(
      "  return texture(sb_data, vec2((f - y * SB_DATA_W + 0.5) / SB_DATA_W, "
      "(y + 0.5) / SB_DATA_H));",
      at);
  line("}", at);
}

// NAME_at(i) reads the table's rows from the texture: one texel per row, three for a mat3.
void SceneBaker::emit_data_table(const Table& t) {
  const SourceLoc& at = t.rows.front().origin;
  const int texels = texels_per_row(t.type, t.name);
  const std::size_t numbers = numbers_per_row(t.type);
  const std::string base = std::to_string(data_texels_);
  const bool nodes = t.name == kNodeTable;
  for (const SourceLine& row : t.rows) {
    std::vector<float> v = literal_numbers(row.text);
    v.resize(numbers, 0.0f);
    if (nodes) {
      data_.insert(data_.end(), {v[0], v[1], v[2], v[6], v[3], v[4], v[5], v[7]});
    } else if (t.type == "mat3") {
      for (int c = 0; c < 3; ++c) {
        data_.insert(data_.end(), v.begin() + 3 * c, v.begin() + 3 * c + 3);
        data_.push_back(0.0f);
      }
    } else {
      v.resize(static_cast<std::size_t>(texels) * 4, 0.0f);
      data_.insert(data_.end(), v.begin(), v.end());
    }
  }
  data_texels_ += t.rows.size() * static_cast<std::size_t>(texels);
  const std::string head = t.type + " " + t.name + "_at(int i) { ";
  if (nodes) {
    line(head + "int k = " + base + " + 2 * i; vec4 a = sb_data_at(k), b = sb_data_at(k + 1); " +
             "return mat3(a.xyz, b.xyz, vec3(a.w, b.w, 0.0)); }",
         at);
  } else if (t.type == "mat3") {
    line(head + "int k = " + base + " + 3 * i; return mat3(sb_data_at(k).xyz, " +
             "sb_data_at(k + 1).xyz, sb_data_at(k + 2).xyz); }",
         at);
  } else if (t.type == "mat4") {
    line(head + "int k = " + base + " + 4 * i; return mat4(sb_data_at(k), sb_data_at(k + 1), " +
             "sb_data_at(k + 2), sb_data_at(k + 3)); }",
         at);
  } else {
    static const std::pair<const char*, const char*> kRead[] = {
        {"vec4", ""}, {"vec3", ".xyz"}, {"vec2", ".xy"}, {"float", ".x"}};
    std::string read = "int(sb_data_at(" + base + " + i).x)";  // int
    for (const auto& [type, swizzle] : kRead) {
      if (t.type == type) read = "sb_data_at(" + base + " + i)" + swizzle;
    }
    line(head + "return " + read + "; }", at);
  }
}

// The texture's size (rows: a power of two, so that every coordinate is exact) and its sampler.
void SceneBaker::finish_data_texture() {
  if (!data_mode_ || !error_.empty()) return;
  const std::size_t w = kDataTextureWidth;
  std::size_t rows = 1;
  while (rows * w < data_texels_) rows *= 2;
  if (rows > static_cast<std::size_t>(kMaxDataTextureRows)) {
    error_loc_ = or_scene(scene_.geometry.loc);
    error_ = "the scene's tables need " + std::to_string(data_texels_) +
             " texels, more than the data texture's " + std::to_string(w) + "x" +
             std::to_string(kMaxDataTextureRows);
    return;
  }
  lines_[data_rows_line_].text = "const float SB_DATA_H = " + std::to_string(rows) + ".0;";
  DataTexture& d = out_.data;
  d.uniform = "sb_data";
  d.unit = static_cast<int>(out_.samplers.size());
  d.width = static_cast<int>(w);
  d.height = static_cast<int>(rows);
  d.rgba = std::move(data_);
  d.rgba.resize(w * rows * 4, 0.0f);
  out_.uniforms.push_back({d.uniform, "sampler2D", "data"});
}

}  // namespace sb
