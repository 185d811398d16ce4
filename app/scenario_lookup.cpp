#include "app/scenario_lookup.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sim/base/closest_name.hpp"
#include "sim/base/errors.hpp"
#include "sim/base/message_text.hpp"

namespace fs = std::filesystem;

namespace swarmbox::app {

namespace {

/// Set by set_installed_scenario_dir (the Python module, from its own location).
std::string& installed_hint() {
  static std::string hint;
  return hint;
}

/// <folder of the running executable>/../share/swarmbox/scenarios: where `cmake --install` puts
/// the scenarios relative to bin/swarmbox. Empty when the executable's path is unknown.
std::string next_to_executable() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error || exe.empty()) return "";
  return (exe.parent_path().parent_path() / kInstalledScenarioDir).lexically_normal().string();
}

std::string first_comment(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) {
      line.erase(0, line.find_first_not_of("# "));
      return line;
    }
    if (!line.empty()) break;
  }
  return "";
}

}  // namespace

void set_installed_scenario_dir(const std::string& folder) {
  installed_hint() = folder;
}

std::string scenario_dir() {
  if (const char* env = std::getenv("SWARMBOX_SCENARIOS"); env && *env) return env;
  std::error_code error;
  std::string first;
  for (const std::string& candidate :
       {installed_hint(), next_to_executable(), std::string(SWARMBOX_SCENARIO_DIR)}) {
    if (candidate.empty()) continue;
    if (first.empty()) first = candidate;
    if (fs::is_directory(candidate, error)) return candidate;
  }
  return first;
}

std::vector<ShippedScenario> shipped_scenarios() {
  std::vector<ShippedScenario> found;
  const fs::path root(scenario_dir());
  std::error_code error;
  if (!fs::is_directory(root, error)) return found;
  for (const auto& entry : fs::recursive_directory_iterator(root, error)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    std::string name = fs::relative(entry.path(), root).replace_extension().generic_string();
    // fig3_formation_travel -> fig3: the part before the first '_' of the file name.
    const std::size_t slash = name.rfind('/');
    const std::size_t underscore = name.find('_', slash == std::string::npos ? 0 : slash);
    if (underscore != std::string::npos) name.erase(underscore);
    found.push_back({name, entry.path().string(), first_comment(entry.path())});
  }
  std::sort(found.begin(), found.end(),
            [](const ShippedScenario& a, const ShippedScenario& b) { return a.name < b.name; });
  return found;
}

std::string resolve_scenario(const std::string& name_or_path) {
  std::error_code error;
  if (fs::is_regular_file(name_or_path, error)) return name_or_path;
  if (fs::is_directory(name_or_path, error))
    throw InputError(name_or_path + ": is a folder, expected a scenario file (.yaml)");
  std::string names;
  std::vector<std::string> all_names;
  std::vector<const ShippedScenario*> by_last_part;  // `fig3` for paper/fig3
  const std::vector<ShippedScenario> shipped = shipped_scenarios();
  for (const ShippedScenario& s : shipped) {
    const std::string stem =
        fs::relative(s.path, scenario_dir()).replace_extension().generic_string();
    if (s.name == name_or_path || stem == name_or_path) return s.path;
    names += (names.empty() ? "" : ", ") + s.name;
    all_names.push_back(s.name);
    const std::string last = s.name.substr(s.name.rfind('/') + 1);
    const std::string last_stem = stem.substr(stem.rfind('/') + 1);
    if (!name_or_path.empty() && (last == name_or_path || last_stem == name_or_path))
      by_last_part.push_back(&s);
  }
  if (by_last_part.size() == 1 && name_or_path.find('/') == std::string::npos)
    return by_last_part.front()->path;
  const auto guess = closest_name(name_or_path, all_names);
  throw InputError(
      shown_text(name_or_path, 200) + ": no such file, and no shipped scenario of that name" +
      (guess ? ", did you mean " + *guess + "?" : std::string()) +
      (names.empty() ? std::string() : " (shipped: " + names + "; see `swarmbox list`)"));
}

std::vector<Override> scenario_overrides(const std::vector<std::string>& sets,
                                         const std::string& physics) {
  std::vector<Override> overrides;
  for (const std::string& text : sets) overrides.push_back(parse_override(text));
  if (!physics.empty()) overrides.push_back({"physics", physics});
  return overrides;
}

}  // namespace swarmbox::app
