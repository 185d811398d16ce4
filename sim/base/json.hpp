// Just enough JSON writing for summary.json and sweep.json: escaped strings and numbers printed
// in shortest round-trip form (non-finite numbers become null, never NaN). Reading JSON is
// nlohmann-json's job.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace swarmbox::json {

std::string quote(std::string_view text);
std::string number(double value);
std::string number(std::optional<double> value);

}  // namespace swarmbox::json
