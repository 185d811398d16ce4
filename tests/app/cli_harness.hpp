// Test harness for end-to-end tests of the real `swarmbox` binary: run it in a folder, capture
// stdout, stderr and the exit code; small readers for the files a run writes.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/temp_folder.hpp"

namespace swarmbox::test {

namespace fs = std::filesystem;

/// What one invocation of the binary did.
struct CliResult {
  int exit_code = -1;  ///< the process's exit status; 128 + signal if it was killed
  std::string out;     ///< everything written to stdout
  std::string err;     ///< everything written to stderr

  /// stderr split into lines (without the trailing newline).
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// Runs SWARMBOX_EXE with `args` in folder `cwd`, stdout/stderr captured through files in `cwd`,
/// killed after `timeout_seconds` (a hang is a failure, reported as exit code 128 + SIGALRM).
/// The child sees the shipped scenarios of the source tree unless `scenario_dir` names another
/// folder (SWARMBOX_SCENARIOS).
inline CliResult run_cli(const std::vector<std::string>& args, const fs::path& cwd,
                         unsigned timeout_seconds = 60, const std::string& scenario_dir = "") {
  const fs::path out_file = cwd / ".cli_stdout";
  const fs::path err_file = cwd / ".cli_stderr";
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(127);
    if (scenario_dir.empty())
      unsetenv("SWARMBOX_SCENARIOS");
    else
      setenv("SWARMBOX_SCENARIOS", scenario_dir.c_str(), 1);
    const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0) _exit(127);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    close(out);
    close(err);
    alarm(timeout_seconds);  // survives exec: SIGALRM kills a hanging binary
    std::vector<char*> argv;
    std::string exe = SWARMBOX_EXE;
    argv.push_back(exe.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  CliResult result;
  int status = 0;
  if (pid > 0 && waitpid(pid, &status, 0) == pid) {
    if (WIFEXITED(status))
      result.exit_code = WEXITSTATUS(status);
    else if (WIFSIGNALED(status))
      result.exit_code = 128 + WTERMSIG(status);
  }
  result.out = read_text(out_file);
  result.err = read_text(err_file);
  std::error_code ignored;
  fs::remove(out_file, ignored);
  fs::remove(err_file, ignored);
  return result;
}

/// The value of `key` in summary.json (at the top level or among its "metrics"); the text must
/// be valid JSON, else nlohmann-json throws and the test fails.
inline std::optional<nlohmann::json> json_value(const std::string& json, const std::string& key) {
  const nlohmann::json root = nlohmann::json::parse(json);
  if (root.contains(key)) return root.at(key);
  if (root.contains("metrics") && root.at("metrics").contains(key))
    return root.at("metrics").at(key);
  return std::nullopt;
}

/// The number `key` holds, if the key is there with a number.
inline std::optional<double> json_number(const std::string& json, const std::string& key) {
  const auto value = json_value(json, key);
  if (!value || !value->is_number()) return std::nullopt;
  return value->get<double>();
}

/// The value of `key` as JSON text (a number, true/false/null, or a quoted string).
inline std::optional<std::string> json_token(const std::string& json, const std::string& key) {
  const auto value = json_value(json, key);
  if (!value) return std::nullopt;
  return value->dump();
}

/// summary.json without the two keys that measure the machine, not the simulation.
inline std::string without_timing(const std::string& json) {
  std::istringstream in(json);
  std::string kept;
  for (std::string line; std::getline(in, line);)
    if (line.find("\"wall_seconds\"") == std::string::npos &&
        line.find("\"real_time_factor\"") == std::string::npos)
      kept += line + '\n';
  return kept;
}

/// Width and height from a PNG's IHDR, or nullopt if the file is not a PNG.
inline std::optional<std::pair<unsigned, unsigned>> png_size(const fs::path& path) {
  const std::string bytes = read_text(path);
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, signature) != 0 || bytes.compare(12, 4, "IHDR") != 0)
    return std::nullopt;
  auto be32 = [&](std::size_t at) {
    unsigned v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return std::pair{be32(16), be32(20)};
}

}  // namespace swarmbox::test
