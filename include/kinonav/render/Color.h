#pragma once
/// \file
/// Colours and colour ramps shared by every kinonav picture.

#include <cstdint>

namespace kinonav {

/// An RGBA colour with components in [0, 1].
struct Color {
  double r = 0.0, g = 0.0, b = 0.0, a = 1.0;

  /// From 8-bit components.
  static constexpr Color rgb(int red, int green, int blue, double alpha = 1.0) {
    return {red / 255.0, green / 255.0, blue / 255.0, alpha};
  }
  constexpr Color withAlpha(double alpha) const { return {r, g, b, alpha}; }
};

/// Named colours of the kinonav pictures.
namespace colors {
constexpr Color kWhite = Color::rgb(255, 255, 255);
constexpr Color kBlack = Color::rgb(0, 0, 0);
constexpr Color kGrey = Color::rgb(128, 128, 128);
constexpr Color kLightGrey = Color::rgb(205, 205, 205);  ///< unknown cells (map_server's 205)
constexpr Color kInscribed = Color::rgb(64, 40, 96);     ///< Nav2 253: the centre collides at every heading
constexpr Color kBlue = Color::rgb(31, 119, 180);
constexpr Color kOrange = Color::rgb(255, 127, 14);
constexpr Color kGreen = Color::rgb(44, 160, 44);
constexpr Color kRed = Color::rgb(214, 39, 40);
constexpr Color kPurple = Color::rgb(148, 103, 189);
constexpr Color kStart = Color::rgb(0, 170, 60);   ///< start marker
constexpr Color kGoal = Color::rgb(220, 30, 30);   ///< goal marker
}  // namespace colors

/// Colour of a Nav2 cell value: 0 white, 1..252 a ramp from pale yellow to deep red, 253 dark
/// violet (inscribed), 254 black (lethal), 255 light grey (unknown).
Color costColor(std::uint8_t nav2Value);

/// Sequential ramp for speeds and other magnitudes: \p t in [0, 1] (clamped) from dark blue
/// through teal and green to yellow (viridis-like, readable in grey-scale print).
Color rampColor(double t);

/// The i-th colour of a qualitative palette for plot series (cycles after ten).
Color seriesColor(int index);

}  // namespace kinonav
