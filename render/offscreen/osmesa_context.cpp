#include "osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <type_traits>

namespace sidestep::offscreen {

namespace {

// OSMesa is loaded when the first context is made, not linked: linking it pulls in
// LLVM, whose relocations cost every `sidestep` start about 0.06 s, rendering or not.
constexpr const char* kLibrary = "libOSMesa.so.8";

struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
};

// Never unloaded (RTLD_NODELETE): LLVM does not survive dlclose.
bool load_api(OsmesaApi& api, std::string& error) {
  void* lib = dlopen(kLibrary, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (!lib) {
    const char* why = dlerror();
    error = std::string("cannot load ") + kLibrary + " (Debian package libosmesa6): " +
            (why ? why : "unknown error");
    return false;
  }
  auto find = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
    if (!fn) error = std::string(kLibrary) + " has no " + name;
    return fn != nullptr;
  };
  return find(api.create, "OSMesaCreateContextAttribs") && find(api.make_current, "OSMesaMakeCurrent") &&
         find(api.destroy, "OSMesaDestroyContext") && find(api.get_proc, "OSMesaGetProcAddress");
}

}  // namespace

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
  OsmesaApi api;
  if (!load_api(api, error)) return nullptr;
  OSMesaContext ctx = api.create(attributes, nullptr);
  if (!ctx) {
    error = "cannot create an OSMesa OpenGL 3.3 core context";
    return nullptr;
  }
  std::unique_ptr<OsmesaContext> c(new OsmesaContext());
  c->context_ = ctx;
  c->destroy_ = api.destroy;
  c->get_proc_ = api.get_proc;
  c->buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!api.make_current(ctx, c->buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    error = "cannot make the OSMesa context current";
    return nullptr;
  }
  error.clear();
  return c;
}

OsmesaContext::~OsmesaContext() {
  if (context_) destroy_(context_);
}

render::GetProcAddress OsmesaContext::get_proc() const { return get_proc_; }

}  // namespace sidestep::offscreen
