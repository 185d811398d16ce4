// Test helpers for loader errors, shared by the scenario tests.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/errors.hpp"
#include "sim/scenario/scenario_yaml.hpp"

namespace swarmbox::testing {

/// Every message of the InputError the load throws (a test failure if it does not throw).
inline std::vector<std::string> errors_of(const std::string& text,
                                          const std::vector<Override>& overrides = {}) {
  try {
    load_scenario_text(text, "test.yaml", overrides);
  } catch (const InputError& error) {
    EXPECT_FALSE(error.messages().empty());
    EXPECT_EQ(std::string(error.what()), error.messages().front());
    return error.messages();
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return {};
}

/// The lines, each followed by a newline.
inline std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += line + "\n";
  return text;
}

}  // namespace swarmbox::testing
