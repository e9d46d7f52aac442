#include "gl_api.h"

namespace sidestep::render {

std::string load_gl(GetProcAddress get_proc, GlApi& gl) {
  if (!get_proc) return "no GL loader given";
#define SIDESTEP_GL_LOAD(type, name)                                      \
  gl.name = reinterpret_cast<type>(get_proc("gl" #name));                 \
  if (!gl.name) return "the GL context lacks gl" #name " (need OpenGL 3.3 core)";
  SIDESTEP_GL_FUNCTIONS(SIDESTEP_GL_LOAD)
#undef SIDESTEP_GL_LOAD
  return "";
}

}  // namespace sidestep::render
