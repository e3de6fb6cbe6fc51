#include "runtime/hosts/render_target.h"

#include <cstdio>

#include "runtime/gl_program.h"

namespace sbrt {

bool RenderTarget::create(const GlApi& gl, int width, int height, bool sized_rgba8,
                          std::string* error) {
  sized_rgba8_ = sized_rgba8;
  gl.GenTextures(1, &color_texture_);
  gl.GenFramebuffers(1, &framebuffer_);
  if (color_texture_ == 0 || framebuffer_ == 0) {
    *error = "could not create the render target: " + gl_error_string(take_gl_errors(gl));
    return false;
  }
  gl.BindTexture(GL_TEXTURE_2D, color_texture_);
  // ES 2.0 only accepts non-power-of-two textures with clamping and no mipmaps.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);
  return allocate(gl, width, height, error);
}

bool RenderTarget::resize(const GlApi& gl, int width, int height, std::string* error) {
  if (allocate(gl, width, height, error)) return true;
  std::string ignored;
  allocate(gl, width_, height_, &ignored);
  return false;
}

bool RenderTarget::allocate(const GlApi& gl, int width, int height, std::string* error) {
  take_gl_errors(gl);
  gl.BindTexture(GL_TEXTURE_2D, color_texture_);
  const GLint internal_format = sized_rgba8_ ? GL_RGBA8 : GL_RGBA;
  gl.TexImage2D(GL_TEXTURE_2D, 0, internal_format, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                nullptr);
  // Unbound so that the caller's texture calls cannot touch the render target.
  gl.BindTexture(GL_TEXTURE_2D, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_texture_, 0);
  const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  const GLenum gl_error = take_gl_errors(gl);
  if (status != GL_FRAMEBUFFER_COMPLETE || gl_error != GL_NO_ERROR) {
    char code[16] = {};
    std::snprintf(code, sizeof(code), "0x%04X", status);
    *error = "render target " + std::to_string(width) + "x" + std::to_string(height) +
             " is unusable: framebuffer status " + code + ", " + gl_error_string(gl_error);
    return false;
  }
  gl.Viewport(0, 0, width, height);
  width_ = width;
  height_ = height;
  return true;
}

bool FboHost::resize(int width, int height) {
  std::string ignored;
  if (!check_surface_size(width, height, &ignored)) return false;
  return target_.resize(gl_, width, height, &ignored);
}

std::vector<uint8_t> FboHost::read_rgba() const {
  return read_framebuffer_rgba(gl_, target_.width(), target_.height());
}

}  // namespace sbrt
