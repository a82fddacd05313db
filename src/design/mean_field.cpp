#include "design/mean_field.hpp"

#include "choice/response.hpp"
#include "loop/plant.hpp"
#include "loop/signals.hpp"

#include <algorithm>
#include <limits>
#include <string>

namespace ergopark::design {
namespace {

class MeanFieldPlant final : public loop::Plant {
 public:
  explicit MeanFieldPlant(const choice::Population& population) : population_(population) {}
  void start_run(std::uint64_t /*run*/, random::Rng& /*rng*/) override {}
  void step(std::size_t /*k*/, std::span<const double> incentive, random::Rng& /*rng*/,
            const loop::PlantOutput& out) override {
    const choice::Response r = choice::response(population_, incentive);
    std::copy(r.expected.begin(), r.expected.end(), out.occupancy.begin());
  }

 private:
  const choice::Population& population_;
};

}  // namespace

std::vector<double> mean_field_swing(const loop::FeedbackLoop& loop, const choice::Population& population,
                                     std::size_t steps) {
  const std::size_t m = loop.num_suburbs();
  std::vector<std::string> suburbs;
  for (std::size_t j = 0; j < m; ++j) suburbs.push_back(std::to_string(j));
  const loop::SignalLayout layout(suburbs, "city", {}, {});
  MeanFieldPlant plant(population);
  random::Rng unused = random::make_rng(0, 0);
  std::vector<double> lowest(m, std::numeric_limits<double>::infinity()), highest(m, -lowest[0]);
  loop.simulate(0, steps, plant, unused, layout, [&](std::size_t k, std::span<const double> row) {
    if (2 * k < steps) return;
    const std::span<const double> y = row.subspan(2 * m, m);
    for (std::size_t j = 0; j < m; ++j) {
      lowest[j] = std::min(lowest[j], y[j]);
      highest[j] = std::max(highest[j], y[j]);
    }
  });
  std::vector<double> swing(m);
  for (std::size_t j = 0; j < m; ++j) swing[j] = 0.5 * (highest[j] - lowest[j]);
  return swing;
}

}  // namespace ergopark::design
