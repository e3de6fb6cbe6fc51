// Shared by the GL host tests (tests/unit/runtime/gl_host_test.cpp, gl_fresh_process_test.cpp):
// a red (or half red) fullscreen draw in each GLSL dialect, the checks on what the host reads
// back.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/gl_api.h"
#include "runtime/gl_program.h"

namespace sbrt {

struct Dialect {
  const char* vertex;
  const char* fragment_red;
  // Red where gl_FragCoord.y > u_height / 2 (the top half in GL's bottom-up window space).
  const char* fragment_top_red;
};

inline const Dialect kGlsl120 = {
    "#version 120\nattribute vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 120\nvoid main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 120\nuniform float u_height;\n"
    "void main() {\n"
    "  gl_FragColor = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                                 : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

inline const Dialect kGlsl330 = {
    "#version 330 core\nlayout(location = 0) in vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 330 core\nout vec4 o_color;\nvoid main() { o_color = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 330 core\nuniform float u_height;\nout vec4 o_color;\n"
    "void main() {\n"
    "  o_color = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                            : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

inline const Dialect kEssl100 = {
    "#version 100\nattribute vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 100\nprecision mediump float;\n"
    "void main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 100\nprecision mediump float;\nuniform float u_height;\n"
    "void main() {\n"
    "  gl_FragColor = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                                 : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

inline const Dialect kEssl300 = {
    "#version 300 es\nin vec2 a_pos;\n"
    "void main() { gl_Position = vec4(a_pos, 0.0, 1.0); }\n",
    "#version 300 es\nprecision mediump float;\nout vec4 o_color;\n"
    "void main() { o_color = vec4(1.0, 0.0, 0.0, 1.0); }\n",
    "#version 300 es\nprecision mediump float;\nuniform float u_height;\nout vec4 o_color;\n"
    "void main() {\n"
    "  o_color = gl_FragCoord.y > u_height * 0.5 ? vec4(1.0, 0.0, 0.0, 1.0)\n"
    "                                            : vec4(0.0, 0.0, 1.0, 1.0);\n"
    "}\n",
};

// Clears to transparent black, then draws `fragment` over the whole target.
inline ::testing::AssertionResult draw_fullscreen(const GlApi& gl, const char* vertex,
                                                  const char* fragment, int height) {
  const CompileResult program = compile_program(gl, vertex, fragment, {{"a_pos", 0}});
  if (!program.ok) return ::testing::AssertionFailure() << "compile failed:\n" << program.log;
  FullscreenQuad quad;
  std::string error;
  if (!quad.create(gl, &error)) return ::testing::AssertionFailure() << error;
  gl.UseProgram(program.program);
  const GLint u_height = gl.GetUniformLocation(program.program, "u_height");
  if (u_height >= 0) gl.Uniform1f(u_height, static_cast<float>(height));
  gl.ClearColor(0, 0, 0, 0);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  quad.draw(gl);
  const GLenum err = take_gl_errors(gl);
  quad.destroy(gl);
  gl.UseProgram(0);
  gl.DeleteProgram(program.program);
  if (err != GL_NO_ERROR) return ::testing::AssertionFailure() << gl_error_string(err);
  return ::testing::AssertionSuccess();
}

using Rgba = std::array<uint8_t, 4>;
constexpr Rgba kRed = {255, 0, 0, 255};
constexpr Rgba kBlue = {0, 0, 255, 255};

inline Rgba pixel(const std::vector<uint8_t>& rgba, int width, int x, int y) {
  const size_t i =
      (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

// Checks rows [y0, y1) of a top-row-first image against one colour.
inline ::testing::AssertionResult rows_are(const std::vector<uint8_t>& rgba, int width, int height,
                                           int y0, int y1, Rgba want) {
  if (rgba.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
    return ::testing::AssertionFailure() << "image has " << rgba.size() << " bytes";
  }
  for (int y = y0; y < y1; ++y) {
    for (int x = 0; x < width; ++x) {
      const Rgba got = pixel(rgba, width, x, y);
      if (got != want) {
        return ::testing::AssertionFailure()
               << "pixel (" << x << ", " << y << ") is " << int{got[0]} << "," << int{got[1]} << ","
               << int{got[2]} << "," << int{got[3]};
      }
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace sbrt
