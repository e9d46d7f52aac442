#include "screenshot.h"

#include <cstring>
#include <vector>

#include "core/scenario_io.h"
#include "render/image_io.h"

namespace sidestep::editor {

std::string save_screenshot(const render::GlApi& gl, const std::string& path, int width,
                            int height) {
  if (width <= 0 || height <= 0) return path + ": the window has no pixels";
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  std::vector<unsigned char> pixels(row * static_cast<std::size_t>(height));
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  // GL's rows go bottom up; PNG's top down.
  render::Image image{width, height, std::vector<std::uint8_t>(pixels.size())};
  std::vector<std::uint8_t>& flipped = image.rgba;
  for (int y = 0; y < height; ++y)
    std::memcpy(&flipped[static_cast<std::size_t>(y) * row],
                &pixels[static_cast<std::size_t>(height - 1 - y) * row], row);
  for (std::size_t k = 3; k < flipped.size(); k += 4) flipped[k] = 255;  // opaque
  const std::vector<unsigned char> png = render::encode_png(image);
  if (png.empty()) return path + ": could not encode the PNG";
  return write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace sidestep::editor
