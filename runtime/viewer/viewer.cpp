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
#include <stb_image_write.h>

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

#include "runtime/gl_program.h"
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
         *h > 0 && *w <= 8192 && *h <= 8192;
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

void push_drag(int dx, int dy) {
  SDL_Event e{};
  e.type = SDL_MOUSEBUTTONDOWN;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = SDL_PRESSED;
  SDL_PushEvent(&e);
  e = SDL_Event{};
  e.type = SDL_MOUSEMOTION;
  e.motion.state = SDL_BUTTON_LMASK;
  e.motion.xrel = dx;
  e.motion.yrel = dy;
  SDL_PushEvent(&e);
  e = SDL_Event{};
  e.type = SDL_MOUSEBUTTONUP;
  e.button.button = SDL_BUTTON_LEFT;
  e.button.state = SDL_RELEASED;
  SDL_PushEvent(&e);
}

bool write_png(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba,
               std::string* error) {
  std::vector<unsigned char> png;
  auto append = [](void* context, void* data, int size) {
    auto* out = static_cast<std::vector<unsigned char>*>(context);
    out->insert(out->end(), static_cast<unsigned char*>(data),
                static_cast<unsigned char*>(data) + size);
  };
  if (rgba.empty() ||
      !stbi_write_png_to_func(append, &png, width, height, 4, rgba.data(), width * 4)) {
    *error = "cannot encode the screenshot";
    return false;
  }
  // Written beside the target and renamed, so a reader never sees half a file.
  const std::string temp = path + ".tmp";
  FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr || std::fwrite(png.data(), 1, png.size(), f) != png.size() ||
      std::fclose(f) != 0) {
    if (f != nullptr) std::remove(temp.c_str());
    *error = "cannot write " + temp;
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    *error = "cannot write " + path + ": " + ec.message();
    return false;
  }
  return true;
}

void* sdl_get_proc(const char* name) {
  return SDL_GL_GetProcAddress(name);
}

// The fly-through camera: the thesis's spherical angles plus a position.
struct FlyCamera {
  glm::vec3 eye{0.0f};
  float u = 0.0f, v = 1.5707963f, fov_y = 36.87f;
  sbrt::CameraBasis basis() const { return sbrt::camera_from_angles(eye, u, v, fov_y); }
};

class Viewer {
 public:
  Viewer(const Options& o, SDL_Window* window, const sbrt::GlApi& gl, sbrt::TracerProgram* tracer)
      : options_(o), window_(window), gl_(gl), tracer_(tracer) {}

  void start(const sbrt::ManifestView& view) {
    camera_.eye = view.position;
    sbrt::angles_from_forward(view.target - view.position, &camera_.u, &camera_.v);
    camera_.fov_y = view.fov_y_deg;
    clock_.time = options_.time;
    clock_.paused = options_.paused;
    vsync_ = options_.vsync;
    SDL_GL_SetSwapInterval(vsync_ ? 1 : 0);
  }

  int run(std::deque<ScriptStep> script) {
    const bool scripted = !script.empty();
    const Uint64 started = SDL_GetPerformanceCounter();
    Uint64 last = started, fps_since = started;
    int fps_frames = 0, frames_drawn = 0;
    while (!quit_) {
      std::string shot;
      bool draw_needed = !scripted;
      while (scripted && !script.empty() && !draw_needed) {
        ScriptStep& step = script.front();
        if (step.op == "key" || step.op == "down" || step.op == "up") {
          const SDL_Keycode key = SDL_GetKeyFromName(step.arg.c_str());
          if (step.op != "up") push_key(key, true);
          if (step.op != "down") push_key(key, false);
          script.pop_front();
        } else if (step.op == "drag") {
          int dx = 0, dy = 0;
          std::sscanf(step.arg.c_str(), "%d,%d", &dx, &dy);
          push_drag(dx, dy);
          script.pop_front();
        } else if (step.op == "shot") {
          shot = step.arg;
          draw_needed = true;
          script.pop_front();
        } else {  // frames:N
          int n = std::atoi(step.arg.c_str());
          draw_needed = n > 0;
          if (n <= 1) {
            script.pop_front();
          } else {
            step.arg = std::to_string(n - 1);
          }
        }
      }
      if (scripted && !draw_needed) {  // the script has ended: say what the title showed
        handle_events();  // keys pushed after the last frame still take effect (and echo)
        const double seconds = static_cast<double>(SDL_GetPerformanceCounter() - started) /
                               static_cast<double>(SDL_GetPerformanceFrequency());
        update_title(seconds > 0 ? frames_drawn / seconds : 0.0);
        echo(std::string("window title: ") + SDL_GetWindowTitle(window_));
        break;
      }
      handle_events();
      const Uint64 now = SDL_GetPerformanceCounter();
      const double dt = scripted ? 1.0 / 60.0
                                 : static_cast<double>(now - last) /
                                       static_cast<double>(SDL_GetPerformanceFrequency());
      last = now;
      move(static_cast<float>(dt));
      clock_.advance(dt);
      int width = 0, height = 0;
      SDL_GL_GetDrawableSize(window_, &width, &height);
      tracer_->draw(camera_.basis(), clock_.time, width, height);
      if (!shot.empty() && !save(shot, width, height)) return 1;
      SDL_GL_SwapWindow(window_);
      ++fps_frames;
      ++frames_drawn;
      const double since =
          static_cast<double>(now - fps_since) / static_cast<double>(SDL_GetPerformanceFrequency());
      if (since >= 0.5) {
        update_title(fps_frames / since);
        fps_since = now;
        fps_frames = 0;
      }
    }
    return 0;
  }

 private:
  void echo(const std::string& line) { std::cout << line << std::endl; }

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
          if (e.button.button == SDL_BUTTON_LEFT) dragging_ = true;
          break;
        case SDL_MOUSEBUTTONUP:
          if (e.button.button == SDL_BUTTON_LEFT) dragging_ = false;
          break;
        case SDL_MOUSEMOTION:
          if (dragging_ || (e.motion.state & SDL_BUTTON_LMASK) != 0) {
            constexpr float kRadiansPerPixel = 0.005f;
            camera_.u += static_cast<float>(e.motion.xrel) * kRadiansPerPixel;
            camera_.v = std::clamp(camera_.v + static_cast<float>(e.motion.yrel) * kRadiansPerPixel,
                                   0.01f, 3.14f);
          }
          break;
        default:
          break;
      }
    }
  }

  void on_key(SDL_Keycode key) {
    sbrt::LiveSettings& s = tracer_->settings();
    switch (key) {
      case SDLK_1:
        echo(s.toggle(sbrt::Setting::kShadows));
        break;
      case SDLK_g:
        echo(s.toggle(sbrt::Setting::kGlow));
        break;
      case SDLK_n:
        echo(s.toggle(sbrt::Setting::kNormalMaps));
        break;
      case SDLK_PAGEUP:
      case SDLK_EQUALS:
      case SDLK_PLUS:
      case SDLK_KP_PLUS:
        echo(s.step(sbrt::Setting::kDepth, +1));
        break;
      case SDLK_PAGEDOWN:
      case SDLK_MINUS:
      case SDLK_KP_MINUS:
        echo(s.step(sbrt::Setting::kDepth, -1));
        break;
      case SDLK_c:
        echo(s.step(sbrt::Setting::kColorMode, +1));
        break;
      case SDLK_x:
        echo(s.step(sbrt::Setting::kColorMode, -1));
        break;
      case SDLK_p:
        clock_.paused = !clock_.paused;
        echo(clock_.paused ? "time paused" : "time running");
        break;
      case SDLK_v:
        vsync_ = !vsync_;
        if (SDL_GL_SetSwapInterval(vsync_ ? 1 : 0) != 0) {
          echo(std::string("v-sync ") + (vsync_ ? "on" : "off") +
               " refused by the driver: " + SDL_GetError());
        } else {
          echo(std::string("v-sync ") + (vsync_ ? "on" : "off"));
        }
        break;
      case SDLK_ESCAPE:
        quit_ = true;
        break;
      default:
        break;
    }
  }

  void move(float dt) {
    constexpr float kSpeed = 4.0f;  // units per second; the scenes fit in a 100-unit cube
    const float speed = kSpeed * (held_.count(SDLK_LSHIFT) ? 0.2f : 1.0f) * dt;
    const sbrt::CameraBasis b = camera_.basis();
    glm::vec3 step(0.0f);
    if (held_.count(SDLK_w)) step += b.forward;
    if (held_.count(SDLK_s)) step -= b.forward;
    if (held_.count(SDLK_d)) step += b.right;
    if (held_.count(SDLK_a)) step -= b.right;
    camera_.eye += step * speed;
  }

  bool save(const std::string& path, int width, int height) {
    std::string error;
    if (!write_png(path, width, height, sbrt::read_framebuffer_rgba(gl_, width, height), &error)) {
      std::cerr << "error: " << error << "\n";
      return false;
    }
    echo("saved " + path);
    return true;
  }

  void update_title(double fps) {
    char title[256];
    std::snprintf(title, sizeof title, "shaderbake-viewer: %s | %.3g FPS | %s | %s",
                  tracer_->variant().name.c_str(), fps,
                  tracer_->settings().describe(sbrt::Setting::kDepth).c_str(),
                  clock_.paused ? "paused" : "running");
    SDL_SetWindowTitle(window_, title);
  }

  const Options& options_;
  SDL_Window* window_;
  const sbrt::GlApi& gl_;
  sbrt::TracerProgram* tracer_;
  FlyCamera camera_;
  sbrt::SceneClock clock_;
  std::set<SDL_Keycode> held_;
  bool dragging_ = false, vsync_ = true, quit_ = false;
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

int run_viewer(const Options& o) {
  int width = 0, height = 0;
  if (!parse_size(o.size, &width, &height)) {
    std::cerr << "error: --size must be WxH, e.g. 800x600\n";
    return 1;
  }
  std::deque<ScriptStep> script;
  std::string error;
  std::string text = o.script;
  if (!o.screenshot.empty()) {
    if (o.frames > 1) text += " frames:" + std::to_string(o.frames - 1);
    text += " shot:" + o.screenshot;  // the shot draws the last frame
  } else if (o.frames > 0) {
    text += " frames:" + std::to_string(o.frames);
  }
  if (!parse_script(text, &script, &error)) {
    std::cerr << "error: " << error << "\n";
    return 1;
  }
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
    rc = [&] {
      sbrt::GlApi gl;
      if (!sbrt::load_gl_api(&gl, &sdl_get_proc, &error)) {
        std::cerr << "error: " << error << "\n";
        return 1;
      }
      const sbrt::ContextInfo info = sbrt::query_context(gl);
      std::cout << "GL_VERSION " << info.version << "; GL_RENDERER " << info.renderer << "\n";
      std::vector<std::string> log;
      auto tracer =
          sbrt::TracerProgram::load(gl, *manifest, info, {o.scene, o.variant}, &log, &error);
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
      Viewer viewer(o, window, gl, tracer.get());
      viewer.start(*view);
      return viewer.run(std::move(script));
    }();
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
