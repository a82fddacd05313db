#pragma once
// What the tests of `ergopark estimate` share: Biogeme's Swissmetro data (skipped where absent), the
// first problem of a bad input, a parameter's estimate by name.
#include "estimate/estimation.hpp"
#include "scenario/input_error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

namespace ergopark::estimate::test_support {

inline const std::string kSwissmetro = ERGOPARK_SOURCE_DIR "/../shared/data/swissmetro.dat";

#define REQUIRE_SWISSMETRO()                                                                             \
  if (!std::filesystem::exists(::ergopark::estimate::test_support::kSwissmetro))                             \
  GTEST_SKIP() << ::ergopark::estimate::test_support::kSwissmetro << " is absent (tools/get_swissmetro.sh fetches Biogeme's copy)"

// The first problem's "file:line:col: key: message".
inline std::string problem_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const scenario::InputError& e) {
    return e.problems().front().to_string();
  }
  return "no error";
}

inline const ParameterEstimate& find(const Fit& fit, const std::string& name) {
  for (const auto& p : fit.parameters)
    if (p.name == name) return p;
  throw std::runtime_error("no parameter " + name);
}

}  // namespace ergopark::estimate::test_support
