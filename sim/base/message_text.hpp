// Input echoed in a message, made safe to print: every message that quotes what the user gave
// (a scenario value, a CSV field, a header, a flag) goes through here, so a 100 MB field comes
// back as a few dozen bytes and a binary, NUL or non-ASCII byte (U+0085 inside a number, say) is
// shown as \xNN instead of being written raw to the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swarmbox {

/// The most bytes of one piece of input a message shows.
inline constexpr std::size_t kMaxShownBytes = 60;

/// `text` as shown in a message, without quotes: `"` and `\` escaped with a backslash, line ends
/// and tabs as \n \r \t, other control bytes and every byte above 0x7e as \xNN; cut after
/// `max_bytes` input bytes with "... (N bytes)" telling the whole length.
std::string shown_text(std::string_view text, std::size_t max_bytes = kMaxShownBytes);

/// The same in double quotes: "abc", "a\x00b", "0.5\xc2\x85".
std::string quoted_text(std::string_view text, std::size_t max_bytes = kMaxShownBytes);

}  // namespace swarmbox
