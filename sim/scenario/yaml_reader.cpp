#include "sim/scenario/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/base/closest_name.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/message_text.hpp"
#include "sim/base/number_text.hpp"

namespace swarmbox::yaml {

namespace {

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

bool is_inf_or_nan_spelling(std::string_view text) {
  std::string lower;
  for (const char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == ".inf" || lower == ".nan" || lower == "inf" || lower == "nan" ||
         lower == "infinity";
}

std::string join(std::span<const std::string_view> names, std::string_view separator) {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) text += separator;
    text += names[k];
  }
  return text;
}

bool path_within(const std::string& path, const std::string& prefix) {
  return path == prefix ||
         (path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
          path[prefix.size()] == '.');
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Problems

void Problems::add_override(std::string label, std::string path,
                            std::vector<std::string> created_paths) {
  overrides_.push_back({std::move(label), std::move(path), std::move(created_paths)});
}

const Problems::OverrideSource* Problems::override_for(const std::string& path) const {
  // The last override wins, as it does when the overrides are applied.
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (path_within(path, it->path)) return &*it;
    for (const auto& created : it->created_paths)
      if (path == created) return &*it;
  }
  return nullptr;
}

int Problems::override_index(const std::string& label) const {
  for (std::size_t k = 0; k < overrides_.size(); ++k)
    if (overrides_[k].label == label) return static_cast<int>(k);
  return static_cast<int>(overrides_.size());  // being applied right now
}

const Problems::OverrideSource* Problems::override_touching(const std::string& path) const {
  if (const OverrideSource* source = override_for(path)) return source;
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it)
    if (path_within(it->path, path)) return &*it;
  return nullptr;
}

void Problems::report(const YAML::Mark& mark, const std::string& path, const std::string& what) {
  add_entry(override_for(path), mark, path, what);
}

void Problems::warn(const Field& where, const std::string& what) {
  add_entry(override_for(where.path), where.mark, where.path, "warning: " + what);
  warnings_.push_back(entries_.back().text);
  entries_.pop_back();
}

void Problems::report_whole(const Field& where, const std::string& what) {
  add_entry(override_touching(where.path), where.mark, where.path, what);
}

void Problems::add_entry(const OverrideSource* source, const YAML::Mark& mark,
                         const std::string& path, const std::string& what) {
  // A key path is the user's text too (an unknown key may be anything): shown bounded, escaped.
  const std::string key = path.empty() ? std::string() : shown_text(path, 200) + ": ";
  if (source) {
    entries_.push_back(
        {1, override_index(source->label), 0, entries_.size(), source->label + ": " + key + what});
  } else if (mark.is_null()) {
    entries_.push_back({2, 0, 0, entries_.size(), display_name_ + ": " + key + what});
  } else {
    entries_.push_back({0, mark.line, mark.column, entries_.size(),
                        display_name_ + ":" + std::to_string(mark.line + 1) + ":" +
                            std::to_string(mark.column + 1) + ": " + key + what});
  }
}

void Problems::report_override(const std::string& label, const std::string& path,
                               const std::string& what) {
  entries_.push_back(
      {1, override_index(label), 0, entries_.size(), label + ": " + path + ": " + what});
}

void Problems::report_file(const YAML::Mark& mark, const std::string& what) {
  const int line = mark.is_null() ? 0 : mark.line;
  const int column = mark.is_null() ? 0 : mark.column;
  entries_.push_back({0, line, column, entries_.size(),
                      display_name_ + ":" + std::to_string(line + 1) + ":" +
                          std::to_string(column + 1) + ": " + what});
}

std::vector<std::string> Problems::messages() const {
  std::vector<const Entry*> sorted;
  for (const Entry& entry : entries_) sorted.push_back(&entry);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Entry* a, const Entry* b) {
    if (a->group != b->group) return a->group < b->group;
    if (a->line != b->line) return a->line < b->line;
    if (a->column != b->column) return a->column < b->column;
    return a->order < b->order;
  });
  std::vector<std::string> lines;
  for (const Entry* entry : sorted) lines.push_back(entry->text);
  return lines;
}

void Problems::throw_if_any() const {
  if (!entries_.empty()) throw InputError(messages());
}

// ---------------------------------------------------------------------------------------------
// Limits and descriptions

bool Limits::contains(double value) const {
  const bool above_lo = lo_open ? value > lo : value >= lo;
  const bool below_hi = hi_open ? value < hi : value <= hi;
  return above_lo && below_hi;
}

std::string Limits::describe() const {
  return std::string(lo_open ? "> " : ">= ") + number_text(lo) +
         (hi_open ? " and < " : " and <= ") + number_text(hi);
}

std::string quoted(std::string_view text) {
  return quoted_text(text);
}

std::optional<double> parse_finite_number(std::string_view text) {
  text = trim(text);
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  if (text.empty() || text[0] == '+') return std::nullopt;
  double value = 0.0;
  const auto result =
      std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::general);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size()) return std::nullopt;
  // from_chars also reads "inf" and "nan"; a scenario value must be an ordinary number.
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar: {
      const std::string& text = node.Scalar();
      if (text.empty()) return "an empty string";
      if (parse_finite_number(text) && node.Tag() != "!") return shown_text(text);
      return quoted(text);
    }
    case YAML::NodeType::Sequence: {
      const std::size_t n = node.size();
      if (n == 0) return "an empty list";
      bool all_numbers = true;
      for (const auto& item : node)
        all_numbers = all_numbers && item.IsScalar() && parse_finite_number(item.Scalar());
      if (all_numbers) return std::to_string(n) + (n == 1 ? " number" : " numbers");
      return "a list of " + std::to_string(n) + (n == 1 ? " item" : " items");
    }
    case YAML::NodeType::Map: {
      if (node.size() == 0) return "an empty map";
      std::string keys;
      std::size_t shown = 0;
      for (const auto& entry : node) {
        if (shown == 4) {
          keys += ", ...";
          break;
        }
        if (shown++ > 0) keys += ", ";
        keys += entry.first.IsScalar() ? shown_text(entry.first.Scalar()) : describe(entry.first);
      }
      return "a map {" + keys + "}";
    }
  }
  return "something else";
}

// ---------------------------------------------------------------------------------------------
// Typed readers

namespace {

/// The scalar text, or nullopt after reporting `expected ..., got <a list>`.
std::optional<std::string> scalar_text(Problems& problems, const Field& field,
                                       std::string_view expected) {
  if (field.node.IsScalar()) return field.node.Scalar();
  problems.report(field, "expected " + std::string(expected) + ", got " + describe(field.node));
  return std::nullopt;
}

std::optional<double> check_number(Problems& problems, const Field& field, const std::string& text,
                                   std::string_view expected) {
  const auto value = parse_finite_number(text);
  if (!value) {
    if (is_inf_or_nan_spelling(trim(text))) {
      problems.report(field, "expected a finite number, got " + shown_text(trim(text)));
    } else {
      // A number too large for a double (1e999) is also not finite.
      double huge = 0.0;
      const std::string_view t = trim(text);
      const auto result = std::from_chars(t.data(), t.data() + t.size(), huge);
      if (result.ec == std::errc::result_out_of_range && result.ptr == t.data() + t.size())
        problems.report(field, "expected a finite number, got " + shown_text(t));
      else
        problems.report(field,
                        "expected " + std::string(expected) + ", got " + describe(field.node));
    }
  }
  return value;
}

std::optional<double> check_limits(Problems& problems, const Field& field, double value,
                                   const Limits& limits, std::string_view shown) {
  if (limits.contains(value)) return value;
  problems.report(field, "expected a number " + limits.describe() + ", got " + shown_text(shown));
  return std::nullopt;
}

}  // namespace

std::optional<double> read_number(Problems& problems, const Field& field, const Limits& limits) {
  const auto text = scalar_text(problems, field, "a number");
  if (!text) return std::nullopt;
  const auto value = check_number(problems, field, *text, "a number");
  if (!value) return std::nullopt;
  return check_limits(problems, field, *value, limits, trim(*text));
}

std::optional<double> read_angle(Problems& problems, const Field& field, const Limits& limits) {
  constexpr std::string_view kExpected = "an angle (radians, or a string like \"45deg\")";
  const auto text = scalar_text(problems, field, kExpected);
  if (!text) return std::nullopt;
  std::string_view body = trim(*text);
  bool degrees = false;
  if (body.size() > 3 && body.substr(body.size() - 3) == "deg") {
    degrees = true;
    body = trim(body.substr(0, body.size() - 3));
  }
  const auto value = check_number(problems, field, std::string(body), kExpected);
  if (!value) return std::nullopt;
  const double radians = degrees ? *value * (std::numbers::pi / 180.0) : *value;
  // 90 without a unit is 90 rad (about 14 turns): almost surely meant as degrees.
  if (!degrees && limits.contains(radians) && std::abs(radians) > 2.0 * std::numbers::pi &&
      std::abs(radians) <= 360.0 && radians == std::floor(radians))
    problems.warn(field, "an angle of " + shown_text(trim(*text)) +
                             " rad (more than a full turn) looks like degrees; write \"" +
                             shown_text(trim(*text)) + "deg\" for degrees, or " +
                             number_text(std::fmod(radians, 2.0 * std::numbers::pi)) +
                             " for the same angle within a turn");
  if (limits.contains(radians)) return radians;
  problems.report(field, "expected an angle " + limits.describe() + " rad, got " +
                             shown_text(trim(*text)) +
                             (degrees ? " = " + number_text(radians) + " rad" : ""));
  return std::nullopt;
}

std::optional<std::int64_t> read_integer(Problems& problems, const Field& field, std::int64_t lo,
                                         std::int64_t hi) {
  const std::string expected =
      "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  const auto text = scalar_text(problems, field, expected);
  if (!text) return std::nullopt;
  std::string_view body = trim(*text);
  if (!body.empty() && body[0] == '+') body.remove_prefix(1);
  std::int64_t value = 0;
  const auto result = std::from_chars(body.data(), body.data() + body.size(), value);
  if (body.empty() || result.ec != std::errc() || result.ptr != body.data() + body.size() ||
      value < lo || value > hi) {
    problems.report(field, "expected " + expected + ", got " + describe(field.node));
    return std::nullopt;
  }
  return value;
}

std::optional<std::uint64_t> read_unsigned(Problems& problems, const Field& field) {
  constexpr std::string_view kExpected = "an integer from 0 to 18446744073709551615";
  const auto text = scalar_text(problems, field, kExpected);
  if (!text) return std::nullopt;
  std::string_view body = trim(*text);
  if (!body.empty() && body[0] == '+') body.remove_prefix(1);
  std::uint64_t value = 0;
  const auto result = std::from_chars(body.data(), body.data() + body.size(), value);
  if (body.empty() || result.ec != std::errc() || result.ptr != body.data() + body.size()) {
    problems.report(field, "expected " + std::string(kExpected) + ", got " + describe(field.node));
    return std::nullopt;
  }
  return value;
}

std::optional<bool> read_bool(Problems& problems, const Field& field) {
  const auto text = scalar_text(problems, field, "true or false");
  if (!text) return std::nullopt;
  const std::string_view body = trim(*text);
  if (body == "true" || body == "True" || body == "TRUE") return true;
  if (body == "false" || body == "False" || body == "FALSE") return false;
  problems.report(field, "expected true or false, got " + describe(field.node));
  return std::nullopt;
}

std::optional<std::string> read_string(Problems& problems, const Field& field) {
  return scalar_text(problems, field, "a string");
}

std::optional<Eigen::Vector2d> read_vec2(Problems& problems, const Field& field,
                                         const Limits& limits) {
  if (!field.node.IsSequence() || field.node.size() != 2) {
    problems.report(field, "expected [x, y], got " + describe(field.node));
    return std::nullopt;
  }
  const auto parts = items(field);
  const auto x = read_number(problems, parts[0], limits);
  const auto y = read_number(problems, parts[1], limits);
  if (!x || !y) return std::nullopt;
  return Eigen::Vector2d(*x, *y);
}

std::optional<std::size_t> read_choice(Problems& problems, const Field& field,
                                       std::span<const std::string_view> names) {
  const std::string expected = "one of " + join(names, ", ");
  const auto text = scalar_text(problems, field, expected);
  if (!text) return std::nullopt;
  for (std::size_t k = 0; k < names.size(); ++k)
    if (*text == names[k]) return k;
  std::string what = "expected " + expected + ", got " + describe(field.node);
  if (const auto suggestion = closest_name(*text, names))
    what += ", did you mean `" + std::string(*suggestion) + "`?";
  problems.report(field, what);
  return std::nullopt;
}

std::vector<Field> items(const Field& sequence) {
  std::vector<Field> result;
  if (!sequence.node.IsSequence()) return result;
  result.reserve(sequence.node.size());
  std::size_t index = 0;
  for (const auto& item : sequence.node) {
    const YAML::Mark mark = item.IsNull() || item.Mark().is_null() ? sequence.mark : item.Mark();
    result.push_back({item, sequence.path + "." + std::to_string(index++), mark});
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// MapReader

MapReader::MapReader(Problems& problems, Field map, std::span<const std::string_view> known_keys,
                     std::span<const Section> sections)
    : problems_(problems), map_(std::move(map)) {
  if (!map_.node.IsDefined() || map_.node.IsNull()) {
    is_map_ = true;  // `avoidance:` = an empty map
    return;
  }
  if (!map_.node.IsMap()) {
    std::string expected = "a map of " + join(known_keys, ", ");
    problems_.report(map_, "expected " + expected + ", got " + describe(map_.node));
    return;
  }
  is_map_ = true;
  for (const auto& entry : map_.node) {
    const YAML::Mark key_mark = entry.first.Mark().is_null() ? map_.mark : entry.first.Mark();
    if (!entry.first.IsScalar()) {
      problems_.report(key_mark, map_.path, "expected a key name, got " + describe(entry.first));
      continue;
    }
    const std::string key = entry.first.Scalar();
    const std::string path = map_.path.empty() ? key : map_.path + "." + key;
    if (std::find(known_keys.begin(), known_keys.end(), key) == known_keys.end()) {
      std::string what = "unknown key";
      std::vector<std::string> homes;  // sections that do have this key
      for (const Section& section : sections)
        if (std::find(section.keys.begin(), section.keys.end(), key) != section.keys.end())
          homes.push_back("`" + std::string(section.path) + "." + key + "`");
      if (!homes.empty()) {
        what += ", did you mean ";
        for (std::size_t k = 0; k < homes.size(); ++k)
          what += (k == 0 ? "" : k + 1 == homes.size() ? " or " : ", ") + homes[k];
        what += "?";
      } else if (const auto suggestion = closest_name(key, known_keys)) {
        what += ", did you mean `" + std::string(*suggestion) + "`?";
      } else {
        what += " (known keys: " + join(known_keys, ", ") + ")";
      }
      problems_.report(key_mark, path, what);
      continue;
    }
    const auto duplicate = std::find_if(entries_.begin(), entries_.end(),
                                        [&](const Entry& e) { return e.key == key; });
    if (duplicate != entries_.end()) {
      problems_.report_in_text(
          key_mark, path,
          "duplicate key (first given on line " + std::to_string(duplicate->key_line + 1) + ")");
      continue;
    }
    const YAML::Node& value = entry.second;
    const YAML::Mark value_mark =
        value.IsNull() || value.Mark().is_null() ? key_mark : value.Mark();
    entries_.push_back({key, Field{value, path, value_mark}, key_mark.line});
  }
}

std::optional<Field> MapReader::get(std::string_view key) const {
  for (const Entry& entry : entries_)
    if (entry.key == key) return entry.value;
  return std::nullopt;
}

std::optional<Field> MapReader::require(std::string_view key, std::string_view expected) const {
  auto child = get(key);
  if (!child && is_map_) {
    const std::string path =
        map_.path.empty() ? std::string(key) : map_.path + "." + std::string(key);
    problems_.report(map_.mark, path, "missing, expected " + std::string(expected));
  }
  return child;
}

void MapReader::number(std::string_view key, double& out, const Limits& limits) const {
  if (const auto child = get(key))
    if (const auto value = read_number(problems_, *child, limits)) out = *value;
}

void MapReader::angle(std::string_view key, double& out, const Limits& limits) const {
  if (const auto child = get(key))
    if (const auto value = read_angle(problems_, *child, limits)) out = *value;
}

void MapReader::optional_number(std::string_view key, std::optional<double>& out,
                                const Limits& limits) const {
  const auto child = get(key);
  if (!child) return;
  if (child->node.IsNull()) {
    out.reset();
  } else if (const auto value = read_number(problems_, *child, limits)) {
    out = *value;
  }
}

void MapReader::optional_angle(std::string_view key, std::optional<double>& out,
                               const Limits& limits) const {
  const auto child = get(key);
  if (!child) return;
  if (child->node.IsNull()) {
    out.reset();
  } else if (const auto value = read_angle(problems_, *child, limits)) {
    out = *value;
  }
}

void MapReader::integer(std::string_view key, int& out, int lo, int hi) const {
  if (const auto child = get(key))
    if (const auto value = read_integer(problems_, *child, lo, hi)) out = static_cast<int>(*value);
}

void MapReader::boolean(std::string_view key, bool& out) const {
  if (const auto child = get(key))
    if (const auto value = read_bool(problems_, *child)) out = *value;
}

void MapReader::vec2(std::string_view key, Eigen::Vector2d& out, const Limits& limits) const {
  if (const auto child = get(key))
    if (const auto value = read_vec2(problems_, *child, limits)) out = *value;
}

}  // namespace swarmbox::yaml
