#include "image_io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace sidestep::render {

namespace {
void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  const auto* bytes = static_cast<const unsigned char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}
}  // namespace

std::vector<unsigned char> encode_png(const Image& image) {
  std::vector<unsigned char> out;
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    return out;
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4))
    out.clear();
  return out;
}

bool read_png(const std::string& path, Image& out, std::string& error) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) {
    error = path + ": cannot read the PNG (" + (stbi_failure_reason() ? stbi_failure_reason() : "?") + ")";
    return false;
  }
  out.width = w, out.height = h;
  out.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return true;
}

}  // namespace sidestep::render
