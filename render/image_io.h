#pragma once
// PNG in and out (stb_image_write, stb_image) for RGBA8 pixels, rows top first.
#include <cstdint>
#include <string>
#include <vector>

namespace sidestep::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
};

// The PNG file's bytes (empty on failure).
std::vector<unsigned char> encode_png(const Image& image);
// Reads a PNG; false with error set on failure.
bool read_png(const std::string& path, Image& out, std::string& error);

}  // namespace sidestep::render
