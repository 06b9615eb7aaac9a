#include "exact/tools/pictures/canvas.hpp"

#include <algorithm>
#include <cmath>

namespace psp {

Canvas::Canvas(int width, int height, Rgb background, int supersample)
    : width_(width), height_(height), ss_(std::max(1, supersample)) {
  const size_t n = static_cast<size_t>(width) * ss_ * height * ss_;
  r_.assign(n, background.r);
  g_.assign(n, background.g);
  b_.assign(n, background.b);
}

void Canvas::blend(int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= width_ * ss_ || y >= height_ * ss_) return;
  const size_t k = static_cast<size_t>(y) * width_ * ss_ + x;
  r_[k] += (c.r - r_[k]) * a;
  g_[k] += (c.g - g_[k]) * a;
  b_[k] += (c.b - b_[k]) * a;
}

void Canvas::fill_polygon(const Points& pts, Rgb colour, double opacity) {
  if (pts.size() < 3) return;
  double lo = pts[0].second, hi = lo;
  for (const auto& p : pts) lo = std::min(lo, p.second), hi = std::max(hi, p.second);
  const int y0 = std::max(0, static_cast<int>(std::floor(lo * ss_))),
            y1 = std::min(height_ * ss_ - 1, static_cast<int>(std::ceil(hi * ss_)));
  std::vector<double> xs;
  for (int y = y0; y <= y1; ++y) {
    const double sy = (y + 0.5) / ss_;  // the sample's centre, in picture units
    xs.clear();
    for (size_t i = 0; i < pts.size(); ++i) {
      const auto& a = pts[i];
      const auto& b = pts[(i + 1) % pts.size()];
      if ((a.second <= sy) == (b.second <= sy)) continue;  // the edge does not cross this row
      xs.push_back(a.first + (sy - a.second) / (b.second - a.second) * (b.first - a.first));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int x0 = static_cast<int>(std::ceil(xs[k] * ss_ - 0.5)),
                x1 = static_cast<int>(std::floor(xs[k + 1] * ss_ - 0.5));
      for (int x = std::max(0, x0); x <= std::min(width_ * ss_ - 1, x1); ++x) blend(x, y, colour, opacity);
    }
  }
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb colour, double width, bool dashed, double opacity) {
  const double s = ss_, half = std::max(0.5, width * s / 2);
  const double ax = x0 * s, ay = y0 * s, bx = x1 * s, by = y1 * s;
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const int xa = static_cast<int>(std::floor(std::min(ax, bx) - half)), xb = static_cast<int>(std::ceil(std::max(ax, bx) + half));
  const int ya = static_cast<int>(std::floor(std::min(ay, by) - half)), yb = static_cast<int>(std::ceil(std::max(ay, by) + half));
  const double dash = 6 * s, gap = 4 * s;
  for (int y = std::max(0, ya); y <= std::min(height_ * ss_ - 1, yb); ++y)
    for (int x = std::max(0, xa); x <= std::min(width_ * ss_ - 1, xb); ++x) {
      const double px = x + 0.5, py = y + 0.5;
      const double t = len2 > 0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
      const double ex = ax + t * dx - px, ey = ay + t * dy - py;
      if (ex * ex + ey * ey > half * half) continue;
      if (dashed && std::fmod(t * std::sqrt(len2), dash + gap) > dash) continue;
      blend(x, y, colour, opacity);
    }
}

void Canvas::polyline(const Points& pts, bool closed, Rgb colour, double width, bool dashed) {
  for (size_t i = 0; i + 1 < pts.size() + (closed ? 1 : 0); ++i) {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    line(a.first, a.second, b.first, b.second, colour, width, dashed);
  }
}

void Canvas::disc(double x, double y, double radius, Rgb colour) { line(x, y, x, y, colour, 2 * radius); }

Image Canvas::image() const {
  Image out(width_, height_, Rgb{});
  const double n = static_cast<double>(ss_) * ss_;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      double r = 0, g = 0, b = 0;
      for (int j = 0; j < ss_; ++j)
        for (int i = 0; i < ss_; ++i) {
          const size_t k = static_cast<size_t>(y * ss_ + j) * width_ * ss_ + (x * ss_ + i);
          r += r_[k], g += g_[k], b += b_[k];
        }
      auto byte = [&](double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v / n), 0L, 255L)); };
      out.at(x, y) = {byte(r), byte(g), byte(b)};
    }
  return out;
}

}  // namespace psp
