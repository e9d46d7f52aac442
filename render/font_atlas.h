#pragma once
// A TrueType font (DejaVu Sans) rasterised with stb_truetype at a few pixel
// sizes into one 8-bit coverage atlas, plus a white texel for untextured shapes.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sidestep::render {

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels relative to the pen (y down)
  float u0, v0, u1, v1;
  float advance;         // pixels
};

class FontAtlas {
 public:
  // The sizes (pixel heights) text can be drawn at.
  static constexpr int kSizes[] = {12, 14, 18, 24};

  // Empty error on success.
  static FontAtlas bake(std::span<const unsigned char> ttf, std::string& error);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& pixels() const { return pixels_; }
  float white_u() const { return white_u_; }
  float white_v() const { return white_v_; }

  // The glyph for a code point at the nearest baked size (a box if missing).
  GlyphQuad glyph(char32_t code, int size) const;
  float ascent(int size) const;

 private:
  struct Baked;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> pixels_;
  float white_u_ = 0, white_v_ = 0;
  std::vector<std::vector<GlyphQuad>> ranges_;  // per size, per code point range
  std::vector<float> ascent_;
};

// The advance width of a string at a size, pixels.
float text_width(const FontAtlas& font, std::string_view utf8, int size);

// The text as it is when it fits in max_width pixels at a size, else its longest
// prefix of whole code points that fits with "…" after it (empty if not even that).
std::string fit_text(const FontAtlas& font, std::string_view utf8, int size, float max_width);

// Decode one UTF-8 code point from s at i, advancing i (U+FFFD on bad input).
char32_t next_code_point(std::string_view s, std::size_t& i);

// The font of CMake's SIDESTEP_FONT_FILE (Debian's DejaVu Sans), or $SIDESTEP_FONT.
std::vector<unsigned char> read_default_font(std::string& error);

}  // namespace sidestep::render
