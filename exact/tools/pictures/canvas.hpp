// A small raster canvas for the display pictures (the 3-D scene view):
// filled polygons, lines and discs in double precision, drawn supersampled
// and averaged down so edges are smooth. Display only: nothing drawn here is
// an answer of the library.
#pragma once

#include "exact/tools/pictures/image_io.hpp"

#include <utility>
#include <vector>

namespace psp {

class Canvas {
 public:
  using Points = std::vector<std::pair<double, double>>;
  Canvas(int width, int height, Rgb background, int supersample = 3);
  // Even-odd fill; `opacity` blends over what is there.
  void fill_polygon(const Points& points, Rgb colour, double opacity = 1.0);
  void line(double x0, double y0, double x1, double y1, Rgb colour, double width, bool dashed = false,
            double opacity = 1.0);
  void polyline(const Points& points, bool closed, Rgb colour, double width, bool dashed = false);
  void disc(double x, double y, double radius, Rgb colour);
  Image image() const;  // averaged down to width x height

 private:
  void blend(int x, int y, Rgb c, double opacity);
  int width_, height_, ss_;
  std::vector<double> r_, g_, b_;  // the supersampled raster, 0..255
};

}  // namespace psp
