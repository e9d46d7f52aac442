#include "canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "core/scenario_io.h"

// Private (static) copies of the stb implementations: no symbol can clash with
// another module of the project that compiles its own.
#define STBTT_STATIC
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb/stb_truetype.h>
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace sidestep::chart {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3) {
  for (std::size_t i = 0; i < rgb.size(); i += 3) rgb[i] = fill.r, rgb[i + 1] = fill.g, rgb[i + 2] = fill.b;
}

void blend(Image& img, int x, int y, Rgb c, double coverage) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height || coverage <= 0.0) return;
  const double a = std::min(1.0, coverage);
  std::uint8_t* p = &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] + a * (c.r - p[0])));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] + a * (c.g - p[1])));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] + a * (c.b - p[2])));
}

void fill_rect(Image& img, double x0, double y0, double x1, double y1, Rgb c) {
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  for (int y = static_cast<int>(std::floor(y0)); y < static_cast<int>(std::ceil(y1)); ++y)
    for (int x = static_cast<int>(std::floor(x0)); x < static_cast<int>(std::ceil(x1)); ++x) {
      const double cx = std::min<double>(x + 1, x1) - std::max<double>(x, x0);
      const double cy = std::min<double>(y + 1, y1) - std::max<double>(y, y0);
      blend(img, x, y, c, cx * cy);
    }
}

void draw_line(Image& img, double x0, double y0, double x1, double y1, double width, Rgb c) {
  const double h = width / 2.0;
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1) - h - 1));
  const int xb = static_cast<int>(std::ceil(std::max(x0, x1) + h + 1));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1) - h - 1));
  const int yb = static_cast<int>(std::ceil(std::max(y0, y1) + h + 1));
  for (int y = std::max(ya, 0); y <= std::min(yb, img.height - 1); ++y)
    for (int x = std::max(xa, 0); x <= std::min(xb, img.width - 1); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double d = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
      blend(img, x, y, c, std::clamp(h + 0.5 - d, 0.0, 1.0));
    }
}

void fill_circle(Image& img, double cx, double cy, double r, Rgb c) {
  for (int y = static_cast<int>(cy - r - 1); y <= static_cast<int>(cy + r + 1); ++y)
    for (int x = static_cast<int>(cx - r - 1); x <= static_cast<int>(cx + r + 1); ++x)
      blend(img, x, y, c, std::clamp(r + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy), 0.0, 1.0));
}

namespace {

bool inside(const std::vector<double>& xy, double px, double py) {
  bool in = false;
  const std::size_t n = xy.size() / 2;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
    if ((yi > py) != (yj > py) && px < (xj - xi) * (py - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

}  // namespace

void fill_polygon(Image& img, const std::vector<double>& xy, Rgb c) {
  if (xy.size() < 6) return;
  double x0 = xy[0], x1 = xy[0], y0 = xy[1], y1 = xy[1];
  for (std::size_t i = 0; i < xy.size(); i += 2)
    x0 = std::min(x0, xy[i]), x1 = std::max(x1, xy[i]), y0 = std::min(y0, xy[i + 1]),
    y1 = std::max(y1, xy[i + 1]);
  for (int y = static_cast<int>(std::floor(y0)); y <= static_cast<int>(std::ceil(y1)); ++y)
    for (int x = static_cast<int>(std::floor(x0)); x <= static_cast<int>(std::ceil(x1)); ++x) {
      int hits = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) hits += inside(xy, x + (sx + 0.5) / 4, y + (sy + 0.5) / 4);
      blend(img, x, y, c, hits / 16.0);
    }
}

Font Font::load(const std::string& path, std::string& error) {
  Font f;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the font file";
    return f;
  }
  f.data_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  f.offset_ = stbtt_GetFontOffsetForIndex(f.data_.data(), 0);
  if (f.data_.empty() || f.offset_ < 0 || !stbtt_InitFont(&info, f.data_.data(), f.offset_)) {
    error = path + ": not a TrueType font";
    f.data_.clear();
    return f;
  }
  error.clear();
  return f;
}

double Font::text_width(const std::string& text, double px) const {
  if (!ok()) return 0.0;
  stbtt_fontinfo info;
  stbtt_InitFont(&info, data_.data(), offset_);
  const float scale = stbtt_ScaleForPixelHeight(&info, static_cast<float>(px));
  double w = 0.0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&info, static_cast<unsigned char>(text[i]), &advance, &lsb);
    w += advance * scale;
    if (i + 1 < text.size())
      w += scale * stbtt_GetCodepointKernAdvance(&info, static_cast<unsigned char>(text[i]),
                                                 static_cast<unsigned char>(text[i + 1]));
  }
  return w;
}

void Font::draw(Image& img, const std::string& text, double x, double y, double px, Rgb colour,
                Align align, bool rotated) const {
  if (!ok()) return;
  stbtt_fontinfo info;
  stbtt_InitFont(&info, data_.data(), offset_);
  const float scale = stbtt_ScaleForPixelHeight(&info, static_cast<float>(px));
  const double w = text_width(text, px);
  double pen = align == Align::left ? 0.0 : align == Align::centre ? -w / 2 : -w;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const int ch = static_cast<unsigned char>(text[i]);
    const float shift = static_cast<float>(pen - std::floor(pen));
    int bw = 0, bh = 0, xoff = 0, yoff = 0;
    unsigned char* bits = stbtt_GetCodepointBitmapSubpixel(&info, scale, scale, shift, 0.0f, ch,
                                                           &bw, &bh, &xoff, &yoff);
    const int base = static_cast<int>(std::floor(pen)) + xoff;
    for (int r = 0; r < bh; ++r)
      for (int c = 0; c < bw; ++c) {
        const double a = bits[r * bw + c] / 255.0;
        if (a <= 0) continue;
        // Glyph pixel (along, across) relative to the pen origin on the baseline.
        const int along = base + c, across = yoff + r;
        if (rotated)
          blend(img, static_cast<int>(std::lround(x)) + across,
                static_cast<int>(std::lround(y)) - along, colour, a);
        else
          blend(img, static_cast<int>(std::lround(x)) + along,
                static_cast<int>(std::lround(y)) + across, colour, a);
      }
    stbtt_FreeBitmap(bits, nullptr);
    int advance = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(&info, ch, &advance, &lsb);
    pen += advance * scale;
    if (i + 1 < text.size())
      pen += scale * stbtt_GetCodepointKernAdvance(&info, ch, static_cast<unsigned char>(text[i + 1]));
  }
}

std::string default_font_path() {
  if (const char* env = std::getenv("SIDESTEP_FONT"); env && *env) return env;
  return SIDESTEP_FONT;
}

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string png_bytes(const Image& img) {
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, img.width, img.height, 3, img.rgb.data(),
                              img.width * 3))
    bytes.clear();
  return bytes;
}

std::string write_png(const std::string& path, const Image& img) {
  const std::string bytes = png_bytes(img);
  if (bytes.empty()) return path + ": cannot encode the PNG";
  return write_file_atomically(path, bytes);
}

}  // namespace sidestep::chart
