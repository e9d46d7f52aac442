#pragma once
// A headless OpenGL core-profile context on OSMesa (llvmpipe): no display, no X.
// The only place that knows about OSMesa; render/ sees it through get_proc().
#include <memory>
#include <string>
#include <vector>

#include "render/gl_api.h"

struct osmesa_context;  // GL/osmesa.h: typedef struct osmesa_context* OSMesaContext

namespace sidestep::offscreen {

class OsmesaContext {
 public:
  // Creates an OpenGL >= 3.3 core context and makes it current; null and error on failure.
  static std::unique_ptr<OsmesaContext> create(int width, int height, std::string& error);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  render::GetProcAddress get_proc() const;

 private:
  OsmesaContext() = default;
  osmesa_context* context_ = nullptr;
  void (*destroy_)(osmesa_context*) = nullptr;  // OSMesaDestroyContext, loaded at run time
  render::GetProcAddress get_proc_ = nullptr;    // OSMesaGetProcAddress
  std::vector<unsigned char> buffer_;  // the default framebuffer's memory
};

}  // namespace sidestep::offscreen
