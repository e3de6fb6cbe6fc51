#include "render/render.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <type_traits>

#include "core/source_map.h"
#include "runtime/clock.h"
#include "runtime/frame.h"
#include "runtime/gl_program.h"
#include "scene/scene_layout.h"
#include "scene/textures.h"

namespace sb {
namespace {

using sbrt::Clock;
using sbrt::ms_since;
sbrt::FrameState frame_state(const RenderRequest& r) {
  return scene_frame_state(*r.scene, r.view, r.settings, r.width, r.height, r.time);
}

using ReadFn = std::function<std::vector<std::uint8_t>()>;

// Compiles and links (the time and the driver's log go to *compile_ms and *log; errors are
// mapped back to what the user wrote), uploads the scene's textures (generated beforehand by
// the caller), makes the quad and sets the viewport.
bool prepare(const sbrt::GlApi& gl, const RenderRequest& request,
             const std::vector<Image>& textures, SceneProgram* p, double* compile_ms,
             std::string* log, Diagnostics& diags) {
  ProgramSources sources{request.vertex.str(), request.fragment.str(), &request.fragment,
                         request.data};
  if (!p->load(sources, *request.scene, textures, compile_ms, log, diags)) return false;
  if (!p->create_quad(diags)) return false;
  gl.Viewport(0, 0, request.width, request.height);
  return true;
}

// The current framebuffer, top row first, checked for size.
std::optional<Image> read_image(const ReadFn& read, const RenderRequest& request,
                                Diagnostics& diags) {
  Image img{request.width, request.height, read()};
  if (img.rgba.size() != static_cast<std::size_t>(request.width) * request.height * 4) {
    diags.error({}, "reading the rendered image back failed");
    return std::nullopt;
  }
  return img;
}

// Compiles, draws and reads back with whatever context `gl` is current in.
std::optional<RenderResult> render_with(const sbrt::GlApi& gl, const RenderRequest& request,
                                        const ReadFn& read, Diagnostics& diags) {
  if (std::string deep = depth_override_error(*request.scene, request.settings); !deep.empty()) {
    diags.error({}, deep);
    return std::nullopt;
  }
  RenderResult result;
  result.gl_version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  result.gl_renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  // Generated before the clock starts: a variant directory's textures are files already, and
  // the first frame of a raw master and of its variants should time the same work.
  auto start = Clock::now();
  const std::vector<Image> textures = generate_scene_textures(*request.scene);
  result.texture_ms = ms_since(start);
  start = Clock::now();
  SceneProgram p(gl);
  if (!prepare(gl, request, textures, &p, &result.compile_link_ms, &result.driver_log, diags)) {
    return std::nullopt;
  }
  p.apply(frame_state(request));
  p.draw();
  result.first_frame_ms = ms_since(start);
  std::vector<double> times;
  for (int i = 0; i < request.frames; ++i) {
    auto t = Clock::now();
    p.draw();
    times.push_back(ms_since(t));
  }
  if (!times.empty()) {
    std::sort(times.begin(), times.end());
    result.frame_ms = times[times.size() / 2];
  }
  auto image = read_image(read, request, diags);
  if (!image) return std::nullopt;
  result.image = std::move(*image);
  return result;
}

// Compiles once, then draws and reads back each frame in turn.
std::optional<std::vector<Image>> frames_with(const sbrt::GlApi& gl, const RenderRequest& request,
                                              const std::vector<FrameSpec>& frames,
                                              const ReadFn& read, Diagnostics& diags) {
  SceneProgram p(gl);
  const std::vector<Image> textures = generate_scene_textures(*request.scene);
  if (!prepare(gl, request, textures, &p, nullptr, nullptr, diags)) return std::nullopt;
  std::vector<Image> out;
  for (const FrameSpec& f : frames) {
    RenderRequest r = request;
    r.view = f.view;
    r.time = f.time;
    r.settings = f.settings;
    p.apply(frame_state(r));
    p.draw();
    auto image = read_image(read, request, diags);
    if (!image) return std::nullopt;
    out.push_back(std::move(*image));
  }
  return out;
}

// Makes a context of the kind `host` names at the request's size and runs fn(gl, read) in it.
template <typename Fn>
auto on_host(ContextKind host, const RenderRequest& request, Diagnostics& diags, Fn fn)
    -> std::invoke_result_t<Fn, const sbrt::GlApi&, const ReadFn&> {
  std::string error;
  auto h = sbrt::create_host({host, request.width, request.height}, &error);
  if (!h) {
    diags.error({}, error);
    return std::nullopt;
  }
  return fn(h->gl(), ReadFn([&] { return h->read_rgba(); }));
}

}  // namespace

std::vector<Image> generate_scene_textures(const Scene& scene) {
  std::vector<Image> images;
  for (const auto& t : scene.textures) {
    auto kind = texture_kind_from_name(t.generator);
    images.push_back(kind ? generate_texture(*kind, t.width, t.height) : Image{});
  }
  return images;
}

sbrt::FrameState scene_frame_state(const Scene& scene, const CameraView& view,
                                   const std::map<std::string, int>& overrides, int width,
                                   int height, double time) {
  sbrt::FrameState s;
  s.camera = sbrt::camera_look_at(glm::vec3(view.position), glm::vec3(view.target),
                                  static_cast<float>(view.fov_y_deg));
  s.aspect = static_cast<float>(width) / static_cast<float>(height);
  s.time = static_cast<float>(sbrt::phase_time(time, time_period(scene)));
  s.settings = scene_setting_values(scene);
  for (const auto& [name, value] : overrides) s.settings[name] = value;
  return s;
}

SceneProgram::~SceneProgram() {
  if (has_quad_) quad_.destroy(gl_);
  release_program();
}

bool SceneProgram::load(const ProgramSources& sources, const Scene& scene,
                        const std::vector<Image>& textures, double* compile_ms, std::string* log,
                        Diagnostics& diags) {
  release_program();
  auto start = Clock::now();
  auto compiled = sbrt::compile_program(gl_, sources.vertex, sources.fragment,
                                        {{"a_pos", sbrt::FullscreenQuad::kPositionLocation}});
  if (compile_ms) *compile_ms = ms_since(start);
  if (log) *log = compiled.log;
  if (!compiled.ok) {
    bool mapped = sources.fragment_lines != nullptr &&
                  add_compiler_log(compiled.log, *sources.fragment_lines, diags, "");
    if (!mapped) diags.error({}, "the driver rejected the shader:\n" + compiled.log);
    return false;
  }
  program_ = compiled.program;
  std::vector<sbrt::TextureUpload> uploads;
  for (std::size_t i = 0; i < scene.textures.size() && i < textures.size(); ++i) {
    const Image& image = textures[i];
    uploads.push_back(
        {"t_" + scene.textures[i].name, image.width, image.height, image.rgba.data()});
  }
  if (sources.data && !sources.data->empty()) {
    const DataTexture& d = *sources.data;
    uploads.push_back({d.uniform, d.width, d.height, nullptr, -1, d.rgba.data()});
  }
  textures_ = sbrt::upload_textures(gl_, program_, uploads);
  gl_.UseProgram(program_);
  return true;
}

void SceneProgram::release_program() {
  sbrt::delete_textures(gl_, textures_);
  textures_.clear();
  if (program_ != 0) gl_.DeleteProgram(program_);
  program_ = 0;
}

bool SceneProgram::create_quad(Diagnostics& diags) {
  std::string error;
  if (!quad_.create(gl_, &error)) {
    diags.error({}, error);
    return false;
  }
  has_quad_ = true;
  return true;
}

void SceneProgram::apply(const sbrt::FrameState& frame) const {
  sbrt::apply_frame(gl_, program_, frame);
}

void SceneProgram::draw() const {
  quad_.draw(gl_);
  gl_.Finish();
}

std::optional<RenderResult> render_osmesa(const RenderRequest& request, Diagnostics& diags) {
  return on_host(ContextKind::Osmesa, request, diags,
                 [&](const sbrt::GlApi& gl, const ReadFn& read) {
                   return render_with(gl, request, read, diags);
                 });
}

std::optional<RenderResult> render_egl(const RenderRequest& request, int es_major,
                                       Diagnostics& diags) {
  ContextKind host = es_major == 2 ? ContextKind::EglGles2 : ContextKind::EglGles3;
  return on_host(host, request, diags, [&](const sbrt::GlApi& gl, const ReadFn& read) {
    return render_with(gl, request, read, diags);
  });
}

std::optional<std::vector<Image>> render_frames(const RenderRequest& request,
                                                const std::vector<FrameSpec>& frames,
                                                ContextKind context, Diagnostics& diags) {
  return on_host(context, request, diags, [&](const sbrt::GlApi& gl, const ReadFn& read) {
    return frames_with(gl, request, frames, read, diags);
  });
}

}  // namespace sb
