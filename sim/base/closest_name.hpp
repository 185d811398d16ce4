// "did you mean ...?": the closest of a few known names to what was typed, for the scenario
// loader (keys, choices) and the command line (flags, shipped scenarios, metric names) alike.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbox {

/// The candidate closest to `got` by edit distance, if it is close enough to be a plausible typo
/// (a third of the name may be wrong), or one that `got` (3+ characters) begins.
std::optional<std::string_view> closest_name(std::string_view got,
                                             std::span<const std::string_view> candidates);

/// The same over strings.
std::optional<std::string> closest_name(std::string_view got,
                                        const std::vector<std::string>& candidates);

}  // namespace swarmbox
