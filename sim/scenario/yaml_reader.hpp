// Checked reading of yaml-cpp nodes into typed values (internal to the scenario loader).
//
// Every reader reports a problem instead of throwing, so one pass over a file finds all of its
// mistakes; `Problems` turns each into one line that says where and what:
//   fig3.yaml:14:7: controller.c: expected a number, got "eight"
// A value that came from a `--set key=value` override is located by the override instead:
//   --set controller.c=eight: controller.c: expected a number, got "eight"
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "sim/base/closest_name.hpp"

namespace swarmbox::yaml {

/// A node together with its key path ("robots.poses.2") and the best place to point at: the
/// value itself, or its key when the value is empty (yaml-cpp marks an empty value at the next
/// token, often on the next line).
struct Field {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

/// The problems found so far, with enough context to say where each one is.
class Problems {
 public:
  explicit Problems(std::string display_name) : display_name_(std::move(display_name)) {}

  /// Values at `path` and below came from this override (`label` = "--set path=value"); so did
  /// the maps in `created_paths`, which the override had to create to reach `path`.
  void add_override(std::string label, std::string path, std::vector<std::string> created_paths);

  void report(const Field& where, const std::string& what) { report(where.mark, where.path, what); }
  void report(const YAML::Mark& mark, const std::string& path, const std::string& what);
  /// A problem of the file's own text at `mark` (a duplicate key), never an override's, even
  /// when an override sets the same key.
  void report_in_text(const YAML::Mark& mark, const std::string& path, const std::string& what) {
    add_entry(nullptr, mark, path, what);
  }
  /// Like report, for a problem of the value as a whole (a pose that overlaps another robot):
  /// when an override set the value or any part of it (`--set robots.poses.3.0=1`), that
  /// override is named.
  void report_whole(const Field& where, const std::string& what);
  /// Whether an override set the value at `path`, or any part of it.
  bool set_by_override(const std::string& path) const { return override_touching(path); }
  /// A problem of an override itself (e.g. an index past the end of a list).
  void report_override(const std::string& label, const std::string& path, const std::string& what);
  /// A problem of the whole file (no key path), e.g. "expected a map, got a list".
  void report_file(const YAML::Mark& mark, const std::string& what);

  /// Not a problem, but likely a mistake the file should know about (a heading of 90 rad): one
  /// line located like a problem's, kept apart from them in warnings().
  void warn(const Field& where, const std::string& what);
  const std::vector<std::string>& warnings() const { return warnings_; }

  std::size_t count() const { return entries_.size(); }
  /// One line per problem: file problems in file order, then override problems.
  std::vector<std::string> messages() const;
  /// Throws InputError(messages()) if anything was reported.
  void throw_if_any() const;

 private:
  struct OverrideSource {
    std::string label;
    std::string path;
    std::vector<std::string> created_paths;
  };
  struct Entry {
    int group;  ///< 0 = located in the file, 1 = an override, 2 = nowhere in particular
    int line;   ///< 0-based file line; for an override, its index
    int column;
    std::size_t order;
    std::string text;
  };
  const OverrideSource* override_for(const std::string& path) const;
  /// override_for, or else the last override of a part of `path`.
  const OverrideSource* override_touching(const std::string& path) const;
  void add_entry(const OverrideSource* source, const YAML::Mark& mark, const std::string& path,
                 const std::string& what);
  /// Position of an override in the command line, so its problems are listed in that order.
  int override_index(const std::string& label) const;

  std::string display_name_;
  std::vector<OverrideSource> overrides_;
  std::vector<Entry> entries_;
  std::vector<std::string> warnings_;
};

/// Inclusive/exclusive bounds of an accepted number.
struct Limits {
  double lo;
  double hi;
  bool lo_open = false;  ///< lo itself is not accepted
  bool hi_open = false;

  /// (0, hi]
  static Limits positive(double hi) { return {0.0, hi, true, false}; }
  /// [0, hi]
  static Limits non_negative(double hi) { return {0.0, hi, false, false}; }
  /// [-bound, bound]
  static Limits symmetric(double bound) { return {-bound, bound, false, false}; }
  bool contains(double value) const;
  /// "> 0 and <= 100"
  std::string describe() const;
};

/// "did you mean `radius`?" support (sim/base/closest_name.hpp, shared with the command line).
using ::swarmbox::closest_name;

/// How a value reads in a message: 5, "eight", nothing, a list of 3 items, 2 numbers, a map.
std::string describe(const YAML::Node& node);
/// A string in double quotes with control characters escaped, shortened if very long.
std::string quoted(std::string_view text);

/// Parses a whole scalar as a finite decimal number (YAML core schema: 1, -2.5, 1e-3, +4).
std::optional<double> parse_finite_number(std::string_view text);

// Typed readers: each returns nullopt after reporting a problem.
std::optional<double> read_number(Problems&, const Field&, const Limits&);
/// Radians, or a string with a `deg` suffix ("45deg", "-90 deg").
std::optional<double> read_angle(Problems&, const Field&, const Limits&);
std::optional<std::int64_t> read_integer(Problems&, const Field&, std::int64_t lo, std::int64_t hi);
std::optional<std::uint64_t> read_unsigned(Problems&, const Field&);
std::optional<bool> read_bool(Problems&, const Field&);
std::optional<std::string> read_string(Problems&, const Field&);
/// [x, y], each coordinate within `limits`.
std::optional<Eigen::Vector2d> read_vec2(Problems&, const Field&, const Limits&);
/// One of `names`; the index of the match.
std::optional<std::size_t> read_choice(Problems&, const Field&,
                                       std::span<const std::string_view> names);

/// The items of a sequence as Fields ("path.0", "path.1", ...).
std::vector<Field> items(const Field& sequence);

/// A nested map's key list, named by its path ("controller").
struct Section {
  std::string_view path;
  std::span<const std::string_view> keys;
};

/// A map whose keys are checked against a known list: an unknown key (with its closest known
/// name, or the section it belongs to when it is a key of one of `sections`), a duplicate key,
/// or a value that is not a map is reported on construction. An empty value (`avoidance:`)
/// reads as an empty map.
class MapReader {
 public:
  MapReader(Problems& problems, Field map, std::span<const std::string_view> known_keys,
            std::span<const Section> sections = {});

  bool is_map() const { return is_map_; }
  const Field& field() const { return map_; }
  Problems& problems() const { return problems_; }
  bool has(std::string_view key) const { return get(key).has_value(); }
  std::optional<Field> get(std::string_view key) const;
  /// Reports "missing key" and returns nullopt when absent.
  std::optional<Field> require(std::string_view key, std::string_view expected) const;

  // Set `out` when the key is present and valid; keep it (the default) when absent.
  void number(std::string_view key, double& out, const Limits& limits) const;
  void angle(std::string_view key, double& out, const Limits& limits) const;
  /// An empty value (`gain_limit: null` or `gain_limit:`) means absent.
  void optional_number(std::string_view key, std::optional<double>& out,
                       const Limits& limits) const;
  void optional_angle(std::string_view key, std::optional<double>& out, const Limits& limits) const;
  void integer(std::string_view key, int& out, int lo, int hi) const;
  void boolean(std::string_view key, bool& out) const;
  void vec2(std::string_view key, Eigen::Vector2d& out, const Limits& limits) const;
  /// An enum whose names come from to_string(E) over `values`.
  template <class E>
  void choice(std::string_view key, E& out, std::span<const E> values) const {
    const auto child = get(key);
    if (!child) return;
    std::vector<std::string_view> names;
    for (const E value : values) names.emplace_back(to_string(value));
    if (const auto index = read_choice(problems_, *child, names)) out = values[*index];
  }

 private:
  struct Entry {
    std::string key;
    Field value;
    int key_line = 0;  ///< 0-based line of the key in the file (an override may move the value)
  };
  Problems& problems_;
  Field map_;
  bool is_map_ = false;
  std::vector<Entry> entries_;
  std::vector<std::string> warnings_;
};

}  // namespace swarmbox::yaml
