// User mistakes (a broken scenario file, a bad flag, a missing file) are thrown as InputError and
// turned into exit code 2 by main() alone. Broken internal invariants are asserts, never this.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace swarmbox {

/// Bad input. Each message is one line that says where (file:line:col: key.path) and what.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::string message)
      : std::runtime_error(message), messages_{std::move(message)} {}
  explicit InputError(std::vector<std::string> messages)
      : std::runtime_error(messages.empty() ? std::string("bad input") : messages.front()),
        messages_(std::move(messages)) {}
  /// Every problem found, one line each (a file's problems are reported at once).
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  std::vector<std::string> messages_;
};

/// A run that could not finish (exit code 1): e.g. the closed loop became too stiff to integrate,
/// or a file could not be written ("cannot write <file>: <reason>").
class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swarmbox
