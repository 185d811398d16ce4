// The folder a name becomes (`run` writes out/<name>/, `sweep` out/sweep-<name>/): one mapping for
// both, injective so that two different names never share a folder ('a b' and 'a|b' used to both
// be out/a_b), and free of anything a shell or a file system treats specially.
#pragma once

#include <cstddef>
#include <string>

namespace swarmbox {

/// The longest scenario name (bytes) the loader accepts: its folder name, at most three times as
/// long, still fits in the 255 bytes a file name may have, with "sweep-" and a shard suffix.
inline constexpr std::size_t kMaxNameBytes = 64;

/// `name` as one folder name: letters, digits, '-', '_' and '.' kept (a leading '.' excepted,
/// so the folder is never hidden, "." or ".."), every other byte written %XX (hex), '%' too:
/// "a b" -> "a%20b", "a|b" -> "a%7Cb", "~" -> "%7E". Different names give different folders. An
/// empty name gives "%" (which no other name gives).
std::string folder_name(const std::string& name);

}  // namespace swarmbox
