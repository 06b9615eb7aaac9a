#include "exact/tools/pictures/palette.hpp"

#include <cmath>
#include <iterator>

namespace psp {

namespace {

// Twelve hand-picked colours of clearly different hue or lightness (ids
// 0..11: the polygons of the small scenes one looks at most).
constexpr Rgb kFixed[] = {
    {228, 87, 76},   {72, 128, 214},  {94, 184, 92},   {238, 181, 55},  {151, 94, 198}, {64, 189, 196},
    {236, 133, 178}, {146, 104, 64},  {172, 208, 66},  {44, 84, 136},   {247, 139, 60}, {110, 160, 140},
};

}  // namespace

Rgb polygon_colour(int id) {
  if (id < 0) return kBackground;
  if (id < static_cast<int>(std::size(kFixed))) return kFixed[id];
  // Beyond: hues stepped by the golden angle, so neighbouring ids differ.
  const double hue = std::fmod(id * 137.50776405, 360.0) / 60.0;  // in sixths of a turn
  const double sat = id % 2 ? 0.50 : 0.65, val = id % 3 == 2 ? 0.78 : 0.93;
  const double c = val * sat, x = c * (1 - std::fabs(std::fmod(hue, 2.0) - 1)), m = val - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  auto byte = [&](double v) { return static_cast<std::uint8_t>(std::lround((v + m) * 255)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace psp
