#include "sim/base/message_text.hpp"

#include <cstdio>

namespace swarmbox {

std::string shown_text(std::string_view text, std::size_t max_bytes) {
  std::string result;
  std::size_t shown = 0;
  for (const char c : text) {
    if (shown++ == max_bytes) {
      result += "... (";
      result += std::to_string(text.size());
      result += " bytes)";
      break;
    }
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      result += '\\';
      result += c;
    } else if (c == '\n') {
      result += "\\n";
    } else if (c == '\r') {
      result += "\\r";
    } else if (c == '\t') {
      result += "\\t";
    } else if (byte < 0x20 || byte > 0x7e) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      result += hex;
    } else {
      result += c;
    }
  }
  return result;
}

std::string quoted_text(std::string_view text, std::size_t max_bytes) {
  std::string result(1, '"');
  result += shown_text(text, max_bytes);
  result += '"';
  return result;
}

}  // namespace swarmbox
