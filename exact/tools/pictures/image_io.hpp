// Picture files without an image library: an RGB raster encoded as PNG
// (zlib does the deflate; the chunks and filters are ours) and a tiny SVG
// document builder. Encoding only: what is drawn is decided elsewhere.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace psp {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

// "#rrggbb", as SVG and DOT want colours.
std::string hex(Rgb c);
// c scaled towards black by `factor` in [0, 1] (0: unchanged, 1: black).
Rgb darkened(Rgb c, double factor);

// Row-major, top row first: pixel (x, y) is at(x, y).
struct Image {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;
  Image() = default;
  Image(int w, int h, Rgb fill) : width(w), height(h), pixels(static_cast<size_t>(w) * h, fill) {}
  Rgb& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
  const Rgb& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

// The PNG file (8-bit RGB, no interlace, filter 0 on every row) as bytes.
// Throws std::runtime_error when zlib fails (out of memory).
std::string png_bytes(const Image& image);

// An SVG document, one element per call, written in call order (later
// elements paint over earlier ones). Coordinates are user units; `cls`
// becomes a class attribute so tests and style sheets can find elements.
class SvgDocument {
 public:
  // crisp: no anti-aliasing (pixel rectangles meet without seams).
  SvgDocument(double width, double height, bool crisp = false);
  void rect(double x, double y, double w, double h, Rgb fill, const std::string& cls = "");
  // A closed polygon; stroke_width 0: no outline.
  void polygon(const std::vector<std::pair<double, double>>& points, Rgb fill, double opacity, Rgb stroke,
               double stroke_width, const std::string& cls = "", bool dashed = false, bool filled = true);
  void line(double x0, double y0, double x1, double y1, Rgb stroke, double width, const std::string& cls = "");
  void circle(double x, double y, double r, Rgb fill, const std::string& cls = "");
  void text(double x, double y, double size, const std::string& text, Rgb fill);
  void comment(const std::string& text);  // "--" is replaced: not allowed inside XML comments
  std::string str() const;

 private:
  double width_, height_;
  bool crisp_;
  std::string body_;
};

// Escapes & < > " for XML text and attributes.
std::string xml_escaped(const std::string& s);

}  // namespace psp
