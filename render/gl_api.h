#pragma once
// The OpenGL 3.3-core functions the renderer uses, loaded through the entry point's
// get-proc-address (OSMesaGetProcAddress, glfwGetProcAddress), so render/ links
// against no GL library. A table owned by the Renderer, not a global.
#include <string>

#include <GL/glcorearb.h>

namespace sidestep::render {

// The entry point's loader: returns the address of a GL function or null. Both
// OSMesaGetProcAddress and glfwGetProcAddress have exactly this type.
using GlProc = void (*)();
using GetProcAddress = GlProc (*)(const char* name);

#define SIDESTEP_GL_FUNCTIONS(X)                                              \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                    \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                      \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                          \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                              \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                        \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                            \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                \
  X(PFNGLBUFFERDATAPROC, BufferData)                                          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                  \
  X(PFNGLCLEARPROC, Clear)                                                    \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                          \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                    \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                    \
  X(PFNGLCREATESHADERPROC, CreateShader)                                      \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                    \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                          \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                    \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                        \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                      \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                  \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                          \
  X(PFNGLDISABLEPROC, Disable)                                                \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                          \
  X(PFNGLENABLEPROC, Enable)                                                  \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                \
  X(PFNGLFINISHPROC, Finish)                                                  \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                          \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                              \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                        \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                \
  X(PFNGLGETERRORPROC, GetError)                                              \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                        \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                            \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                      \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                              \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                        \
  X(PFNGLGETSTRINGPROC, GetString)                                            \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                          \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                        \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                        \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                          \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                        \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)  \
  X(PFNGLSCISSORPROC, Scissor)                                                \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                      \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                          \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                    \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                            \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                            \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                          \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                        \
  X(PFNGLVIEWPORTPROC, Viewport)

struct GlApi {
#define SIDESTEP_GL_MEMBER(type, name) type name = nullptr;
  SIDESTEP_GL_FUNCTIONS(SIDESTEP_GL_MEMBER)
#undef SIDESTEP_GL_MEMBER
};

// Fills every entry; returns "" or an error naming the first missing function.
std::string load_gl(GetProcAddress get_proc, GlApi& gl);

}  // namespace sidestep::render
