#pragma once
// A headless context, renderer and framebuffer for the render tests.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "render/offscreen/osmesa_context.h"
#include "render/frame_target.h"
#include "render/image_io.h"
#include "render/renderer.h"

namespace sidestep::testing {

struct OffscreenRenderer {
  std::unique_ptr<offscreen::OsmesaContext> context;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<render::FrameTarget> target;

  // scale 1: no supersampling, so a pixel is exactly what was drawn there.
  std::string open(int width, int height, int scale = 1) {
    std::string err;
    context = offscreen::OsmesaContext::create(width, height, err);
    if (!context) return err;
    const auto font = render::read_default_font(err);
    if (!err.empty()) return err;
    renderer = render::Renderer::create(context->get_proc(), font, err);
    if (!renderer) return err;
    target = std::make_unique<render::FrameTarget>(renderer->gl(), width, height, scale);
    target->bind();
    return target->error();
  }

  render::Image read() {
    render::Image img{target->width(), target->height(), {}};
    target->read_rgba(img.rgba);
    return img;
  }
};

inline render::Rgba pixel(const render::Image& img, int x, int y) {
  const std::size_t k = (static_cast<std::size_t>(y) * img.width + x) * 4;
  return {img.rgba[k], img.rgba[k + 1], img.rgba[k + 2], img.rgba[k + 3]};
}

inline int colour_distance(render::Rgba a, render::Rgba b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

}  // namespace sidestep::testing
