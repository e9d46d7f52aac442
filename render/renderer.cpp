#include "renderer.h"

#include <cmath>
#include <cstddef>

#include "legend.h"
#include "painters.h"
#include "render/shaders.h"  // generated from assets/shaders/

namespace sidestep::render {

namespace {

std::string compile(const GlApi& gl, GLenum kind, const char* source, GLuint& shader) {
  shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return "";
  char log[1024] = {};
  gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
  return std::string("shader compilation failed: ") + log;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(GetProcAddress get_proc,
                                           std::span<const unsigned char> font_ttf,
                                           std::string& error) {
  std::unique_ptr<Renderer> r(new Renderer());
  error = r->init(get_proc, font_ttf);
  if (!error.empty()) return nullptr;
  return r;
}

Renderer::Batch Renderer::make_batch() {
  GLuint vao = 0, vbo = 0;
  gl_.GenVertexArrays(1, &vao);
  gl_.GenBuffers(1, &vbo);
  gl_.BindVertexArray(vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  gl_.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, x)));
  gl_.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, u)));
  gl_.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                          reinterpret_cast<void*>(offsetof(Vertex, colour)));
  for (GLuint a = 0; a < 3; ++a) gl_.EnableVertexAttribArray(a);
  gl_.BindVertexArray(0);
  return {vao, vbo};
}

std::string Renderer::init(GetProcAddress get_proc, std::span<const unsigned char> font_ttf) {
  if (std::string err = load_gl(get_proc, gl_); !err.empty()) return err;
  std::string err;
  font_ = std::make_unique<FontAtlas>(FontAtlas::bake(font_ttf, err));
  if (!err.empty()) return err;
  list_ = std::make_unique<DrawList>(*font_);

  GLuint vs = 0, fs = 0;
  if (err = compile(gl_, GL_VERTEX_SHADER, kVertexShader, vs); !err.empty()) return err;
  if (err = compile(gl_, GL_FRAGMENT_SHADER, kFragmentShader, fs); !err.empty()) return err;
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    gl_.GetProgramInfoLog(program_, sizeof log, nullptr, log);
    return std::string("shader link failed: ") + log;
  }
  size_uniform_ = gl_.GetUniformLocation(program_, "framebuffer_size");

  GLuint tex = 0;
  gl_.GenTextures(1, &tex);
  texture_ = tex;
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font_->width(), font_->height(), 0, GL_RED,
                 GL_UNSIGNED_BYTE, font_->pixels().data());
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (gl_.GetError() != GL_NO_ERROR) return "OpenGL error while creating the renderer";
  return "";
}

Renderer::~Renderer() {
  if (!gl_.DeleteProgram) return;  // never initialised
  const GLuint tex = texture_;
  if (program_) gl_.DeleteProgram(program_);
  for (const Batch& b : batches_) {
    const GLuint vao = b.vao, vbo = b.vbo;
    gl_.DeleteBuffers(1, &vbo);
    gl_.DeleteVertexArrays(1, &vao);
  }
  if (tex) gl_.DeleteTextures(1, &tex);
}

void Renderer::begin_frame(int width, int height, float pixel_ratio) {
  next_batch_ = 0;
  fb_width_ = width, fb_height_ = height, pixel_ratio_ = pixel_ratio > 0.0f ? pixel_ratio : 1.0f;
  gl_.Viewport(0, 0, physical(width), physical(height));
  gl_.Disable(GL_SCISSOR_TEST);
  const Rgba bg = palette::background;
  gl_.ClearColor(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
}

void Renderer::submit(const DrawList& list) {
  if (list.vertices().empty()) return;
  gl_.Viewport(0, 0, physical(fb_width_), physical(fb_height_));
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_CULL_FACE);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.UseProgram(program_);
  gl_.Uniform2f(size_uniform_, static_cast<float>(fb_width_), static_cast<float>(fb_height_));
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, texture_);
  if (next_batch_ == 32) next_batch_ = 0;  // a caller that never calls begin_frame
  if (next_batch_ == batches_.size()) batches_.push_back(make_batch());
  const Batch& batch = batches_[next_batch_++];
  gl_.BindVertexArray(batch.vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, batch.vbo);
  const auto& v = list.vertices();
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(),
                 GL_STREAM_DRAW);
  gl_.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(v.size()));
  gl_.BindVertexArray(0);
}

void Renderer::draw(const FrameInput& in, const Viewport& vp, const Camera& cam) {
  list_->clear();
  paint_frame(*list_, in, vp, cam);
  submit(*list_);
  list_->clear();
}

int Renderer::legend_height(int width, const DrawOptions& options) const {
  return static_cast<int>(std::ceil(render::legend_height(*font_, static_cast<float>(width),
                                                          legend_items(options))));
}

void Renderer::draw_legend(const Viewport& strip, const DrawOptions& options) {
  list_->clear();
  paint_legend(*list_, {static_cast<float>(strip.x), static_cast<float>(strip.y)},
               static_cast<float>(strip.width), legend_items(options));
  submit(*list_);
  list_->clear();
}

void Renderer::draw_figure(const FigureInput& in, const Viewport& vp) {
  list_->clear();
  paint_figure(*list_, in, vp);
  submit(*list_);
  list_->clear();
}

}  // namespace sidestep::render
