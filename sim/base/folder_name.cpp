#include "sim/base/folder_name.hpp"

namespace swarmbox {

std::string folder_name(const std::string& name) {
  if (name.empty()) return "%";
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string folder;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto byte = static_cast<unsigned char>(name[i]);
    const bool kept = (byte >= 'a' && byte <= 'z') || (byte >= 'A' && byte <= 'Z') ||
                      (byte >= '0' && byte <= '9') || byte == '-' || byte == '_' ||
                      (byte == '.' && i > 0);
    if (kept) {
      folder += static_cast<char>(byte);
    } else {
      folder += '%';
      folder += kHex[byte >> 4];
      folder += kHex[byte & 0xf];
    }
  }
  return folder;
}

}  // namespace swarmbox
