#include "kinonav/render/Color.h"

#include "kinonav/map/Costmap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace kinonav {

namespace {

Color lerp(const Color& a, const Color& b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a + (b.a - a.a) * t};
}

// Piecewise-linear interpolation through evenly spaced stops.
template <std::size_t N>
Color throughStops(const std::array<Color, N>& stops, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  const double s = t * (N - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(s), N - 2);
  return lerp(stops[i], stops[i + 1], s - static_cast<double>(i));
}

}  // namespace

Color costColor(std::uint8_t v) {
  switch (v) {
    case costs::kFree: return colors::kWhite;
    case costs::kInscribed: return colors::kInscribed;
    case costs::kLethal: return colors::kBlack;
    case costs::kUnknown: return colors::kLightGrey;
    default: break;
  }
  static const std::array<Color, 4> stops = {Color::rgb(255, 246, 200), Color::rgb(253, 190, 100),
                                             Color::rgb(240, 100, 50), Color::rgb(170, 20, 40)};
  return throughStops(stops, (v - 1) / double(costs::kMaxInflated - 1));
}

Color rampColor(double t) {
  // A few stops of matplotlib's viridis.
  static const std::array<Color, 6> stops = {Color::rgb(68, 1, 84),    Color::rgb(65, 68, 135),
                                             Color::rgb(42, 120, 142), Color::rgb(34, 168, 132),
                                             Color::rgb(122, 209, 81), Color::rgb(253, 231, 37)};
  return throughStops(stops, t);
}

Color seriesColor(int index) {
  static const std::array<Color, 10> palette = {
      colors::kBlue,          colors::kOrange,         colors::kGreen,          colors::kRed,
      colors::kPurple,        Color::rgb(140, 86, 75), Color::rgb(227, 119, 194), Color::rgb(127, 127, 127),
      Color::rgb(188, 189, 34), Color::rgb(23, 190, 207)};
  const int n = static_cast<int>(palette.size());
  return palette[static_cast<std::size_t>(((index % n) + n) % n)];
}

}  // namespace kinonav
