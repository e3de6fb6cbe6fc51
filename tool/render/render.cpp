#include "render/render.h"

#include <algorithm>
#include <cstdint>
#include <functional>
#include <type_traits>

#include "pipeline/source_map.h"
#include "runtime/clock.h"
#include "runtime/frame.h"
#include "runtime/gl_program.h"
#include "runtime/hosts/egl_host.h"
#include "runtime/hosts/osmesa_host.h"
#include "runtime/live_settings.h"
#include "scene/textures.h"

namespace sb {
namespace {

using sbrt::Clock;
using sbrt::ms_since;
sbrt::FrameState frame_state(const RenderRequest& r) {
  sbrt::FrameState s;
  s.camera = sbrt::camera_look_at(glm::vec3(r.view.position), glm::vec3(r.view.target),
                                  static_cast<float>(r.view.fov_y_deg));
  s.aspect = static_cast<float>(r.width) / static_cast<float>(r.height);
  s.time = static_cast<float>(r.time);
  s.settings = scene_setting_values(*r.scene);
  for (const auto& [name, value] : r.settings) s.settings[name] = value;
  return s;
}

std::vector<Image> scene_textures(const Scene& scene) {
  std::vector<Image> images;
  for (const auto& t : scene.textures) {
    auto kind = texture_kind_from_name(t.generator);
    images.push_back(kind ? generate_texture(*kind, t.width, t.height) : Image{});
  }
  return images;
}

}  // namespace

std::map<std::string, int> scene_setting_values(const Scene& scene) {
  using sbrt::Setting;
  const Settings& s = scene.settings;
  std::map<std::string, int> out;
  auto add = [&](const auto& setting, Setting which, int value) {
    if (setting.live) out[sbrt::setting_uniform(which)] = value;
  };
  add(s.max_depth, Setting::kDepth, s.max_depth.value);
  add(s.shadows, Setting::kShadows, s.shadows.value ? 1 : 0);
  add(s.glow, Setting::kGlow, s.glow.value ? 1 : 0);
  add(s.normal_maps, Setting::kNormalMaps, s.normal_maps.value ? 1 : 0);
  add(s.color_mode, Setting::kColorMode, static_cast<int>(s.color_mode.value));
  return out;
}

bool parse_setting_override(const std::string& text, std::string* name, int* value,
                            std::string* error) {
  auto eq = text.find('=');
  if (eq == std::string::npos) {
    *error = "expected SETTING=VALUE, got \"" + text + "\"";
    return false;
  }
  std::string key = text.substr(0, eq), val = text.substr(eq + 1);
  // The runtime's names, so that --set takes what the viewer's --set takes.
  const auto setting = sbrt::setting_from_name(key);
  if (!setting) {
    *error = "unknown setting \"" + key +
             "\" (expected depth, shadows, glow, normal_maps or "
             "color_mode)";
    return false;
  }
  *name = sbrt::setting_uniform(*setting);
  if (*setting == sbrt::Setting::kColorMode) {
    auto mode = color_mode_from_name(val);
    if (!mode) {
      *error = "unknown colour mode \"" + val + "\" (expected RGB, BRB, BRR, RBB or GGR)";
      return false;
    }
    *value = static_cast<int>(*mode);
    return true;
  }
  if (val == "true" || val == "on") val = "1";
  if (val == "false" || val == "off") val = "0";
  try {
    std::size_t used = 0;
    *value = std::stoi(val, &used);
    if (used != val.size()) throw std::invalid_argument(val);
  } catch (const std::exception&) {
    *error = "setting \"" + key + "\" needs an integer or on/off, got \"" + val + "\"";
    return false;
  }
  if (*setting == sbrt::Setting::kDepth && !sbrt::depth_in_range(*value)) {
    *error = "depth must be in " + sbrt::depth_range() + ", got " + val;
    return false;
  }
  return true;
}

namespace {

using ReadFn = std::function<std::vector<std::uint8_t>()>;

// One render's GL objects, released together: the request's program (in use), the scene's
// textures and the fullscreen quad, with the viewport set.
struct Prepared {
  explicit Prepared(const sbrt::GlApi& g) : gl(g) {}
  Prepared(const Prepared&) = delete;
  Prepared& operator=(const Prepared&) = delete;
  ~Prepared() {
    if (has_quad) quad.destroy(gl);
    sbrt::delete_textures(gl, textures);
    if (program != 0) gl.DeleteProgram(program);
  }

  const sbrt::GlApi& gl;
  unsigned program = 0;
  std::vector<unsigned> textures;
  sbrt::FullscreenQuad quad;
  bool has_quad = false;
};

// Compiles and links (the time and the driver's log go to *compile_ms and *log; errors are
// mapped back to what the user wrote), uploads the scene's textures and makes the quad.
bool prepare(const RenderRequest& request, Prepared* p, double* compile_ms, std::string* log,
             Diagnostics& diags) {
  const sbrt::GlApi& gl = p->gl;
  auto start = Clock::now();
  auto compiled = sbrt::compile_program(gl, request.vertex.str(), request.fragment.str(),
                                        {{"a_pos", sbrt::FullscreenQuad::kPositionLocation}});
  if (compile_ms) *compile_ms = ms_since(start);
  if (log) *log = compiled.log;
  if (!compiled.ok) {
    bool mapped = add_compiler_log(compiled.log, request.fragment, diags, "");
    if (!mapped) diags.error({}, "the driver rejected the shader:\n" + compiled.log);
    return false;
  }
  p->program = compiled.program;
  std::vector<Image> images = scene_textures(*request.scene);
  std::vector<sbrt::TextureUpload> uploads;
  for (std::size_t i = 0; i < request.scene->textures.size(); ++i) {
    uploads.push_back({"t_" + request.scene->textures[i].name, images[i].width, images[i].height,
                       images[i].rgba.data()});
  }
  p->textures = sbrt::upload_textures(gl, p->program, uploads);
  std::string error;
  if (!p->quad.create(gl, &error)) {
    diags.error({}, error);
    return false;
  }
  p->has_quad = true;
  gl.UseProgram(p->program);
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
  RenderResult result;
  result.gl_version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
  auto start = Clock::now();
  Prepared p(gl);
  if (!prepare(request, &p, &result.compile_link_ms, &result.driver_log, diags)) {
    return std::nullopt;
  }
  sbrt::apply_frame(gl, p.program, frame_state(request));
  p.quad.draw(gl);
  gl.Finish();
  result.first_frame_ms = ms_since(start);
  std::vector<double> times;
  for (int i = 0; i < request.frames; ++i) {
    auto t = Clock::now();
    p.quad.draw(gl);
    gl.Finish();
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
  Prepared p(gl);
  if (!prepare(request, &p, nullptr, nullptr, diags)) return std::nullopt;
  std::vector<Image> out;
  for (const FrameSpec& f : frames) {
    RenderRequest r = request;
    r.view = f.view;
    r.time = f.time;
    r.settings = f.settings;
    sbrt::apply_frame(gl, p.program, frame_state(r));
    p.quad.draw(gl);
    gl.Finish();
    auto image = read_image(read, request, diags);
    if (!image) return std::nullopt;
    out.push_back(std::move(*image));
  }
  return out;
}

// Makes a context of the kind `host` names at the request's size and runs fn(gl, read) in it.
template <typename Fn>
auto on_host(RenderHost host, const RenderRequest& request, Diagnostics& diags, Fn fn)
    -> std::invoke_result_t<Fn, const sbrt::GlApi&, const ReadFn&> {
  std::string error;
  if (host == RenderHost::Osmesa) {
    sbrt::OsmesaOptions options;
    options.width = request.width;
    options.height = request.height;
    auto h = sbrt::OsmesaHost::create(options, &error);
    if (!h) {
      diags.error({}, "OSMesa: " + error);
      return std::nullopt;
    }
    return fn(h->gl(), ReadFn([&] { return h->read_rgba(); }));
  }
  sbrt::EglOptions options;
  options.width = request.width;
  options.height = request.height;
  options.es_major = host == RenderHost::EglGles2 ? 2 : 3;
  auto h = sbrt::EglHost::create(options, &error);
  if (!h) {
    diags.error({}, "EGL: " + error);
    return std::nullopt;
  }
  return fn(h->gl(), ReadFn([&] { return h->read_rgba(); }));
}

}  // namespace

std::optional<RenderResult> render_osmesa(const RenderRequest& request, Diagnostics& diags) {
  return on_host(RenderHost::Osmesa, request, diags,
                 [&](const sbrt::GlApi& gl, const ReadFn& read) {
                   return render_with(gl, request, read, diags);
                 });
}

std::optional<RenderResult> render_egl(const RenderRequest& request, int es_major,
                                       Diagnostics& diags) {
  RenderHost host = es_major == 2 ? RenderHost::EglGles2 : RenderHost::EglGles3;
  return on_host(host, request, diags, [&](const sbrt::GlApi& gl, const ReadFn& read) {
    return render_with(gl, request, read, diags);
  });
}

std::optional<std::vector<Image>> render_frames(const RenderRequest& request,
                                                const std::vector<FrameSpec>& frames,
                                                RenderHost host, Diagnostics& diags) {
  return on_host(host, request, diags, [&](const sbrt::GlApi& gl, const ReadFn& read) {
    return frames_with(gl, request, frames, read, diags);
  });
}

}  // namespace sb
