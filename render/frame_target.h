#pragma once
// An offscreen framebuffer to draw into and read back as RGBA8, top row first.
// Antialiasing by supersampling: drawn at `scale` times the size (pass scale() to
// Renderer::begin_frame as the pixel ratio) and filtered down on read (on llvmpipe
// this is several times faster than 4x MSAA). It creates no context.
#include <cstdint>
#include <string>
#include <vector>

#include "gl_api.h"

namespace sidestep::render {

class FrameTarget {
 public:
  // Needs a current context; check error() after constructing.
  // scale 1 or 2 (2x2 supersampling); samples > 0 adds multisampling as well.
  FrameTarget(const GlApi& gl, int width, int height, int scale = 2, int samples = 0);
  ~FrameTarget();
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;

  const std::string& error() const { return error_; }
  int width() const { return width_; }
  int height() const { return height_; }
  float scale() const { return static_cast<float>(scale_); }
  void bind();  // draw into it
  // Resolves the samples and reads the pixels: width * height * 4 bytes, rows top first.
  void read_rgba(std::vector<std::uint8_t>& out);

 private:
  const GlApi& gl_;
  int width_, height_, scale_;
  bool direct_ = false;  // one sample, no supersampling: read the drawn buffer itself
  unsigned msaa_fbo_ = 0, msaa_colour_ = 0, resolve_fbo_ = 0, resolve_colour_ = 0;
  std::vector<std::uint8_t> rows_;
  std::string error_;
};

}  // namespace sidestep::render
