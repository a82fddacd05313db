#pragma once
// Reading the control blocks a scenario names, wherever they appear (a suburb's controller and filter,
// the City's filter, a policy's own controller): each kind is a type, read once, with its problems
// reported through the MapReader like every other key.
#include "control/controller.hpp"
#include "control/state_space.hpp"
#include "scenario/yaml_reader.hpp"

#include <optional>
#include <string_view>

namespace ergopark::scenario {

enum class ControllerKind { lag, pi, state_space };
enum class FilterKind { delay, moving_average, state_space };
std::string_view name(ControllerKind kind);
std::string_view name(FilterKind kind);

struct ControllerBlock {
  ControllerKind kind;
  control::StateSpace system;
  double feedforward = 0.0;  // `feedforward:`, the incentive at zero error
};
struct FilterBlock {
  FilterKind kind;
  control::StateSpace system;
  control::FilterStart start = control::FilterStart::zero;  // `initial: zero | reference`
};

// {type: lag, alpha, beta, kappa} | {type: pi, kp, ki} | {type: state_space, A, B, C, D}, with an optional
// feedforward.
std::optional<ControllerBlock> read_controller(MapReader& map);
// {type: delay, steps} | {type: moving_average, steps} | {type: state_space, A, B, C, D (= 0)}, with an
// optional `initial` (default `fallback_start`).
std::optional<FilterBlock> read_filter(MapReader& map, control::FilterStart fallback_start);
// Theorem 1 needs every controller and filter stable (spectral radius < 1): reports `key` of `parent`
// otherwise, unless the scenario accepts it. Returns whether the system may run.
bool check_stability(MapReader& parent, std::string_view key, const control::StateSpace& system, bool accept_unstable);
// {min, max} with min <= max.
std::optional<control::Limits> read_limits(MapReader& map);

}  // namespace ergopark::scenario
