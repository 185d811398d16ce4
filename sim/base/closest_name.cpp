#include "sim/base/closest_name.hpp"

#include <algorithm>

namespace swarmbox {

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string_view> closest_name(std::string_view got,
                                             std::span<const std::string_view> candidates) {
  std::optional<std::string_view> best;
  std::size_t best_distance = 0;
  for (const std::string_view candidate : candidates) {
    const std::size_t distance = edit_distance(got, candidate);
    if (!best || distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  // A plausible typo: a third of the name may be wrong (at least one character, and never all).
  const std::size_t allowed = std::max<std::size_t>(1, std::max(got.size(), std::size_t{3}) / 3);
  if (best && best_distance <= allowed && best_distance < got.size()) return best;
  // Or a shortened name: `gain` for `gain_limit`.
  if (got.size() >= 3)
    for (const std::string_view candidate : candidates)
      if (candidate.starts_with(got)) return candidate;
  return std::nullopt;
}

std::optional<std::string> closest_name(std::string_view got,
                                        const std::vector<std::string>& candidates) {
  const std::vector<std::string_view> views(candidates.begin(), candidates.end());
  const auto best = closest_name(got, std::span<const std::string_view>(views));
  if (!best) return std::nullopt;
  return std::string(*best);
}

}  // namespace swarmbox
