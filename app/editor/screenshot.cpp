#include "screenshot.h"

#include <GLFW/glfw3.h>  // GL/gl.h: glReadPixels is GL 1.0

#include <cstring>
#include <vector>

#include "core/scenario_io.h"
#include "stb_image_write.h"

namespace sidestep::editor {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string save_screenshot(const std::string& path, int width, int height) {
  if (width <= 0 || height <= 0) return path + ": the window has no pixels";
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<unsigned char> pixels(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  // GL's rows go bottom up; PNG's top down.
  std::vector<unsigned char> flipped(pixels.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(&flipped[static_cast<std::size_t>(y) * row],
                &pixels[static_cast<std::size_t>(height - 1 - y) * row], row);
  for (std::size_t k = 3; k < flipped.size(); k += 4) flipped[k] = 255;  // opaque
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, width, height, 4, flipped.data(),
                              static_cast<int>(row)))
    return path + ": could not encode the PNG";
  return write_file_atomically(path, png);
}

}  // namespace sidestep::editor
