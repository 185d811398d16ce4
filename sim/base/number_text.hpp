// Doubles as the shortest decimal text that reads back to the same value (std::to_chars'
// round-trip guarantee), in plain notation for everyday magnitudes ("1000000", "0.001") and
// scientific otherwise ("1e-09", "5e-324"). Used by scenario messages and scenario.yaml.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace swarmbox {

inline std::string number_text(double value) {
  char buffer[400];  // fixed notation of the smallest subnormal needs ~330 characters
  const double magnitude = std::abs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  const auto result =
      plain ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace swarmbox
