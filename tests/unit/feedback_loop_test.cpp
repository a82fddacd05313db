// The closed loop of the paper's Fig. 2 with a deterministic test plant (loop/feedback_loop.hpp).
#include "control/controller.hpp"
#include "control/state_space.hpp"
#include "loop/feedback_loop.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"
#include "random/random.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using ergopark::control::Controller;
using ergopark::control::delay;
using ergopark::control::lag_controller;
using ergopark::control::moving_average;
using ergopark::control::StateSpace;
using ergopark::loop::FeedbackLoop;
using ergopark::loop::LoopState;
using ergopark::loop::Plant;
using ergopark::loop::PlantOutput;
using ergopark::loop::SignalLayout;
using ergopark::loop::SuburbControl;
using ergopark::random::make_rng;
using ergopark::random::Rng;

constexpr double kDrivers = 100.0;

// Occupancy y_j = offset_j + slope_j pi_j (+ optional uniform noise from the loop's generator); the City gets
// the rest of kDrivers. One class, whose choices are the occupancy; metrics: k and pi_0 + pi_1.
class LinearPlant final : public Plant {
 public:
  LinearPlant(std::vector<double> offset, std::vector<double> slope, bool noisy = false)
      : offset_(std::move(offset)), slope_(std::move(slope)), noisy_(noisy) {}

  void start_run(std::uint64_t run, Rng& /*rng*/) override { starts.push_back(run); }

  void step(std::size_t k, std::span<const double> incentive, Rng& rng, const PlantOutput& out) override {
    const auto zero = [](std::span<const double> s) { return std::all_of(s.begin(), s.end(), [](double v) { return v == 0.0; }); };
    outputs_arrived_zeroed = outputs_arrived_zeroed && zero(out.occupancy) && zero(out.choices) && zero(out.metrics);
    steps.push_back(k);
    double suburbs = 0.0;
    for (std::size_t j = 0; j < offset_.size(); ++j) {
      out.occupancy[j] = offset_[j] + slope_[j] * incentive[j] + (noisy_ ? ergopark::random::uniform01(rng) : 0.0);
      suburbs += out.occupancy[j];
    }
    out.occupancy[offset_.size()] = kDrivers - suburbs;
    std::copy(out.occupancy.begin(), out.occupancy.end(), out.choices.begin());
    out.metrics[0] = static_cast<double>(k);
    out.metrics[1] = incentive[0] + incentive[1];
  }

  std::vector<std::uint64_t> starts;
  std::vector<std::size_t> steps;
  bool outputs_arrived_zeroed = true;

 private:
  std::vector<double> offset_, slope_;
  bool noisy_;
};

SignalLayout two_suburb_layout() { return SignalLayout({"a", "b"}, "city", {"all"}, {"k", "sum"}); }

// Suburb a: r = 25, the paper's C_1, one-step delay; suburb b: r = 35, the paper's C_2, a two-step delay.
FeedbackLoop two_suburb_loop() {
  return FeedbackLoop({SuburbControl{25.0, Controller(lag_controller(-0.01, 0.9, 0.15)), delay(1)},
                       SuburbControl{35.0, Controller(lag_controller(-0.01, 0.99, 0.2)), delay(2)}});
}

// One step of Fig. 2 by hand for suburb j.
struct HandSuburb {
  HandSuburb(double reference_, double alpha_, double beta_, double kappa_, double offset_, double slope_,
             std::size_t delay_steps_, std::size_t average_steps_)
      : reference(reference_), alpha(alpha_), beta(beta_), kappa(kappa_), offset(offset_), slope(slope_),
        delay_steps(delay_steps_), average_steps(average_steps_) {}

  double reference, alpha, beta, kappa, offset, slope;
  std::size_t delay_steps;    // filter: y[k - d] if > 0, else
  std::size_t average_steps;  // filter: mean(y[k-w..k-1])
  std::vector<double> y;      // realised occupancy so far
  double pi_previous = 0.0, e_previous = 0.0;

  double yhat() const {
    const std::size_t k = y.size();
    if (delay_steps > 0) return k >= delay_steps ? y[k - delay_steps] : 0.0;
    double sum = 0.0;
    for (std::size_t i = k >= average_steps ? k - average_steps : 0; i < k; ++i) sum += y[i];
    return sum / static_cast<double>(average_steps);
  }
  // Returns (e, pi) of this step and records y.
  std::pair<double, double> step() {
    const double e = reference - yhat();
    const double pi = beta * pi_previous + kappa * (e - alpha * e_previous);
    pi_previous = pi;
    e_previous = e;
    y.push_back(offset + slope * pi);
    return {e, pi};
  }
};

void expect_near_rel(double got, double expected, const char* what, std::size_t k) {
  EXPECT_NEAR(got, expected, 1e-10 * std::max(1.0, std::abs(expected))) << what << " at step " << k;
}

// A two-suburb row's incentives and errors (signals 0-3) against the hand computation.
void expect_control_signals(const std::vector<double>& row, double pia, double pib, double ea, double eb, std::size_t k) {
  expect_near_rel(row[0], pia, "incentive.a", k);
  expect_near_rel(row[1], pib, "incentive.b", k);
  expect_near_rel(row[2], ea, "error.a", k);
  expect_near_rel(row[3], eb, "error.b", k);
}

TEST(FeedbackLoop, InitialStateIsAllZero) {
  const FeedbackLoop loop = two_suburb_loop();
  EXPECT_EQ(loop.num_suburbs(), 2U);
  const LoopState state = loop.initial_state();
  // two lags, delay(1), delay(2), and the City's delay(1) (empty: the City has no reference here)
  EXPECT_EQ(state.x, std::vector<double>(1 + 1 + 1 + 2 + 1, 0.0));
  EXPECT_EQ(state.x_next.size(), state.x.size());
}

TEST(FeedbackLoop, StepsFollowTheHandIteratedClosedLoop) {
  const FeedbackLoop loop = two_suburb_loop();
  const SignalLayout layout = two_suburb_layout();
  LinearPlant plant({10.0, 15.0}, {2.0, 0.5});
  HandSuburb a(25.0, -0.01, 0.9, 0.15, 10.0, 2.0, 1, 0);
  HandSuburb b(35.0, -0.01, 0.99, 0.2, 15.0, 0.5, 2, 0);

  Rng rng = make_rng(1, 0);
  LoopState state = loop.initial_state();
  std::vector<double> row(layout.size(), -1.0);
  for (std::size_t k = 0; k < 300; ++k) {
    loop.step(k, state, plant, rng, layout, row);
    const auto [ea, pia] = a.step();
    const auto [eb, pib] = b.step();
    expect_control_signals(row, pia, pib, ea, eb, k);
    expect_near_rel(row[4], a.y.back(), "occupancy.a", k);
    expect_near_rel(row[5], b.y.back(), "occupancy.b", k);
    expect_near_rel(row[6], kDrivers - a.y.back() - b.y.back(), "occupancy.city", k);
    for (std::size_t l = 0; l < 3; ++l) EXPECT_EQ(row[7 + l], row[4 + l]) << "choices at step " << k;
    const auto swing = [k](const HandSuburb& h) { return k == 0 ? 0.0 : std::abs(h.y[k] - h.y[k - 1]); };
    expect_near_rel(row[10], swing(a), "swing.a", k);
    expect_near_rel(row[11], swing(b), "swing.b", k);
    EXPECT_EQ(row[12], static_cast<double>(k));
    expect_near_rel(row[13], pia + pib, "metric.sum", k);
    if (HasFailure()) return;
  }
  EXPECT_TRUE(plant.outputs_arrived_zeroed);
  // At step 0 the filters are empty: e = r.
  // (Checked again explicitly since it is where an off-by-one in the filter would show first.)
  LoopState fresh = loop.initial_state();
  LinearPlant second({10.0, 15.0}, {2.0, 0.5});
  loop.step(0, fresh, second, rng, layout, row);
  EXPECT_EQ(row[2], 25.0);
  EXPECT_EQ(row[3], 35.0);
  EXPECT_DOUBLE_EQ(row[0], 0.15 * 25.0);
  EXPECT_DOUBLE_EQ(row[1], 0.2 * 35.0);
}

TEST(FeedbackLoop, MovingAverageFilter) {
  const FeedbackLoop loop({SuburbControl{25.0, Controller(lag_controller(-0.01, 0.9, 0.15)), moving_average(3)},
                           SuburbControl{35.0, Controller(lag_controller(0.2, 0.5, 0.3)), moving_average(1)}});
  const SignalLayout layout = two_suburb_layout();
  LinearPlant plant({5.0, 20.0}, {3.0, 1.0});
  HandSuburb a(25.0, -0.01, 0.9, 0.15, 5.0, 3.0, 0, 3);
  HandSuburb b(35.0, 0.2, 0.5, 0.3, 20.0, 1.0, 0, 1);
  Rng rng = make_rng(1, 0);
  LoopState state = loop.initial_state();
  std::vector<double> row(layout.size());
  for (std::size_t k = 0; k < 200; ++k) {
    loop.step(k, state, plant, rng, layout, row);
    const auto [ea, pia] = a.step();
    const auto [eb, pib] = b.step();
    expect_control_signals(row, pia, pib, ea, eb, k);
    if (HasFailure()) return;
  }
}

TEST(FeedbackLoop, SimulateRunsStepsInOrderAndPassesTheGenerator) {
  const FeedbackLoop loop = two_suburb_loop();
  const SignalLayout layout = two_suburb_layout();

  // By hand: start_run, then step() k = 0..K-1 from the initial state, with the same generator.
  LinearPlant manual_plant({10.0, 15.0}, {2.0, 0.5}, true);
  Rng manual_rng = make_rng(9, 42);
  manual_plant.start_run(42, manual_rng);
  LoopState state = loop.initial_state();
  std::vector<std::vector<double>> expected;
  std::vector<double> row(layout.size());
  for (std::size_t k = 0; k < 25; ++k) {
    loop.step(k, state, manual_plant, manual_rng, layout, row);
    expected.push_back(row);
  }

  LinearPlant plant({10.0, 15.0}, {2.0, 0.5}, true);
  Rng rng = make_rng(9, 42);
  std::vector<std::size_t> sunk;
  std::vector<std::vector<double>> rows;
  loop.simulate(42, 25, plant, rng, layout, [&](std::size_t k, std::span<const double> r) {
    sunk.push_back(k);
    rows.emplace_back(r.begin(), r.end());
  });
  EXPECT_EQ(plant.starts, std::vector<std::uint64_t>{42});
  std::vector<std::size_t> in_order(25);
  for (std::size_t k = 0; k < 25; ++k) in_order[k] = k;
  EXPECT_EQ(sunk, in_order);
  EXPECT_EQ(plant.steps, in_order);
  EXPECT_EQ(rows, expected);
  // The noise came from the generator: occupancy.a is not the noiseless value.
  EXPECT_NE(rows[0][4], 10.0 + 2.0 * rows[0][0]);
}

TEST(FeedbackLoop, RejectsFiltersThatAreNotStrictlyProper) {
  // A filter with D != 0 would make y[k] depend on itself.
  EXPECT_THROW(FeedbackLoop({SuburbControl{25.0, Controller(lag_controller(-0.01, 0.9, 0.15)),
                                           lag_controller(-0.01, 0.9, 0.15)}}),
               std::invalid_argument);
  const StateSpace identity(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                            Eigen::MatrixXd::Ones(1, 1));
  EXPECT_THROW(FeedbackLoop({SuburbControl{25.0, Controller(lag_controller(-0.01, 0.9, 0.15)), delay(1)},
                             SuburbControl{35.0, Controller(lag_controller(-0.01, 0.9, 0.15)), identity}}),
               std::invalid_argument);
  EXPECT_NO_THROW(FeedbackLoop({SuburbControl{25.0, Controller(lag_controller(-0.01, 0.9, 0.15)), delay(1)}}));
}

}  // namespace

namespace {

// A plant that reports occupancy 10 + pi_j but whose authorities measure twice the occupancy.
class DoublingPlant final : public Plant {
 public:
  void start_run(std::uint64_t /*run*/, Rng& /*rng*/) override {}
  void step(std::size_t /*k*/, std::span<const double> incentive, Rng& /*rng*/, const PlantOutput& out) override {
    for (std::size_t j = 0; j < 2; ++j) out.occupancy[j] = 10.0 + incentive[j];
  }
  void measure(const PlantOutput& out, std::span<double> measured) const override {
    for (std::size_t j = 0; j < measured.size(); ++j) measured[j] = 2.0 * out.occupancy[j];
  }
};

}  // namespace

TEST(FeedbackLoop, FiltersStartingAtTheReferenceSeeNoErrorBeforeTheFirstMeasurement) {
  // A moving average over 3 steps started at r: yhat = r until measurements replace the start.
  const FeedbackLoop loop({SuburbControl{25.0, Controller(lag_controller(0.0, 0.5, 0.1), std::nullopt, 4.0), moving_average(3),
                                         ergopark::loop::FilterStart::reference},
                           SuburbControl{35.0, Controller(lag_controller(0.0, 0.5, 0.1), std::nullopt, 4.0), delay(2),
                                         ergopark::loop::FilterStart::reference}});
  const SignalLayout layout = two_suburb_layout();
  LinearPlant plant({25.0 - 4.0, 35.0 - 4.0}, {1.0, 1.0});  // at pi = 4 the plant meets both references
  Rng rng = make_rng(1, 0);
  std::vector<std::vector<double>> rows;
  loop.simulate(0, 6, plant, rng, layout, [&](std::size_t, std::span<const double> row) { rows.emplace_back(row.begin(), row.end()); });
  for (std::size_t k = 0; k < 6; ++k) expect_control_signals(rows[k], 4.0, 4.0, 0.0, 0.0, k);  // at rest from the start
}

TEST(FeedbackLoop, FiltersSeeWhatThePlantMeasures) {
  const FeedbackLoop loop({SuburbControl{25.0, Controller(lag_controller(0.0, 0.5, 0.1)), delay(1)},
                           SuburbControl{35.0, Controller(lag_controller(0.0, 0.5, 0.1)), delay(1)}});
  const SignalLayout layout = two_suburb_layout();
  DoublingPlant plant;
  Rng rng = make_rng(1, 0);
  std::vector<std::vector<double>> rows;
  loop.simulate(0, 2, plant, rng, layout, [&](std::size_t, std::span<const double> row) { rows.emplace_back(row.begin(), row.end()); });
  // Step 0: e = r, pi = 0.1 r, occupancy 10 + pi, measured twice that; step 1's error uses the measurement.
  expect_near_rel(rows[1][2], 25.0 - 2.0 * (10.0 + 2.5), "error.a", 1);
  expect_near_rel(rows[1][3], 35.0 - 2.0 * (10.0 + 3.5), "error.b", 1);
}
