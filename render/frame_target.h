#pragma once
// An offscreen framebuffer to draw into (4x multisampled) and read back as RGBA8,
// top row first. It lives in whatever context is current; it creates no context.
#include <cstdint>
#include <string>
#include <vector>

#include "gl_api.h"

namespace sidestep::render {

class FrameTarget {
 public:
  // Needs a current context; check error() after constructing.
  FrameTarget(const GlApi& gl, int width, int height, int samples = 4);
  ~FrameTarget();
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;

  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }
  void bind();  // draw into it
  // Resolves the samples and reads the pixels: width * height * 4 bytes, rows top first.
  void read_rgba(std::vector<std::uint8_t>& out);

 private:
  const GlApi& gl_;
  int width_, height_;
  unsigned msaa_fbo_ = 0, msaa_colour_ = 0, resolve_fbo_ = 0, resolve_colour_ = 0;
  std::vector<std::uint8_t> rows_;
  std::string error_;
};

}  // namespace sidestep::render
