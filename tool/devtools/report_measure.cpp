#include "devtools/report_measure.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <thread>

#include "runtime/clock.h"
#include "runtime/hosts/host_factory.h"

namespace sb {
namespace {

namespace fs = std::filesystem;
using sbrt::Clock;
using sbrt::ms_since;

std::string gl_string(const sbrt::GlApi& gl, unsigned name) {
  return reinterpret_cast<const char*>(gl.GetString(name));
}

sbrt::FrameState frame_state(const MeasureRequest& r, const FramePoint& p) {
  return scene_frame_state(*r.scene, p.view, p.settings, r.width, r.height, r.time);
}

// Time to first frame: a fresh program each repetition (compile + link + texture upload + first
// draw + glFinish), compile + link alone beside it. Leaves the last program loaded.
bool measure_first_frames(const MeasureRequest& r, SceneProgram& program, MeasureResult* out,
                          Diagnostics& diags) {
  const ProgramSources sources{r.vertex, r.fragment, nullptr};
  std::vector<double> compile_link, first_frame;
  for (int rep = 0; rep < std::max(1, r.first_frame_reps); ++rep) {
    program.release_program();
    auto start = Clock::now();
    double compile_ms = 0;
    if (!program.load(sources, *r.scene, *r.textures, &compile_ms, &out->driver_log, diags)) {
      return false;
    }
    compile_link.push_back(compile_ms);
    program.apply(frame_state(r, r.points[0]));
    program.draw();
    first_frame.push_back(ms_since(start));
  }
  out->compile_link_ms = make_samples(compile_link);
  out->first_frame_ms = make_samples(first_frame);
  return true;
}

// Frame times after warm-up, and the image, at one point.
PointMeasurement measure_point(const MeasureRequest& r, const FramePoint& p,
                               const SceneProgram& program, const sbrt::OffscreenHost& host) {
  program.apply(frame_state(r, p));
  for (int i = 0; i < r.warmup_frames; ++i) program.draw();
  std::vector<double> times;
  for (int i = 0; i < std::max(1, r.frames); ++i) {
    auto t = Clock::now();
    program.draw();
    times.push_back(ms_since(t));
  }
  PointMeasurement m;
  m.frame_ms = make_samples(times);
  m.image.width = r.width;
  m.image.height = r.height;
  m.image.rgba = host.read_rgba();
  return m;
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    auto colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  return {};
}

// A GPU is only named when the machine has one; every figure here is llvmpipe either way.
std::string gpu_note() {
  std::error_code ec;
  bool nvidia = fs::exists("/dev/nvidia0", ec);
  bool dri = false;
  if (fs::is_directory("/dev/dri", ec)) {
    for (const auto& e : fs::directory_iterator("/dev/dri", ec)) {
      dri = dri || e.path().filename().string().rfind("renderD", 0) == 0;
    }
  }
  if (nvidia || dri) {
    return std::string("present (") + (nvidia ? "/dev/nvidia0" : "/dev/dri/renderD*") +
           ") but not measured: every figure is OSMesa llvmpipe";
  }
  return "not available: no GPU device in this session; every figure is OSMesa llvmpipe (CPU)";
}

}  // namespace

Samples make_samples(std::vector<double> values) {
  Samples s;
  s.values = values;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  s.max = values.back();
  return s;
}

std::optional<MeasureResult> measure_program(const MeasureRequest& r, Diagnostics& diags) {
  if (r.points.empty() || !r.scene || !r.textures) {
    diags.error({}, "measure_program: no scene, textures or frame points");
    return std::nullopt;
  }
  std::string error;
  auto host = sbrt::create_host({sbrt::HostKind::Osmesa, r.width, r.height}, &error);
  if (!host) {
    diags.error({}, error);
    return std::nullopt;
  }
  const sbrt::GlApi& gl = host->gl();
  MeasureResult out;
  out.gl_version = gl_string(gl, GL_VERSION);
  out.gl_renderer = gl_string(gl, GL_RENDERER);
  SceneProgram program(gl);
  if (!program.create_quad(diags)) return std::nullopt;
  gl.Viewport(0, 0, r.width, r.height);
  if (!measure_first_frames(r, program, &out, diags)) return std::nullopt;
  for (const FramePoint& p : r.points) out.points.push_back(measure_point(r, p, program, *host));
  return out;
}

MachineInfo describe_machine() {
  MachineInfo m;
  m.cpu = cpu_model();
  m.cores = static_cast<int>(std::thread::hardware_concurrency());
  std::string error;
  if (auto host = sbrt::create_host({}, &error)) {
    const sbrt::GlApi& gl = host->gl();
    m.gl_vendor = gl_string(gl, GL_VENDOR);
    m.gl_renderer = gl_string(gl, GL_RENDERER);
    m.gl_version = gl_string(gl, GL_VERSION);
    auto mesa = m.gl_version.find("Mesa ");
    if (mesa != std::string::npos) m.mesa_version = m.gl_version.substr(mesa + 5);
  }
  m.gpu = gpu_note();
  return m;
}

}  // namespace sb
