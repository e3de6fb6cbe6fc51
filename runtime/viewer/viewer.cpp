// shaderbake-viewer: the interactive program of the thesis (2.3) on top of the runtime. It opens
// an SDL2 window with a GL context, picks the best variant of the directory for it and lets the
// user fly around and change the live settings. Controls:
//   W/A/S/D move, left Shift slows, left-drag looks around, 1 shadows, G glow, N normal maps,
//   P pause time, V v-sync, PageUp/PageDown (or +/-) ray depth 1..8, C/X next/previous colour
//   mode, Esc quits. The FPS is in the window title; each change is echoed to the terminal.
//
// --script runs it unattended (tests, screenshots): space-separated steps, each fed through the
// same SDL event queue as a user's input, with time advancing 1/60 s per drawn frame:
//   key:NAME      press and release a key (SDL key names, '_' for a space: key:PageUp)
//   down:NAME     hold a key; up:NAME releases it
//   drag:DX,DY    drag with the left button by DX, DY pixels
//   frames:N      draw N frames
//   shot:FILE     draw a frame and save it as a PNG
// The window closes when the script ends.
#include <SDL.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/file_output.h"
#include "runtime/gl_program.h"
#include "runtime/limits.h"
#include "runtime/tracer_program.h"
#include "runtime/variant_manifest.h"

namespace {

struct Options {
  std::string dir, variant, scene, view, size = "800x600", gl, script, screenshot;
  bool core = false, gles = false, paused = false, vsync = true;
  double time = 0.0;
  int frames = 0;
  std::vector<std::string> sets;
};

struct ScriptStep {
  std::string op, arg;
};

bool parse_size(const std::string& s, int* w, int* h) {
  char x = 0, extra = 0;
  return std::sscanf(s.c_str(), "%d%c%d%c", w, &x, h, &extra) == 3 && x == 'x' && *w > 0 &&
         *h > 0 && *w <= sbrt::kMaxRenderSide && *h <= sbrt::kMaxRenderSide;
}

bool parse_script(const std::string& text, std::deque<ScriptStep>* steps, std::string* error) {
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    const auto colon = token.find(':');
    ScriptStep step{token.substr(0, colon),
                    colon == std::string::npos ? "" : token.substr(colon + 1)};
    static const std::set<std::string> kOps = {"key", "down", "up", "drag", "frames", "shot"};
    if (!kOps.count(step.op) || step.arg.empty()) {
      *error = "--script: bad step \"" + token +
               "\" (expected key:K, down:K, up:K, drag:DX,DY, frames:N or shot:FILE)";
      return false;
    }
    if (step.op == "key" || step.op == "down" || step.op == "up") {
      std::replace(step.arg.begin(), step.arg.end(), '_', ' ');
      if (SDL_GetKeyFromName(step.arg.c_str()) == SDLK_UNKNOWN) {
        *error = "--script: unknown key \"" + step.arg + "\"";
        return false;
      }
    }
    steps->push_back(step);
  }
  return true;
}

void push_key(SDL_Keycode key, bool down) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.key.keysym.sym = key;
  e.key.keysym.scancode = SDL_GetScancodeFromKey(key);
  SDL_PushEvent(&e);
}

void push_left_button(bool down) {
  SDL_Event e{};
  e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
  SDL_PushEvent(&e);
}

void push_drag(int dx, int dy) {
  push_left_button(true);
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.state = SDL_BUTTON_LMASK;
  e.motion.xrel = dx;
  e.motion.yrel = dy;
  SDL_PushEvent(&e);
  push_left_button(false);
}

void* sdl_get_proc(const char* name) {
  return SDL_GL_GetProcAddress(name);
}

// Feeds a --script into SDL's event queue, one drawn frame at a time.
class ScriptPlayer {
 public:
  explicit ScriptPlayer(std::deque<ScriptStep> steps) : steps_(std::move(steps)) {}

  // Pushes the events of the steps before the next drawn frame. Returns false when the script
  // has ended; *shot is the file to save the frame as, or "".
  bool next_frame(std::string* shot) {
    shot->clear();
    while (!steps_.empty()) {
      ScriptStep& step = steps_.front();
      if (step.op == "frames") {  // frames:N
        const int n = std::atoi(step.arg.c_str());
        if (n <= 1) steps_.pop_front();
        if (n > 1) step.arg = std::to_string(n - 1);
        if (n > 0) return true;
        continue;
      }
      const ScriptStep done = step;
      steps_.pop_front();
      if (done.op == "shot") {
        *shot = done.arg;
        return true;
      }
      push(done);
    }
    return false;
  }

 private:
  static void push(const ScriptStep& step) {
    if (step.op == "drag") {
      int dx = 0, dy = 0;
      std::sscanf(step.arg.c_str(), "%d,%d", &dx, &dy);
      push_drag(dx, dy);
      return;
    }
    const SDL_Keycode key = SDL_GetKeyFromName(step.arg.c_str());  // key, down, up
    if (step.op != "up") push_key(key, true);
    if (step.op != "down") push_key(key, false);
  }

  std::deque<ScriptStep> steps_;
};

// The fly-through camera: the thesis's spherical angles plus a position.
struct FlyCamera {
  glm::vec3 eye{0.0f};
  float u = 0.0f, v = 1.5707963f, fov_y = 36.87f;
  sbrt::CameraBasis basis() const { return sbrt::camera_from_angles(eye, u, v, fov_y); }
};

void echo(const std::string& line) {
  std::cout << line << std::endl;
}

// What the user's input changes: the camera, the live settings, time and v-sync. Each change is
// echoed to the terminal.
class Controls {
 public:
  Controls(const Options& o, const sbrt::ManifestView& view, sbrt::LiveSettings* settings)
      : settings_(*settings), vsync_(o.vsync) {
    camera_.eye = view.position;
    sbrt::angles_from_forward(view.target - view.position, &camera_.u, &camera_.v);
    camera_.fov_y = view.fov_y_deg;
    clock_.time = o.time;
    clock_.paused = o.paused;
    SDL_GL_SetSwapInterval(vsync_ ? 1 : 0);
  }

  void handle_events() {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      switch (e.type) {
        case SDL_QUIT:
          quit_ = true;
          break;
        case SDL_KEYDOWN:
          held_.insert(e.key.keysym.sym);
          if (e.key.repeat == 0) on_key(e.key.keysym.sym);
          break;
        case SDL_KEYUP:
          held_.erase(e.key.keysym.sym);
          break;
        case SDL_MOUSEBUTTONDOWN:
        case SDL_MOUSEBUTTONUP:
          if (e.button.button == SDL_BUTTON_LEFT) dragging_ = e.type == SDL_MOUSEBUTTONDOWN;
          break;
        case SDL_MOUSEMOTION:
          look(e.motion);
          break;
        default:
          break;
      }
    }
  }

  // Walks with the held keys for dt seconds and advances the scene's time.
  void advance(double dt) {
    constexpr float kSpeed = 4.0f;  // units per second; the scenes fit in a 100-unit cube
    const float speed = kSpeed * (held_.count(SDLK_LSHIFT) ? 0.2f : 1.0f) * static_cast<float>(dt);
    const sbrt::CameraBasis b = camera_.basis();
    glm::vec3 step(0.0f);
    if (held_.count(SDLK_w)) step += b.forward;
    if (held_.count(SDLK_s)) step -= b.forward;
    if (held_.count(SDLK_d)) step += b.right;
    if (held_.count(SDLK_a)) step -= b.right;
    camera_.eye += step * speed;
    clock_.advance(dt);
  }

  sbrt::CameraBasis camera() const { return camera_.basis(); }
  double time() const { return clock_.time; }
  bool paused() const { return clock_.paused; }
  bool quit() const { return quit_; }

 private:
  void look(const SDL_MouseMotionEvent& motion) {
    if (!dragging_ && (motion.state & SDL_BUTTON_LMASK) == 0) return;
    constexpr float kRadiansPerPixel = 0.005f;
    camera_.u += static_cast<float>(motion.xrel) * kRadiansPerPixel;
    camera_.v =
        std::clamp(camera_.v + static_cast<float>(motion.yrel) * kRadiansPerPixel, 0.01f, 3.14f);
  }

  void on_key(SDL_Keycode key) {
    switch (key) {
      case SDLK_1:
        return echo(settings_.toggle(sbrt::Setting::kShadows));
      case SDLK_g:
        return echo(settings_.toggle(sbrt::Setting::kGlow));
      case SDLK_n:
        return echo(settings_.toggle(sbrt::Setting::kNormalMaps));
      case SDLK_PAGEUP:
      case SDLK_EQUALS:
      case SDLK_PLUS:
      case SDLK_KP_PLUS:
        return echo(settings_.step(sbrt::Setting::kDepth, +1));
      case SDLK_PAGEDOWN:
      case SDLK_MINUS:
      case SDLK_KP_MINUS:
        return echo(settings_.step(sbrt::Setting::kDepth, -1));
      case SDLK_c:
        return echo(settings_.step(sbrt::Setting::kColorMode, +1));
      case SDLK_x:
        return echo(settings_.step(sbrt::Setting::kColorMode, -1));
      case SDLK_p:
        clock_.paused = !clock_.paused;
        return echo(clock_.paused ? "time paused" : "time running");
      case SDLK_v:
        return toggle_vsync();
      case SDLK_ESCAPE:
        quit_ = true;
        return;
      default:
        return;
    }
  }

  void toggle_vsync() {
    vsync_ = !vsync_;
    const std::string state = std::string("v-sync ") + (vsync_ ? "on" : "off");
    if (SDL_GL_SetSwapInterval(vsync_ ? 1 : 0) != 0) {
      echo(state + " refused by the driver: " + SDL_GetError());
    } else {
      echo(state);
    }
  }

  sbrt::LiveSettings& settings_;
  FlyCamera camera_;
  sbrt::SceneClock clock_;
  std::set<SDL_Keycode> held_;
  bool dragging_ = false, vsync_ = true, quit_ = false;
};

double seconds_between(Uint64 from, Uint64 to) {
  return static_cast<double>(to - from) / static_cast<double>(SDL_GetPerformanceFrequency());
}

// The frame loop: input, movement, drawing, screenshots and the FPS in the window title.
class Viewer {
 public:
  Viewer(SDL_Window* window, const sbrt::GlApi& gl, sbrt::TracerProgram* tracer, Controls* controls)
      : window_(window), gl_(gl), tracer_(*tracer), controls_(*controls) {}

  int run(std::deque<ScriptStep> script) {
    const bool scripted = !script.empty();
    ScriptPlayer player(std::move(script));
    const Uint64 started = SDL_GetPerformanceCounter();
    Uint64 last = started, fps_since = started;
    int fps_frames = 0, frames_drawn = 0;
    while (!controls_.quit()) {
      std::string shot;
      if (scripted && !player.next_frame(&shot)) {
        finish_script(started, frames_drawn);
        break;
      }
      controls_.handle_events();
      const Uint64 now = SDL_GetPerformanceCounter();
      controls_.advance(scripted ? 1.0 / 60.0 : seconds_between(last, now));
      last = now;
      if (!draw(shot)) return 1;
      ++fps_frames;
      ++frames_drawn;
      const double since = seconds_between(fps_since, now);
      if (since >= 0.5) {
        update_title(fps_frames / since);
        fps_since = now;
        fps_frames = 0;
      }
    }
    return 0;
  }

 private:
  // The script has ended: keys pushed after the last frame still take effect (and echo), then
  // it says what the title showed.
  void finish_script(Uint64 started, int frames_drawn) {
    controls_.handle_events();
    const double seconds = seconds_between(started, SDL_GetPerformanceCounter());
    update_title(seconds > 0 ? frames_drawn / seconds : 0.0);
    echo(std::string("window title: ") + SDL_GetWindowTitle(window_));
  }

  // Draws a frame, saves it when `shot` names a file, and shows it.
  bool draw(const std::string& shot) {
    int width = 0, height = 0;
    SDL_GL_GetDrawableSize(window_, &width, &height);
    tracer_.draw(controls_.camera(), controls_.time(), width, height);
    if (!shot.empty() && !save(shot, width, height)) return false;
    SDL_GL_SwapWindow(window_);
    return true;
  }

  bool save(const std::string& path, int width, int height) {
    std::string error;
    const std::vector<uint8_t> rgba = sbrt::read_framebuffer_rgba(gl_, width, height);
    if (rgba.empty() || !sbrt::write_png_atomic(path, width, height, rgba.data(), &error)) {
      std::cerr << "error: " << (rgba.empty() ? "cannot read the screenshot back" : error) << "\n";
      return false;
    }
    echo("saved " + path);
    return true;
  }

  void update_title(double fps) {
    char title[256];
    std::snprintf(title, sizeof title, "shaderbake-viewer: %s | %.3g FPS | %s | %s",
                  tracer_.variant().name.c_str(), fps,
                  tracer_.settings().describe(sbrt::Setting::kDepth).c_str(),
                  controls_.paused() ? "paused" : "running");
    SDL_SetWindowTitle(window_, title);
  }

  SDL_Window* window_;
  const sbrt::GlApi& gl_;
  sbrt::TracerProgram& tracer_;
  Controls& controls_;
};

void request_context(const Options& o) {
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  SDL_GL_SetAttribute(SDL_GL_DEPTH_SIZE, 0);
  int major = 0, minor = 0;
  if (!o.gl.empty()) std::sscanf(o.gl.c_str(), "%d.%d", &major, &minor);
  if (o.gles) {
    SDL_SetHint(SDL_HINT_VIDEO_X11_FORCE_EGL, "1");
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_ES);
    if (major == 0) major = 3;
  } else if (o.core) {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
    if (major == 0) major = 3, minor = 3;
  }
  if (major > 0) {
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, major);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, minor);
  }
}

// --script, then --frames and --screenshot as steps after it. Prints why on failure.
bool build_script(const Options& o, std::deque<ScriptStep>* script) {
  std::string text = o.script;
  if (!o.screenshot.empty()) {
    if (o.frames > 1) text += " frames:" + std::to_string(o.frames - 1);
    text += " shot:" + o.screenshot;  // the shot draws the last frame
  } else if (o.frames > 0) {
    text += " frames:" + std::to_string(o.frames);
  }
  std::string error;
  if (!parse_script(text, script, &error)) {
    std::cerr << "error: " << error << "\n";
    return false;
  }
  return true;
}

// Picks and loads the variant for the window's GL context, applies --set and --view, and runs.
int run_in_context(const Options& o, SDL_Window* window, const sbrt::VariantManifest& manifest,
                   std::deque<ScriptStep> script) {
  std::string error;
  sbrt::GlApi gl;
  if (!sbrt::load_gl_api(&gl, &sdl_get_proc, &error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
  const sbrt::ContextInfo info = sbrt::query_context(gl);
  std::cout << "GL_VERSION " << info.version << "; GL_RENDERER " << info.renderer << "\n";
  std::vector<std::string> log;
  auto tracer = sbrt::TracerProgram::load(gl, manifest, info, {o.scene, o.variant}, &log, &error);
  for (const auto& line : log) std::cerr << line << "\n";
  if (!tracer) {
    std::cerr << error << "\n";
    return 1;
  }
  std::cout << tracer->choice() << "\n";
  for (const auto& s : o.sets) {
    if (!tracer->settings().apply_override(s, &error)) {
      std::cerr << "error: --set " << s << ": " << error << "\n";
      return 1;
    }
  }
  const std::string view_name = o.view.empty() ? "default" : o.view;
  const sbrt::ManifestView* view = tracer->variant().find_view(view_name);
  if (view == nullptr) {
    std::cerr << "error: variant " << tracer->variant().name << " has no view \"" << view_name
              << "\"\n";
    return 1;
  }
  Controls controls(o, *view, &tracer->settings());
  return Viewer(window, gl, tracer.get(), &controls).run(std::move(script));
}

int run_viewer(const Options& o) {
  int width = 0, height = 0;
  if (!parse_size(o.size, &width, &height)) {
    std::cerr << "error: --size must be WxH, e.g. 800x600\n";
    return 1;
  }
  std::deque<ScriptStep> script;
  if (!build_script(o, &script)) return 1;
  std::vector<std::string> errors;
  auto manifest = sbrt::load_variant_manifest(o.dir, &errors);
  if (!manifest) {
    for (const auto& e : errors) std::cerr << e << "\n";
    return 1;
  }
  if (SDL_Init(SDL_INIT_VIDEO) != 0) {
    std::cerr << "error: SDL_Init: " << SDL_GetError() << "\n";
    return 1;
  }
  request_context(o);
  SDL_Window* window =
      SDL_CreateWindow("shaderbake-viewer", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width,
                       height, SDL_WINDOW_OPENGL | SDL_WINDOW_RESIZABLE);
  SDL_GLContext context = window ? SDL_GL_CreateContext(window) : nullptr;
  int rc = 1;
  if (context == nullptr) {
    std::cerr << "error: cannot open a GL window: " << SDL_GetError() << "\n";
  } else {
    rc = run_in_context(o, window, *manifest, std::move(script));
    SDL_GL_DeleteContext(context);
  }
  if (window != nullptr) SDL_DestroyWindow(window);
  SDL_Quit();
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"shaderbake-viewer: fly through a built variant directory"};
  Options o;
  app.add_option("dir", o.dir, "Variant directory (with manifest.json)")->required();
  app.add_option("--variant", o.variant, "Run this variant (default: the best for the context)");
  app.add_option("--scene", o.scene, "Scene whose variants to rank (default: the only one)");
  app.add_option("--view", o.view, "Named view to start from (default: the scene camera)");
  app.add_option("--size", o.size, "Window size WxH")->capture_default_str();
  app.add_option("--gl", o.gl, "Context version to request, e.g. 3.3 (ES: 2.0, 3.0)");
  app.add_flag("--core", o.core, "Request a core profile context");
  app.add_flag("--gles", o.gles, "Request an OpenGL ES context (through EGL)");
  app.add_option("--time", o.time, "Scene time to start at");
  app.add_flag("--paused", o.paused, "Start with time paused");
  app.add_flag("!--no-vsync", o.vsync, "Start with v-sync off");
  app.add_option("--set", o.sets, "Live setting to start with, e.g. depth=3, shadows=off");
  app.add_option("--script", o.script, "Unattended steps (see the source's header)");
  app.add_option("--frames", o.frames,
                 "Draw N frames, then quit (with --screenshot: save the last)");
  app.add_option("--screenshot", o.screenshot, "PNG of the last frame");
  CLI11_PARSE(app, argc, argv);
  return run_viewer(o);
}
