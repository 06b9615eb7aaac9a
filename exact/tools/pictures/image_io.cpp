#include "exact/tools/pictures/image_io.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace psp {

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Rgb darkened(Rgb c, double factor) {
  const double keep = 1.0 - std::clamp(factor, 0.0, 1.0);
  auto f = [&](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(v * keep)); };
  return {f(c.r), f(c.g), f(c.b)};
}

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

// One chunk: length, type, data, and the CRC of type + data (PNG spec §5.3).
void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  const auto crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(body.data()),
                         static_cast<uInt>(body.size()));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::string png_bytes(const Image& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("png: an empty image");
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(image.width));
  put_u32(ihdr, static_cast<std::uint32_t>(image.height));
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // 8 bits, RGB, deflate, filter set 0, no interlace
  put_chunk(out, "IHDR", ihdr);
  // Each row: filter type 0 (none), then the RGB bytes. The pictures are
  // flat colour areas, which deflate compresses well without filters.
  std::string raw;
  raw.reserve(static_cast<size_t>(image.height) * (1 + 3 * static_cast<size_t>(image.width)));
  for (int y = 0; y < image.height; ++y) {
    raw.push_back('\0');
    for (int x = 0; x < image.width; ++x) {
      const Rgb& c = image.at(x, y);
      raw.push_back(static_cast<char>(c.r));
      raw.push_back(static_cast<char>(c.g));
      raw.push_back(static_cast<char>(c.b));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&packed[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw std::runtime_error("png: zlib could not compress the image");
  packed.resize(size);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", "");
  return out;
}

std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out.push_back(c);
    }
  }
  return out;
}

namespace {

// Short numbers: at most two decimals, no trailing zeros ("12", "3.5").
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string class_attr(const std::string& cls) { return cls.empty() ? "" : " class=\"" + xml_escaped(cls) + "\""; }

}  // namespace

SvgDocument::SvgDocument(double width, double height, bool crisp) : width_(width), height_(height), crisp_(crisp) {}

void SvgDocument::rect(double x, double y, double w, double h, Rgb fill, const std::string& cls) {
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"" + hex(fill) + "\"" + class_attr(cls) + "/>\n";
}

void SvgDocument::polygon(const std::vector<std::pair<double, double>>& points, Rgb fill, double opacity,
                          Rgb stroke, double stroke_width, const std::string& cls, bool dashed, bool filled) {
  std::string pts;
  for (const auto& [x, y] : points) pts += (pts.empty() ? "" : " ") + num(x) + "," + num(y);
  body_ += "<polygon points=\"" + pts + "\" fill=\"" + (filled ? hex(fill) : std::string("none")) + "\"";
  if (filled && opacity < 1) body_ += " fill-opacity=\"" + num(opacity) + "\"";
  if (stroke_width > 0) {
    body_ += " stroke=\"" + hex(stroke) + "\" stroke-width=\"" + num(stroke_width) + "\" stroke-linejoin=\"round\"";
    if (dashed) body_ += " stroke-dasharray=\"6,4\"";
  }
  body_ += class_attr(cls) + "/>\n";
}

void SvgDocument::line(double x0, double y0, double x1, double y1, Rgb stroke, double width, const std::string& cls) {
  body_ += "<line x1=\"" + num(x0) + "\" y1=\"" + num(y0) + "\" x2=\"" + num(x1) + "\" y2=\"" + num(y1) +
           "\" stroke=\"" + hex(stroke) + "\" stroke-width=\"" + num(width) + "\"" + class_attr(cls) + "/>\n";
}

void SvgDocument::circle(double x, double y, double r, Rgb fill, const std::string& cls) {
  body_ += "<circle cx=\"" + num(x) + "\" cy=\"" + num(y) + "\" r=\"" + num(r) + "\" fill=\"" + hex(fill) + "\"" +
           class_attr(cls) + "/>\n";
}

void SvgDocument::text(double x, double y, double size, const std::string& text, Rgb fill) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) +
           "\" font-family=\"sans-serif\" fill=\"" + hex(fill) + "\">" + xml_escaped(text) + "</text>\n";
}

void SvgDocument::comment(const std::string& text) {
  std::string t = text;
  for (size_t at; (at = t.find("--")) != std::string::npos;) t.replace(at, 2, "- ");
  body_ += "<!-- " + t + " -->\n";
}

std::string SvgDocument::str() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
         num(width_) + "\" height=\"" + num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) + "\"" +
         (crisp_ ? " shape-rendering=\"crispEdges\"" : "") + ">\n" + body_ + "</svg>\n";
}

}  // namespace psp
