// Colours of the figures: colour-blind-safe robot palettes and the fixed style colours.
#pragma once

#include <cstdint>

namespace swarmbox::render {

struct Colour {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  friend bool operator==(const Colour&, const Colour&) = default;
};

/// Robots up to this count get distinct colours (Okabe–Ito, then four darker ones) and a legend
/// entry each; more robots are coloured by id along viridis and the legend shows a colour bar.
inline constexpr int kMaxDiscreteRobotColours = 12;

/// Colour of robot `id` out of `count`: the discrete colours for small groups, viridis for large
/// ones.
Colour robot_colour(int id, int count);

/// Viridis at t in [0, 1] (clamped); the bright yellow end is kept out by robot_colour.
Colour viridis(double t);

/// a + (b - a) * t per channel, rounded; t = 0 gives a.
Colour mix(Colour a, Colour b, double t);

namespace palette {
inline constexpr Colour kBackground{255, 255, 255};
inline constexpr Colour kAxes{40, 40, 40};
inline constexpr Colour kText{20, 20, 20};
inline constexpr Colour kGrid{228, 228, 228};
inline constexpr Colour kObstacleFill{176, 176, 176};
inline constexpr Colour kObstacleEdge{110, 110, 110};
inline constexpr Colour kLegendEdge{190, 190, 190};
inline constexpr Colour kNeutral{70, 70, 70};  ///< legend swatches of styles, not robots
inline constexpr Colour kToleranceBand{214, 234, 214};
inline constexpr Colour kConvergence{0, 0, 0};  ///< not a robot colour: black
}  // namespace palette

}  // namespace swarmbox::render
