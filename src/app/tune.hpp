#pragma once
// `ergopark tune`: designs every suburb's controller from the linearised closed loop (design/tuner.hpp)
// and writes the scenario again with only the controllers changed, plus a comment block with the design.
#include "design/tuner.hpp"

#include <optional>
#include <string>

namespace ergopark::app {

struct TuneArgs {
  std::string scenario;
  std::string out;                         // the tuned scenario file
  design::TuneGoals goals;
  std::string type = "lag";                // lag or pi
  std::optional<std::size_t> identify_days;  // SUMO: probe the plant for this many days and design from that
  std::optional<std::uint64_t> seed;
  double steady_error_percent = 2.0;        // goals.steady_error, in percent (set from it by command_tune)
  double model_error_utility = 1.0;         // the model error the report states effects of, in utils
};

int command_tune(const TuneArgs& args);

}  // namespace ergopark::app
