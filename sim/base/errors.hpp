// How a command ends when it does not succeed, turned into exit codes by main() alone: user
// mistakes (a broken scenario file, a bad flag, a missing file) are InputError (exit code 2), a
// run or write that could not finish is RuntimeFailure (exit code 1), and a command stopped by a
// signal is Interrupted (128 + the signal, as a shell reports it). Broken internal invariants are
// asserts, never these.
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

/// SIGINT or SIGTERM stopped the command after it kept what it had finished; the message says
/// what was kept and how to go on (exit code 128 + the signal: 130 for SIGINT, 143 for SIGTERM).
class Interrupted : public std::runtime_error {
 public:
  Interrupted(int signal_number, const std::string& message)
      : std::runtime_error(message), signal_number_(signal_number) {}
  int exit_code() const { return 128 + signal_number_; }

 private:
  int signal_number_;
};

}  // namespace swarmbox
