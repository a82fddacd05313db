#include "scenario/blocks.hpp"

#include <fmt/format.h>

namespace ergopark::scenario {
namespace {

// A spectral radius beyond this is unstable and refused unless the scenario accepts it (a pole on the
// unit circle, e.g. a PI controller's integrator, is only marginally stable: `check` warns).
constexpr double kUnitCircleTolerance = 1e-12;

std::optional<Eigen::MatrixXd> matrix(MapReader& map, std::string_view key) {
  const YAML::Node node = map.child(key, true);
  if (!node.IsDefined()) return std::nullopt;
  if (auto scalar = as_number(node)) return Eigen::MatrixXd::Constant(1, 1, *scalar);
  const auto fail = [&](const YAML::Node& at) {
    map.diagnostics().report(at.Mark(), map.key_path(key),
                             "expected a matrix (a number or a list of rows of numbers), found " + describe(at));
    return std::nullopt;
  };
  if (!node.IsSequence()) return fail(node);
  const auto rows = static_cast<Eigen::Index>(node.size());
  if (rows == 0) return Eigen::MatrixXd(0, 0);
  const auto cols = static_cast<Eigen::Index>(node[0].IsSequence() ? node[0].size() : 0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const YAML::Node row = node[static_cast<std::size_t>(i)];
    if (!row.IsSequence() || static_cast<Eigen::Index>(row.size()) != cols) return fail(row);
    for (Eigen::Index j = 0; j < cols; ++j) {
      const auto value = as_number(row[static_cast<std::size_t>(j)]);
      if (!value) return fail(row[static_cast<std::size_t>(j)]);
      m(i, j) = *value;
    }
  }
  return m;
}

std::optional<control::StateSpace> state_space(MapReader& map) {
  auto A = matrix(map, "A");
  auto B = matrix(map, "B");
  auto C = matrix(map, "C");
  auto D = matrix(map, "D");
  if (!A || !B || !C || !D) return std::nullopt;
  try {
    return control::StateSpace(*A, *B, *C, *D);
  } catch (const std::invalid_argument& e) {
    map.report("A", e.what());
    return std::nullopt;
  }
}

std::optional<std::size_t> steps_of(MapReader& map) {
  // Shift registers are dense n x n matrices whose poles are computed at load: keep n modest.
  const auto steps = map.count("steps", true, {1, 500, "steps"});
  if (!steps) return std::nullopt;
  return static_cast<std::size_t>(*steps);
}

}  // namespace

bool check_stability(MapReader& parent, std::string_view key, const control::StateSpace& system, bool accept_unstable) {
  const double radius = system.spectral_radius();
  if (radius <= 1.0 + kUnitCircleTolerance || accept_unstable) return true;
  parent.report(key, fmt::format("expected a stable system (spectral radius < 1, Theorem 1), found spectral radius "
                                 "{:.6g}; set accept_unstable: true to run it anyway",
                                 radius));
  return false;
}

std::string_view name(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::lag: return "lag";
    case ControllerKind::pi: return "pi";
    case ControllerKind::state_space: return "state_space";
  }
  return "";
}

std::string_view name(FilterKind kind) {
  switch (kind) {
    case FilterKind::delay: return "delay";
    case FilterKind::moving_average: return "moving_average";
    case FilterKind::state_space: return "state_space";
  }
  return "";
}

std::optional<ControllerBlock> read_controller(MapReader& map) {
  if (!map.ok()) return std::nullopt;
  const std::string type = map.text("type", true).value_or("");
  std::optional<ControllerBlock> block;
  if (type == "lag") {
    auto alpha = map.number("alpha", true), beta = map.number("beta", true), kappa = map.number("kappa", true);
    if (alpha && beta && kappa) block = ControllerBlock{ControllerKind::lag, control::lag_controller(*alpha, *beta, *kappa)};
  } else if (type == "pi") {
    auto kp = map.number("kp", true), ki = map.number("ki", true);
    if (kp && ki) block = ControllerBlock{ControllerKind::pi, control::pi_controller(*kp, *ki)};
  } else if (type == "state_space") {
    if (auto system = state_space(map)) block = ControllerBlock{ControllerKind::state_space, *system};
  } else if (map.has("type")) {
    map.report("type", "expected lag, pi or state_space, found '" + type + "'");
  }
  const double feedforward = map.number("feedforward", false).value_or(0.0);
  if (block) block->feedforward = feedforward;
  return block;
}

std::optional<FilterBlock> read_filter(MapReader& map, control::FilterStart fallback_start) {
  if (!map.ok()) return std::nullopt;
  const std::string type = map.text("type", true).value_or("");
  std::optional<FilterBlock> block;
  if (type == "delay") {
    if (auto steps = steps_of(map)) block = FilterBlock{FilterKind::delay, control::delay(*steps)};
  } else if (type == "moving_average") {
    if (auto steps = steps_of(map)) block = FilterBlock{FilterKind::moving_average, control::moving_average(*steps)};
  } else if (type == "state_space") {
    auto system = state_space(map);
    if (system && !system->is_strictly_proper())
      map.report("D", "expected D = 0: a filter must be strictly proper, since its output sets the incentive "
                      "that produces its own input");
    else if (system)
      block = FilterBlock{FilterKind::state_space, *system};
  } else if (map.has("type")) {
    map.report("type", "expected delay, moving_average or state_space, found '" + type + "'");
  }
  control::FilterStart start = fallback_start;
  if (auto text = map.text("initial", false)) {
    if (*text == "reference") start = control::FilterStart::reference;
    else if (*text == "zero") start = control::FilterStart::zero;
    else map.report("initial", "expected zero or reference, found '" + *text + "'");
  }
  if (block) block->start = start;
  return block;
}

std::optional<control::Limits> read_limits(MapReader& map) {
  if (!map.ok()) return std::nullopt;
  const auto lo = map.number("min", true), hi = map.number("max", true);
  if (!lo || !hi) return std::nullopt;
  if (!(*lo <= *hi)) {
    map.check("max", false, fmt::format("max >= min = {}", *lo), *hi);
    return std::nullopt;
  }
  return control::Limits{*lo, *hi};
}

}  // namespace ergopark::scenario
