// Scenario files: YAML -> Scenario with validation, `--set key.path=value` overrides, and the
// fully resolved scenario written back. Every error names file:line:col and the key path:
//   fig3.yaml:14:7: controller.c: expected a number, got "eight"
// and all problems of a file are reported at once (InputError::messages()).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace swarmbox {

/// One `--set key.path=value` (sweeps use the same form). Sequence items are addressed by
/// index: `robots.poses.0.2=0`.
struct Override {
  std::string path;
  std::string value;
};

/// Parses "key.path=value". Throws InputError on a missing '=' or an empty path.
Override parse_override(const std::string& text);

/// Loads and validates a scenario file, applying overrides on top of the file's values (an
/// override is validated exactly like a value in the file; its errors name `--set key=value`).
/// `robots.generate` is expanded into `poses`. Throws InputError listing every problem found.
Scenario load_scenario_file(const std::string& path, const std::vector<Override>& overrides = {});

/// The same from text; `display_name` stands for the file name in messages.
Scenario load_scenario_text(const std::string& text, const std::string& display_name,
                            const std::vector<Override>& overrides = {});

/// A scenario's text parsed once, for loading it again and again with different overrides (the
/// runs of a sweep). load(o) returns what load_scenario_text(text, display_name, o) returns or
/// throws, byte for byte, in less time: it copies the parsed tree instead of parsing the text.
/// load may be called from several threads at once.
class ParsedScenario {
 public:
  ParsedScenario(std::string text, std::string display_name);
  Scenario load(const std::vector<Override>& overrides = {}) const;

 private:
  struct Tree;
  std::string text_;
  std::string display_name_;
  std::shared_ptr<Tree> tree_;  ///< null when the text does not parse to a map
};

/// The fully resolved scenario as YAML (every key, defaults applied, angles in radians), so that
/// load_scenario_text(write_scenario_yaml(s)) reproduces s exactly.
std::string write_scenario_yaml(const Scenario& scenario);

}  // namespace swarmbox
