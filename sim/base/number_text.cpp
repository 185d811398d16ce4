#include "sim/base/number_text.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

namespace swarmbox {

namespace {

// Fixed notation of the largest double needs 309 digits, of the smallest subnormal ~330.
constexpr std::size_t kBuffer = 400;

}  // namespace

std::string shortest_number(double value) {
  char buffer[kBuffer];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string number_text(double value) {
  char buffer[kBuffer];
  const double magnitude = std::abs(value);
  const bool plain = magnitude == 0.0 || (magnitude >= 1e-4 && magnitude < 1e15);
  const auto result =
      plain ? std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed)
            : std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void append_fixed(std::string& out, double value, int decimals) {
  char buffer[kBuffer];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  std::string_view text(buffer, static_cast<std::size_t>(result.ptr - buffer));
  if (!text.empty() && text.front() == '-' &&
      text.find_first_not_of("-0.") == std::string_view::npos)
    text.remove_prefix(1);
  out.append(text);
}

std::string fixed_number(double value, int decimals) {
  std::string text;
  append_fixed(text, value, decimals);
  return text;
}

std::string significant_number(double value, int digits) {
  char buffer[kBuffer];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  return std::string(buffer, result.ptr);
}

std::string with_minus_sign(std::string text) {
  if (!text.empty() && text.front() == '-') text.replace(0, 1, "\xE2\x88\x92");
  return text;
}

std::string plot_label(double value, int digits) {
  return with_minus_sign(significant_number(value, digits));
}

}  // namespace swarmbox
