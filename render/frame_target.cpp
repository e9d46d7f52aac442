#include "frame_target.h"

#include <algorithm>
#include <cstring>

namespace sidestep::render {

FrameTarget::FrameTarget(const GlApi& gl, int width, int height, int scale, int samples)
    : gl_(gl), width_(width), height_(height), scale_(std::clamp(scale, 1, 2)) {
  GLint max_samples = 0;
  gl_.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples = std::clamp(samples, 0, static_cast<int>(max_samples));
  direct_ = samples == 0 && scale_ == 1;
  GLuint ids[2] = {0, 0};
  gl_.GenFramebuffers(2, ids);
  msaa_fbo_ = ids[0], resolve_fbo_ = ids[1];
  gl_.GenRenderbuffers(2, ids);
  msaa_colour_ = ids[0], resolve_colour_ = ids[1];

  gl_.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour_);
  gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width * scale_,
                                     height * scale_);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour_);
  if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    error_ = "cannot create a multisampled framebuffer of " + std::to_string(width) + "x" +
             std::to_string(height);

  gl_.BindRenderbuffer(GL_RENDERBUFFER, resolve_colour_);
  gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              resolve_colour_);
  if (error_.empty() && gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    error_ = "cannot create a framebuffer of " + std::to_string(width) + "x" +
             std::to_string(height);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
}

FrameTarget::~FrameTarget() {
  GLuint fbos[2] = {msaa_fbo_, resolve_fbo_}, rbs[2] = {msaa_colour_, resolve_colour_};
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl_.DeleteFramebuffers(2, fbos);
  gl_.DeleteRenderbuffers(2, rbs);
}

void FrameTarget::bind() { gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_); }

void FrameTarget::read_rgba(std::vector<std::uint8_t>& out) {
  if (direct_) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
  } else {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    // Halving with linear filtering averages each 2x2 block (a box filter).
    gl_.BlitFramebuffer(0, 0, width_ * scale_, height_ * scale_, 0, 0, width_, height_,
                        GL_COLOR_BUFFER_BIT, scale_ > 1 ? GL_LINEAR : GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  }
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  rows_.resize(row * static_cast<std::size_t>(height_));
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows_.data());
  out.resize(rows_.size());
  for (int y = 0; y < height_; ++y)  // GL's rows are bottom first
    std::memcpy(out.data() + row * static_cast<std::size_t>(y),
                rows_.data() + row * static_cast<std::size_t>(height_ - 1 - y), row);
  gl_.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_);
}

}  // namespace sidestep::render
