// Command lines that swarmbox prints for a person to paste (the replay command of a sweep run in
// sweep.json, the resume command of an interrupted sweep) quote their words the one same way.
#pragma once

#include <string>

namespace swarmbox {

/// `word` as one POSIX shell word: as is when it holds only letters, digits and _-+=./:,@%,
/// otherwise in single quotes (a ' inside becomes '\'').
std::string shell_quote(const std::string& word);

}  // namespace swarmbox
