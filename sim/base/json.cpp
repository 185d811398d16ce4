#include "sim/base/json.hpp"

#include <cmath>
#include <cstdio>

#include "sim/base/number_text.hpp"

namespace swarmbox::json {

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (char ch : text) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", ch);
          out += buffer;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

std::string number(double value) {
  if (!std::isfinite(value)) return "null";
  if (value == 0.0) return "0";  // no "-0"
  return shortest_number(value);
}

std::string number(std::optional<double> value) {
  return value ? number(*value) : "null";
}

}  // namespace swarmbox::json
