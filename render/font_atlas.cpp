#include "font_atlas.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

// Our own static copy of stb_truetype (the chart canvas has another).
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>

namespace sidestep::render {

namespace {

struct CodeRange {
  char32_t first;
  int count;
};
// ASCII, Latin-1 signs (degree, plus-minus, middle dot, times), Greek, dashes and
// bullets, arrows, the minus sign.
constexpr CodeRange kRanges[] = {{0x20, 95},   {0xB0, 16},  {0x391, 57},
                                 {0x2010, 24}, {0x2190, 4}, {0x2212, 1}};
constexpr int kAtlasWidth = 1024, kAtlasHeight = 512;
constexpr int kWhiteRows = 4;  // rows below the packed area, kept white

}  // namespace

char32_t next_code_point(std::string_view s, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i++);
  if (c < 0x80) return c;
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  char32_t code = c & (0x3F >> extra);
  for (; extra > 0; --extra) {
    if (i >= s.size() || (byte(i) & 0xC0) != 0x80) return 0xFFFD;
    code = (code << 6) | (byte(i++) & 0x3F);
  }
  return code;
}

FontAtlas FontAtlas::bake(std::span<const unsigned char> ttf, std::string& error) {
  FontAtlas f;
  error.clear();
  stbtt_fontinfo info;
  if (ttf.empty() || !stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0))) {
    error = "cannot read the font (not a TrueType file)";
    return f;
  }
  f.width_ = kAtlasWidth, f.height_ = kAtlasHeight + kWhiteRows;
  f.pixels_.assign(static_cast<std::size_t>(f.width_) * f.height_, 0);
  stbtt_pack_context pc;
  if (!stbtt_PackBegin(&pc, f.pixels_.data(), kAtlasWidth, kAtlasHeight, kAtlasWidth, 1, nullptr)) {
    error = "cannot start packing the font atlas";
    return f;
  }
  const int range_count = static_cast<int>(std::size(kRanges));
  std::vector<std::vector<stbtt_packedchar>> packed;
  for (int size : kSizes) {
    std::vector<stbtt_pack_range> ranges(range_count);
    const std::size_t first = packed.size();
    for (int r = 0; r < range_count; ++r) packed.emplace_back(kRanges[r].count);
    for (int r = 0; r < range_count; ++r) {
      ranges[r] = {};
      ranges[r].font_size = static_cast<float>(size);
      ranges[r].first_unicode_codepoint_in_range = static_cast<int>(kRanges[r].first);
      ranges[r].num_chars = kRanges[r].count;
      ranges[r].chardata_for_range = packed[first + r].data();
    }
    if (!stbtt_PackFontRanges(&pc, ttf.data(), 0, ranges.data(), range_count)) {
      stbtt_PackEnd(&pc);
      error = "the font atlas is too small for the glyphs";
      return f;
    }
    int ascent = 0, descent = 0, gap = 0;
    stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
    f.ascent_.push_back(static_cast<float>(ascent) * stbtt_ScaleForPixelHeight(&info, static_cast<float>(size)));
  }
  stbtt_PackEnd(&pc);
  for (std::size_t k = static_cast<std::size_t>(kAtlasWidth) * kAtlasHeight; k < f.pixels_.size(); ++k)
    f.pixels_[k] = 255;
  f.white_u_ = 2.0f / static_cast<float>(f.width_);
  f.white_v_ = (static_cast<float>(kAtlasHeight) + 2.0f) / static_cast<float>(f.height_);

  for (std::size_t k = 0; k < packed.size(); ++k) {
    std::vector<GlyphQuad> quads;
    for (int c = 0; c < static_cast<int>(packed[k].size()); ++c) {
      float x = 0, y = 0;
      stbtt_aligned_quad q;
      stbtt_GetPackedQuad(packed[k].data(), f.width_, f.height_, c, &x, &y, &q, 1);
      quads.push_back({q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1, x});
    }
    f.ranges_.push_back(std::move(quads));
  }
  return f;
}

float text_width(const FontAtlas& font, std::string_view s, int size) {
  float w = 0.0f;
  for (std::size_t i = 0; i < s.size();) w += font.glyph(next_code_point(s, i), size).advance;
  return w;
}

std::string fit_text(const FontAtlas& font, std::string_view s, int size, float max_width) {
  if (text_width(font, s, size) <= max_width) return std::string(s);
  constexpr std::string_view kEllipsis = "\u2026";
  const float room = max_width - text_width(font, kEllipsis, size);
  if (room < 0.0f) return {};
  float w = 0.0f;
  std::size_t end = 0;  // bytes of the prefix that fits
  for (std::size_t i = 0; i < s.size();) {
    w += font.glyph(next_code_point(s, i), size).advance;
    if (w > room) break;
    end = i;
  }
  return std::string(s.substr(0, end)) + std::string(kEllipsis);
}

static int nearest_size_index(int size) {
  int best = 0;
  for (int k = 0; k < static_cast<int>(std::size(FontAtlas::kSizes)); ++k)
    if (std::abs(FontAtlas::kSizes[k] - size) < std::abs(FontAtlas::kSizes[best] - size)) best = k;
  return best;
}

GlyphQuad FontAtlas::glyph(char32_t code, int size) const {
  const std::size_t s = static_cast<std::size_t>(nearest_size_index(size));
  const std::size_t per_size = std::size(kRanges);
  if (ranges_.size() < (s + 1) * per_size) return {};
  for (std::size_t r = 0; r < per_size; ++r) {
    const CodeRange& range = kRanges[r];
    if (code >= range.first && code < range.first + static_cast<char32_t>(range.count))
      return ranges_[s * per_size + r][code - range.first];
  }
  return glyph(U'?', size);
}

float FontAtlas::ascent(int size) const {
  const std::size_t s = static_cast<std::size_t>(nearest_size_index(size));
  return s < ascent_.size() ? ascent_[s] : static_cast<float>(size);
}

std::vector<unsigned char> read_default_font(std::string& error) {
  std::string path = SIDESTEP_FONT;
  if (const char* env = std::getenv("SIDESTEP_FONT"); env && *env) path = env;
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  error = bytes.empty() ? path + ": cannot read the font" : "";
  return bytes;
}

}  // namespace sidestep::render
