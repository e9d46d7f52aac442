#include "osmesa_context.h"

#include <GL/osmesa.h>

namespace sidestep::offscreen {

std::unique_ptr<OsmesaContext> OsmesaContext::create(int width, int height, std::string& error) {
  if (width <= 0 || height <= 0) {
    error = "the image size must be positive";
    return nullptr;
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!ctx) {
    error = "cannot create an OSMesa OpenGL 3.3 core context";
    return nullptr;
  }
  std::unique_ptr<OsmesaContext> c(new OsmesaContext());
  c->context_ = ctx;
  c->buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(ctx, c->buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    error = "cannot make the OSMesa context current";
    return nullptr;
  }
  error.clear();
  return c;
}

OsmesaContext::~OsmesaContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

render::GetProcAddress OsmesaContext::get_proc() const { return &OSMesaGetProcAddress; }

}  // namespace sidestep::offscreen
