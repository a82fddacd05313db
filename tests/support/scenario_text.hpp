#pragma once
// Scenario texts for tests that edit a bundled scenario: its text, and every problem the parser finds
// in an edited one (one per line, "" if it parses).
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "support/test_support.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace ergopark::test_support {

inline std::string text_of(const std::string& relative) {
  std::ifstream in(source_path(relative));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string problems(const std::string& text) {
  try {
    scenario::parse_scenario(text, "test.yaml");
  } catch (const scenario::InputError& e) {
    std::string all;
    for (const auto& p : e.problems()) all += p.to_string() + "\n";
    return all;
  }
  return "";
}

}  // namespace ergopark::test_support
