#pragma once
// A CPU raster canvas for charts (no GL): RGB pixels, anti-aliased lines and
// markers, TrueType text (stb_truetype) and PNG output (stb_image_write).
#include <cstdint>
#include <string>
#include <vector>

namespace sidestep::chart {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel, top row first
  Image() = default;
  Image(int w, int h, Rgb fill);
};

// Blends colour into pixel (x, y) with coverage in [0, 1]; outside is ignored.
void blend(Image& img, int x, int y, Rgb colour, double coverage);
void fill_rect(Image& img, double x0, double y0, double x1, double y1, Rgb colour);
// A segment of the given width in px, anti-aliased; round caps.
void draw_line(Image& img, double x0, double y0, double x1, double y1, double width, Rgb colour);
void fill_circle(Image& img, double cx, double cy, double radius, Rgb colour);
// Any simple polygon (x, y pairs), anti-aliased by 4x4 supersampling.
void fill_polygon(Image& img, const std::vector<double>& xy, Rgb colour);

enum class Align { left, centre, right };

// A TrueType font read from a file; draws text of a given pixel height.
class Font {
 public:
  // Empty error on success.
  static Font load(const std::string& path, std::string& error);
  double text_width(const std::string& text, double px) const;
  // Baseline at y; x is the left edge, centre or right edge as align says.
  // rotated: read bottom to top (for a y-axis label); then x is the baseline.
  void draw(Image& img, const std::string& text, double x, double y, double px, Rgb colour,
            Align align = Align::left, bool rotated = false) const;
  bool ok() const { return !data_.empty(); }

 private:
  std::vector<unsigned char> data_;
  int offset_ = 0;
};

// The font of CMake's SIDESTEP_FONT_FILE (Debian's DejaVu Sans); $SIDESTEP_FONT overrides it.
std::string default_font_path();

// Encodes as PNG and writes through a temporary file: "" or an error message.
std::string write_png(const std::string& path, const Image& img);
// The PNG file's bytes; empty if the image cannot be encoded.
std::string png_bytes(const Image& img);

}  // namespace sidestep::chart
