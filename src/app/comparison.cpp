#include "app/comparison.hpp"

#include "app/output.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <utility>

namespace ergopark::app {
namespace {

std::optional<std::size_t> signal_index(const loop::SignalLayout& layout, const std::string& name) {
  const auto& names = layout.names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<std::size_t>(it - names.begin());
}

// Mean over the window of a signal's per-step mean across runs.
double window_mean(const PolicyOutcome& o, std::size_t signal, std::size_t from) {
  double sum = 0.0;
  for (std::size_t k = from; k < o.stats.steps(); ++k) sum += o.stats.mean(k, signal);
  return sum / static_cast<double>(o.stats.steps() - from);
}

// The figures a planner ranks policies by, over the window.
struct Ranking {
  std::vector<double> rms_error, swing;  // per suburb, vehicles
  double city_rms_error = 0.0;           // to the City's reference, if it has one
  double city = 0.0;                     // the City's occupancy
  double to_city = 0.0;                  // commuters who chose the City (parked there or not)
  double paid = 0.0;                     // incentive paid per step
  bool paid_measured = false;            // from the plant (SUMO) or from the means (abstract)
  double fee = 0.0;                      // the City's fee change
  double charged = 0.0;                  // fee charged per step (from the means)
  // What the ranking sorts by: the City's error when the scenario regulates it, else the suburbs' mean.
  double key(bool city_regulated) const {
    return city_regulated ? city_rms_error
                          : std::accumulate(rms_error.begin(), rms_error.end(), 0.0) / static_cast<double>(rms_error.size());
  }
};

// sqrt of the mean over the window of E[(y - r)^2] across runs = (mean - r)^2 + the population variance.
template <typename Reference>
double rms_error(const PolicyOutcome& o, std::size_t y, std::size_t from, Reference reference) {
  double squares = 0.0;
  for (std::size_t k = from; k < o.stats.steps(); ++k) {
    const double n = static_cast<double>(o.stats.count(k));
    const double bias = o.stats.mean(k, y) - reference(k);
    const double sd = o.stats.stddev(k, y);
    squares += bias * bias + (n > 1.0 ? sd * sd * (n - 1.0) / n : 0.0);
  }
  return std::sqrt(squares / static_cast<double>(o.stats.steps() - from));
}

Ranking rank(const scenario::Scenario& s, const PolicyOutcome& o, std::size_t from) {
  const loop::FeedbackLoop loop = s.feedback_loop();  // its references, events included, are every policy's
  Ranking r;
  const std::size_t m = s.suburbs.size();
  for (std::size_t j = 0; j < m; ++j) {
    const std::size_t y = *signal_index(o.layout, "occupancy." + s.suburbs[j].name);
    r.rms_error.push_back(rms_error(o, y, from, [&](std::size_t k) { return loop.references_at(k)[j]; }));
    r.swing.push_back(window_mean(o, *signal_index(o.layout, "swing." + s.suburbs[j].name), from));
  }
  const std::size_t city = *signal_index(o.layout, "occupancy." + s.city);
  if (s.city_control.reference)
    r.city_rms_error = rms_error(o, city, from, [&](std::size_t k) { return loop.city_reference_at(k); });
  r.city = window_mean(o, city, from);
  if (const auto fee = signal_index(o.layout, "fee." + s.city)) {
    r.fee = window_mean(o, *fee, from);
    for (std::size_t k = from; k < o.stats.steps(); ++k) r.charged += o.stats.mean(k, *fee) * o.stats.mean(k, city);
    r.charged /= static_cast<double>(o.stats.steps() - from);
  }
  for (const auto& c : o.layout.classes()) r.to_city += window_mean(o, *signal_index(o.layout, "choices." + c + "." + s.city), from);
  if (const auto paid = signal_index(o.layout, "metric.incentive_paid")) {
    r.paid = window_mean(o, *paid, from);
    r.paid_measured = true;
  } else {
    for (std::size_t j = 0; j < m; ++j)
      r.paid += window_mean(o, *signal_index(o.layout, "incentive." + s.suburbs[j].name), from) *
                window_mean(o, *signal_index(o.layout, "occupancy." + s.suburbs[j].name), from);
  }
  return r;
}

// "+12.3%" against a baseline far from zero (at least 1 and twice its spread across runs), else the
// plain difference: a change from 0.1 failed parkings helps no one as a percentage.
std::string change(double value, const SignalSummary& base) {
  if (std::abs(base.mean) >= 1.0 && std::abs(base.mean) >= 2.0 * base.std)
    return fmt::format("{:+.1f}%", 100.0 * (value - base.mean) / std::abs(base.mean));
  return fmt::format("{:+.4g}", value - base.mean);
}

// Whether the plant measures a metric: door-to-door times, walks, waits and bus crowding need persons,
// charging needs micro (read from the cars SUMO reports parking; meso reports none), the chargers'
// occupancy and queue need finite chargers (plant.chargers). A metric it does not measure is 0 in
// stats.csv; comparison.md leaves it out rather than show 0 as a measurement.
bool plant_measures(const scenario::Scenario& s, const std::string& metric) {
  if (!s.sumo) return true;
  static const char* const kPersons[] = {"door_to_door_city_min", "door_to_door_suburbs_min", "walk_min", "wait_min",
                                         "bus_ride_min", "bus_load_max", "bus_load_mean", "denied_boardings",
                                         "persons_not_arrived"};
  if (std::any_of(std::begin(kPersons), std::end(kPersons), [&metric](const char* m) { return metric == m; }))
    return s.sumo->persons;
  if (metric == "energy_charged_kwh") return s.sumo->model == sumo::TrafficModel::micro;
  if (metric == "charger_occupancy" || metric == "ev_queue") return !s.sumo->chargers.empty();
  return true;
}

// What the incentive costs the commuters (door to door) beside what it buys the City (its congestion):
// the trade-off a planner weighs first, where the plant measures it (SUMO).
void trade_off(fmt::memory_buffer& md, const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
               std::size_t from) {
  static constexpr std::pair<const char*, const char*> kColumns[] = {
      {"person_hours", "person-hours door to door"},
      {"door_to_door_city_min", "to the City by car, min"},
      {"door_to_door_suburbs_min", "park-and-ride, min"},
      {"cbd_vehicle_km", "CBD vehicle-km"},
      {"cbd_mean_speed_kmh", "CBD speed, km/h"},
      {"cbd_halting", "CBD halting"},
      {"denied_boardings", "denied boardings"},
      {"energy_charged_kwh", "charged, kWh"},
      {"charger_occupancy", "share of chargers in use"},
      {"ev_queue", "EVs waiting for a charger"}};
  if (!s.sumo) return;
  std::vector<std::pair<std::size_t, const char*>> columns;  // signal index, title
  for (const auto& [metric, title] : kColumns) {
    if (!plant_measures(s, metric)) continue;
    const auto index = signal_index(outcomes.front().layout, std::string("metric.") + metric);
    if (!index) return;
    columns.emplace_back(*index, title);
  }
  const auto out = std::back_inserter(md);
  fmt::format_to(out, "| policy |");
  for (const auto& [index, title] : columns) fmt::format_to(out, " {} |", title);
  fmt::format_to(out, "\n|---|");
  for (std::size_t i = 0; i < columns.size(); ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  for (const PolicyOutcome& o : outcomes) {
    fmt::format_to(out, "| {} |", o.name);
    for (const auto& [index, title] : columns) fmt::format_to(out, " {:.4g} |", window_mean(o, index, from));
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out, "\nThe trade-off, per step: person-hours door to door (in the car, then on foot, waiting and on "
                      "the bus; without persons a trip ends at the car park) against the CBD's congestion.{}\n\n",
                 s.sumo->persons ? " Door to door by where the commuters chose to park." : "");
}

}  // namespace

std::string comparison_csv(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes, std::size_t from_step) {
  fmt::memory_buffer csv;
  fmt::format_to(std::back_inserter(csv), "policy,metric,mean,std\n");
  for (const PolicyOutcome& o : outcomes) {
    for (const SignalSummary& e : summarise(o.layout, o.stats, from_step))
      fmt::format_to(std::back_inserter(csv), "{},{},{},{}\n", o.name, e.name, e.mean, e.std);
    const Ranking r = rank(s, o, from_step);
    for (std::size_t j = 0; j < s.suburbs.size(); ++j) {
      fmt::format_to(std::back_inserter(csv), "{},rms_error.{},{},\n", o.name, s.suburbs[j].name, r.rms_error[j]);
    }
    if (s.city_control.reference)
      fmt::format_to(std::back_inserter(csv), "{},rms_error.{},{},\n", o.name, s.city, r.city_rms_error);
    fmt::format_to(std::back_inserter(csv), "{},incentive_paid,{},\n", o.name, r.paid);
    if (o.layout.priced_city()) fmt::format_to(std::back_inserter(csv), "{},fee_charged,{},\n", o.name, r.charged);
    fmt::format_to(std::back_inserter(csv), "{},window.from_step,{},\n", o.name, from_step);
  }
  return fmt::to_string(csv);
}

std::string comparison_markdown(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                                std::size_t from_step) {
  const PolicyOutcome& base = outcomes.front();  // none
  const std::size_t steps = base.stats.steps();
  fmt::memory_buffer md;
  const auto out = std::back_inserter(md);
  fmt::format_to(out, "# {}: what each policy bought\n\n", s.name);
  fmt::format_to(out, "Steps {}..{} of {} runs on common random numbers", from_step, steps - 1, base.stats.count(0));
  if (!s.events.empty()) fmt::format_to(out, "; events at steps {}", fmt::join(s.events.steps, ", "));
  const bool city_regulated = s.city_control.reference.has_value();
  const bool priced = base.layout.priced_city();
  fmt::format_to(out, ".\n\n");
  trade_off(md, s, outcomes, from_step);
  fmt::format_to(out, "Ranked by the RMS error of {}.\n\n",
                 city_regulated ? fmt::format("the {0}'s occupancy to its reference (the target of the policies that regulate the {0})", s.city)
                                : std::string("the suburbs' occupancy to their references (their mean)"));

  std::vector<std::pair<const PolicyOutcome*, Ranking>> ranked;
  for (const PolicyOutcome& o : outcomes) ranked.emplace_back(&o, rank(s, o, from_step));
  std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
    return a.second.key(city_regulated) < b.second.key(city_regulated);
  });
  const Ranking none = rank(s, base, from_step);
  fmt::format_to(out, "| policy |");
  std::size_t columns = 2 * s.suburbs.size() + 4;
  if (city_regulated) fmt::format_to(out, " RMS error {} |", s.city), ++columns;
  for (const auto& sub : s.suburbs) fmt::format_to(out, " RMS error {} |", sub.name);
  for (const auto& sub : s.suburbs) fmt::format_to(out, " swing {} |", sub.name);
  fmt::format_to(out, " to the {0} | {0} parked | incentive paid{1} |", s.city, none.paid_measured ? "" : " (from the means)");
  if (priced) fmt::format_to(out, " {0} fee | fee charged (from the means) |", s.city), columns += 2;
  fmt::format_to(out, " {} per car kept out of the {} |\n|---|", priced ? "net cost" : "paid", s.city);
  for (std::size_t i = 0; i < columns; ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  for (const auto& [o, r] : ranked) {
    fmt::format_to(out, "| {} |", o->name);
    if (city_regulated) fmt::format_to(out, " {:.3g} |", r.city_rms_error);
    for (double e : r.rms_error) fmt::format_to(out, " {:.3g} |", e);
    for (double w : r.swing) fmt::format_to(out, " {:.3g} |", w);
    const double kept_out = none.to_city - r.to_city;
    fmt::format_to(out, " {:.4g} | {:.4g} | {:.4g} |", r.to_city, r.city, r.paid);
    if (priced) fmt::format_to(out, " {:.3g} | {:.4g} |", r.fee, r.charged);
    const double cost = (r.paid - r.charged) - (none.paid - none.charged);
    fmt::format_to(out, " {} |\n", kept_out >= 0.5 ? fmt::format("{:.3g}", cost / kept_out) : std::string("-"));
  }
  fmt::format_to(out, "\nRMS error: sqrt of the mean over steps and runs of (y - r)^2, vehicles; swing: mean "
                      "|y_j[k] - y_j[k-1]|; to the {0}: commuters who chose it, parked there or not; {1} per car kept out: "
                      "({2}) / (commuters to the {0} under none - those now){3}.\n\n",
                 s.city, priced ? "net cost" : "paid",
                 priced ? "incentive paid - fee charged, less the same under none" : "paid - paid under none",
                 priced ? "; negative: the policy earns more than it pays" : "");

  std::vector<std::vector<SignalSummary>> summaries;
  for (const PolicyOutcome& o : outcomes) summaries.push_back(summarise(o.layout, o.stats, from_step));
  std::vector<std::string> unmeasured;
  for (const SignalSummary& sum : summaries.front())
    if (sum.name.rfind("metric.", 0) == 0 && !plant_measures(s, sum.name.substr(7))) unmeasured.push_back(sum.name.substr(7));
  fmt::format_to(out, "Every signal: mean over the steps and runs (+- the standard deviation across runs); change "
                      "against none, in % only where none is far from zero.{}\n\n| signal |",
                 unmeasured.empty() ? "" : fmt::format(" Not measured by this plant, so left out (0 in stats.csv): {}.",
                                                       fmt::join(unmeasured, ", ")));
  for (const auto& o : outcomes) fmt::format_to(out, " {} |", o.name);
  for (std::size_t i = 1; i < outcomes.size(); ++i) fmt::format_to(out, " change ({}) |", outcomes[i].name);
  fmt::format_to(out, "\n|---|");
  for (std::size_t i = 0; i < 2 * outcomes.size() - 1; ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  for (std::size_t k = 0; k < summaries.front().size(); ++k) {
    const std::string& name = summaries.front()[k].name;
    if (name.rfind("choices.", 0) == 0) continue;  // the table shows outcomes; choices are in the CSV
    if (name.rfind("metric.", 0) == 0 && !plant_measures(s, name.substr(7))) continue;
    fmt::format_to(out, "| {} |", name);
    for (const auto& sum : summaries) fmt::format_to(out, " {:.4g} +- {:.3g} |", sum[k].mean, sum[k].std);
    for (std::size_t i = 1; i < summaries.size(); ++i) fmt::format_to(out, " {} |", change(summaries[i][k].mean, summaries.front()[k]));
    fmt::format_to(out, "\n");
  }
  return fmt::to_string(md);
}

}  // namespace ergopark::app
