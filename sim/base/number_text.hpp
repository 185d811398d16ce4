// Every way swarmbox prints a double, in one place. All are locale-independent (std::to_chars).
//   shortest_number  the shortest text that reads back to the same double: results.csv cells
//   number_text      the same, but plain notation for everyday magnitudes: messages, scenario.yaml
//   fixed_number     a fixed number of decimals, never "-0": trajectory.csv, axis ticks
//   json::number     (json.hpp) shortest, with null for NaN and infinities
//   significant_number, plot_label  printf's %.*g, and the same with a real minus for plots
#pragma once

#include <string>

namespace swarmbox {

/// The shortest text that reads back as exactly `value` (std::to_chars), e.g. 0.25, 1e-07, 3.
std::string shortest_number(double value);

/// The shortest text that reads back as exactly `value`, in plain notation for everyday
/// magnitudes ("1000000", "0.001") and scientific otherwise ("1e-09", "5e-324").
std::string number_text(double value);

/// `value` with `decimals` digits after the point (printf's %.*f), a negative zero ("-0.000")
/// printed as "0.000" so that sign noise never shows; appended to `out` without allocating.
void append_fixed(std::string& out, double value, int decimals);
std::string fixed_number(double value, int decimals);

/// `value` to `digits` significant digits, trailing zeros dropped (printf's %.*g): 0.25, 1e+06.
std::string significant_number(double value, int digits);

/// `text` with a leading '-' made U+2212 MINUS SIGN, as typeset in plot labels.
std::string with_minus_sign(std::string text);

/// A number in a plot: significant_number with a real minus sign.
std::string plot_label(double value, int digits);

}  // namespace swarmbox
