#include "render/colour.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace swarmbox::render {

namespace {

// Okabe & Ito (2008), ordered so that the first four (the paper's groups) are the most distinct,
// then four from Paul Tol's palettes (wine, olive, indigo, teal), told apart from the first eight
// by hue and lightness, so 12 robots keep 12 names in the legend.
constexpr std::array<Colour, kMaxDiscreteRobotColours> kOkabeIto{{
    {0, 114, 178},    // blue
    {213, 94, 0},     // vermillion
    {0, 158, 115},    // bluish green
    {204, 121, 167},  // reddish purple
    {230, 159, 0},    // orange
    {86, 180, 233},   // sky blue
    {0, 0, 0},        // black
    {240, 228, 66},   // yellow
    {136, 34, 85},    // wine (Tol)
    {153, 153, 51},   // olive (Tol)
    {51, 34, 136},    // indigo (Tol)
    {68, 170, 153},   // teal (Tol)
}};

// matplotlib's viridis sampled at t = 0, 1/16, ..., 1.
constexpr std::array<Colour, 17> kViridis{{
    {68, 1, 84},
    {72, 26, 108},
    {71, 47, 125},
    {65, 68, 135},
    {59, 82, 139},
    {51, 99, 141},
    {44, 114, 142},
    {38, 130, 142},
    {33, 145, 140},
    {31, 161, 136},
    {40, 174, 128},
    {63, 188, 115},
    {94, 201, 98},
    {132, 212, 75},
    {173, 220, 48},
    {216, 226, 25},
    {253, 231, 37},
}};

// Beyond this, viridis turns too pale to read as a thin line on white.
constexpr double kViridisEnd = 0.85;

}  // namespace

Colour mix(Colour a, Colour b, double t) {
  auto channel = [t](std::uint8_t from, std::uint8_t to) {
    return static_cast<std::uint8_t>(std::lround(from + (to - from) * t));
  };
  return {channel(a.r, b.r), channel(a.g, b.g), channel(a.b, b.b)};
}

Colour viridis(double t) {
  t = std::clamp(t, 0.0, 1.0) * (kViridis.size() - 1);
  const auto index = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
  return mix(kViridis[index], kViridis[index + 1], t - static_cast<double>(index));
}

Colour robot_colour(int id, int count) {
  if (count <= kMaxDiscreteRobotColours) return kOkabeIto[static_cast<std::size_t>(id)];
  return viridis(kViridisEnd * id / std::max(1, count - 1));
}

}  // namespace swarmbox::render
