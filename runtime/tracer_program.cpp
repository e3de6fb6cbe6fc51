#include "runtime/tracer_program.h"

#include <stb_image.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "runtime/clock.h"
#include "runtime/file_input.h"
#include "runtime/frame.h"
#include "runtime/variant_select.h"

namespace sbrt {
namespace {

struct StbiFree {
  void operator()(stbi_uc* pixels) const { stbi_image_free(pixels); }
};

std::string read_text(const std::filesystem::path& path, std::string* error) {
  FILE* f = std::fopen(path.string().c_str(), "rb");
  if (f == nullptr) {
    *error = "cannot open " + path.string();
    return {};
  }
  std::string text;
  char buffer[65536];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, f)) > 0) text.append(buffer, got);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) *error = "cannot read " + path.string();
  return text;
}

// The first line of a driver log, for a one-line summary ("0:12(3): error: ...").
std::string first_error_line(const std::string& log) {
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    const std::string line = log.substr(start, end - start);
    if (line.find("info log:") == std::string::npos && !line.empty()) return line;
    start = end + 1;
  }
  return "no log";
}

// Candidates and the start of the choice line, per the options.
bool candidates_for(const VariantManifest& m, const ContextInfo& info,
                    const TracerLoadOptions& options, std::vector<RankedVariant>* order,
                    std::string* summary, std::string* error) {
  if (!options.variant.empty()) {
    const ManifestVariant* v = m.find_variant(options.variant);
    if (v == nullptr) {
      std::string names;
      for (const auto& each : m.variants) names += (names.empty() ? "" : ", ") + each.name;
      *error = m.manifest_path.string() + ": error: no variant \"" + options.variant +
               "\" (the manifest has " + names + ")";
      return false;
    }
    const std::string lacks = host_lacks(*v, info);
    order->push_back({v, "requested with --variant; host " + describe_host(info) +
                             (lacks.empty() ? "" : " (by the rules it " + lacks + ")")});
    return true;
  }
  std::string scene = options.scene;
  const std::vector<std::string> scenes = m.scenes();
  if (scene.empty()) {
    if (scenes.size() != 1) {
      std::string names;
      for (const auto& s : scenes) names += (names.empty() ? "" : ", ") + s;
      *error = m.manifest_path.string() + ": error: the manifest holds the scenes " + names +
               ": pick one (--scene NAME) or a variant (--variant NAME)";
      return false;
    }
    scene = scenes[0];
  }
  const auto of_scene = variants_of_scene(m, scene);
  if (of_scene.empty()) {
    *error = m.manifest_path.string() + ": error: no variant of scene \"" + scene + "\"";
    return false;
  }
  VariantRanking ranking = rank_variants(of_scene, info);
  // Variants for the other API are never candidates; naming them would only be noise, unless
  // nothing runs, when every reason counts.
  for (const auto& r : ranking.rejected) {
    if (r.variant->host.es == info.es || ranking.runnable.empty()) {
      *summary += "; " + r.variant->name + " " + r.why;
    }
  }
  if (ranking.runnable.empty()) {
    *error = "error: no variant of scene \"" + scene + "\" runs on this host (" +
             describe_host(info) + ")" + *summary;
    return false;
  }
  *order = std::move(ranking.runnable);
  return true;
}

}  // namespace

CameraBasis camera_from_view(const ManifestView& view) {
  return camera_look_at(view.position, view.target, view.fov_y_deg);
}

std::unique_ptr<TracerProgram> TracerProgram::load(const GlApi& gl, const VariantManifest& m,
                                                   const ContextInfo& info,
                                                   const TracerLoadOptions& options,
                                                   std::vector<std::string>* log,
                                                   std::string* error) {
  std::vector<RankedVariant> order;
  std::string rejected_summary;
  if (!candidates_for(m, info, options, &order, &rejected_summary, error)) return nullptr;
  std::string fallbacks;
  for (const RankedVariant& candidate : order) {
    const ManifestVariant& v = *candidate.variant;
    std::string read_error;
    const std::string vertex = read_text(m.resolve(v.vertex.path), &read_error);
    const std::string fragment = read_text(m.resolve(v.fragment.path), &read_error);
    if (!read_error.empty()) {
      log->push_back(v.name + ": " + read_error);
      fallbacks += "; " + v.name + " could not be read";
      continue;
    }
    CompileResult compiled = compile_program(gl, vertex, fragment, v.attributes);
    if (!compiled.ok) {
      log->push_back("the driver rejected " + v.name + ":\n" + compiled.log);
      fallbacks +=
          "; " + v.name + " was rejected by the driver (" + first_error_line(compiled.log) + ")";
      continue;
    }
    std::unique_ptr<TracerProgram> tracer(new TracerProgram(gl));
    tracer->variant_ = &v;
    tracer->program_ = compiled.program;
    tracer->driver_log_ = compiled.log;
    tracer->compile_link_ms_ = compiled.compile_link_ms;
    tracer->compile_ms_ = compiled.compile_ms;
    tracer->link_ms_ = compiled.link_ms;
    tracer->settings_ = LiveSettings(v);
    std::string setup_error;
    if (!tracer->load_textures(m, &setup_error) || !tracer->quad_.create(gl, &setup_error)) {
      *error = v.name + ": " + setup_error;
      return nullptr;
    }
    tracer->check_bindings(log);
    tracer->choice_ = "chose " + v.name + ": " + candidate.why + fallbacks + rejected_summary;
    return tracer;
  }
  *error = "error: every candidate failed" + fallbacks + rejected_summary;
  return nullptr;
}

TracerProgram::~TracerProgram() {
  quad_.destroy(gl_);
  delete_textures(gl_, textures_);
  if (program_ != 0) gl_.DeleteProgram(program_);
}

bool TracerProgram::load_textures(const VariantManifest& m, std::string* error) {
  const auto start = Clock::now();
  std::vector<std::unique_ptr<stbi_uc, StbiFree>> pixels;
  std::vector<std::vector<float>> data;  // data textures' floats, kept until the upload
  data.reserve(variant_->samplers.size());
  std::vector<TextureUpload> uploads;
  for (const ManifestSampler& s : variant_->samplers) {
    const std::string path = m.resolve(s.file).string();
    const ManifestTexture* listed = nullptr;
    for (const ManifestTexture& t : m.textures) {
      if (t.file.path == s.file) listed = &t;
    }
    if (listed != nullptr && listed->is_data()) {
      // A regular file within the input limit (64 MiB; the tool writes at most 32 MiB).
      std::string read_error;
      const auto read = read_input_file(path, &read_error);
      if (!read) {
        *error = read_error;
        return false;
      }
      const std::string& bytes = *read;
      const std::size_t count = static_cast<std::size_t>(listed->width) * listed->height * 4;
      if (bytes.size() != count * 4) {
        *error = path + ": error: the data texture is " + std::to_string(bytes.size()) +
                 " bytes, the manifest's " + std::to_string(listed->width) + "x" +
                 std::to_string(listed->height) + " needs " + std::to_string(count * 4);
        return false;
      }
      std::vector<float>& floats = data.emplace_back(count);
      for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t bits = 0;
        for (int b = 3; b >= 0; --b) {
          bits = (bits << 8) | static_cast<unsigned char>(bytes[i * 4 + b]);
        }
        std::memcpy(&floats[i], &bits, 4);
      }
      uploads.push_back({s.name, listed->width, listed->height, nullptr, s.unit, floats.data()});
      continue;
    }
    int width = 0, height = 0, channels = 0;
    // The header's size is checked (the limit, the manifest's size) before anything is
    // decoded: a decoder allocates what the header says.
    std::string read_error;
    const auto png = read_input_file(path, &read_error);
    if (!png || !check_image_header(*png, &width, &height, &read_error)) {
      *error = png ? path + ": error: the texture for " + s.name + ": " + read_error : read_error;
      return false;
    }
    if (listed != nullptr && (listed->width != width || listed->height != height)) {
      *error = path + ": error: the texture is " + std::to_string(width) + "x" +
               std::to_string(height) + ", the manifest says " + std::to_string(listed->width) +
               "x" + std::to_string(listed->height);
      return false;
    }
    pixels.emplace_back(stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png->data()),
                                              static_cast<int>(png->size()), &width, &height,
                                              &channels, 4));
    if (!pixels.back()) {
      *error =
          path + ": error: cannot decode the texture for " + s.name + ": " + stbi_failure_reason();
      return false;
    }
    uploads.push_back({s.name, width, height, pixels.back().get(), s.unit});
  }
  take_gl_errors(gl_);
  textures_ = upload_textures(gl_, program_, uploads);
  const GLenum err = take_gl_errors(gl_);
  texture_ms_ = ms_since(start);
  if (err != GL_NO_ERROR) {
    *error = "uploading the textures raised " + gl_error_string(err);
    return false;
  }
  return true;
}

void TracerProgram::check_bindings(std::vector<std::string>* log) const {
  // The manifest's names are the contract: a program uniform it does not list would never be
  // set, so it is reported (a listed one the driver optimised away is harmless).
  GLint count = 0;
  gl_.GetProgramiv(program_, GL_ACTIVE_UNIFORMS, &count);
  for (GLint i = 0; i < count; ++i) {
    char name[256] = {};
    GLsizei length = 0;
    GLint size = 0;
    GLenum type = 0;
    gl_.GetActiveUniform(program_, static_cast<GLuint>(i), sizeof name, &length, &size, &type,
                         name);
    std::string n(name, static_cast<std::size_t>(std::clamp<GLsizei>(length, 0, 255)));
    const bool listed = std::any_of(variant_->uniforms.begin(), variant_->uniforms.end(),
                                    [&](const ManifestUniform& u) { return u.name == n; }) ||
                        std::any_of(variant_->samplers.begin(), variant_->samplers.end(),
                                    [&](const ManifestSampler& s) { return s.name == n; });
    if (!listed) {
      log->push_back("warning: " + variant_->name + " has a uniform \"" + n +
                     "\" that its manifest entry does not list; it stays at its default");
    }
  }
  take_gl_errors(gl_);
}

void TracerProgram::draw(const CameraBasis& camera, double time, int width, int height) const {
  FrameState state;
  state.camera = camera;
  state.aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  state.time = static_cast<float>(phase_time(time, variant_->time_period));
  state.settings = settings_.uniforms();
  gl_.Viewport(0, 0, width, height);
  gl_.UseProgram(program_);
  apply_frame(gl_, program_, state);
  quad_.draw(gl_);
}

}  // namespace sbrt
