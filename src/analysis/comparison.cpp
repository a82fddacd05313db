#include "analysis/comparison.hpp"

#include "loop/run_window.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

namespace ergopark::analysis {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// Whether the plant measures a metric: door-to-door times and walks need persons, waits, rides and bus
// crowding persons and a bus service on the network, charging chargingStations on it and micro (read
// from the cars SUMO reports parking; meso reports none), the chargers' occupancy and queue finite
// chargers (plant.chargers). A metric it does not measure is 0 in
// stats.csv; comparison.md leaves it out rather than show 0 as a measurement.
bool plant_measures(const scenario::Scenario& s, const std::string& metric) {
  if (!s.sumo) return true;
  const auto among = [&metric](std::initializer_list<const char*> names) {
    return std::any_of(names.begin(), names.end(), [&metric](const char* m) { return metric == m; });
  };
  // The buses' metrics need a bus service on the network; the persons' others only the persons.
  if (among({"wait_min", "bus_ride_min", "bus_load_max", "bus_load_mean", "denied_boardings"}))
    return s.sumo->persons && !s.sumo->network.bus_lines.empty();
  if (among({"door_to_door_city_min", "door_to_door_suburbs_min", "walk_min", "persons_not_arrived"}))
    return s.sumo->persons;
  // Energy is charged at chargingStations only: none on the network, nothing to measure.
  if (metric == "energy_charged_kwh")
    return s.sumo->model == sumo::TrafficModel::micro && !s.sumo->network.charging_stations.empty();
  if (metric == "charger_occupancy" || metric == "ev_queue") return !s.sumo->chargers.empty();
  return true;
}

// The first n values: paired differences run over the runs both policies have (select-best stops
// some policies early).
std::span<const double> first(const std::vector<double>& x, std::size_t n) { return std::span(x).first(n); }

// Every interval of every policy and metric, computed once for all three files.
struct Cell {
  stats::Interval own, vs_none, vs_top;
};

struct Table {
  std::vector<Observations> policies;    // in the outcomes' order (none first)
  std::vector<std::size_t> ranked;       // outcome indices, best first by the ranking metric's mean
  std::vector<std::vector<Cell>> cells;  // [outcome][metric]
  const std::vector<std::string>& metrics() const { return policies.front().metrics; }
  std::size_t metric(const std::string& name) const {
    const auto& m = metrics();
    return static_cast<std::size_t>(std::find(m.begin(), m.end(), name) - m.begin());
  }
  bool has(const std::string& name) const { return metric(name) < metrics().size(); }
  const Cell& at(std::size_t policy, const std::string& name) const { return cells[policy][metric(name)]; }
  std::size_t top() const { return ranked.front(); }
};

Table tabulate(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes, double confidence) {
  Table t;
  for (const PolicyOutcome& o : outcomes) t.policies.push_back(observations(s, o));
  const std::size_t key = t.metric(kRankingMetric);
  t.ranked.resize(outcomes.size());
  std::iota(t.ranked.begin(), t.ranked.end(), 0);
  const auto mean_of = [&](std::size_t p) { return stats::mean_std(t.policies[p].runs[key]).mean; };
  std::stable_sort(t.ranked.begin(), t.ranked.end(),
                   [&](std::size_t a, std::size_t b) { return mean_of(a) < mean_of(b); });
  for (std::size_t p = 0; p < outcomes.size(); ++p) {
    std::vector<Cell> row;
    for (std::size_t m = 0; m < t.metrics().size(); ++m) {
      const auto& x = t.policies[p].runs[m];
      const auto paired = [&](std::size_t q) {
        const auto& y = t.policies[q].runs[m];
        const std::size_t n = std::min(x.size(), y.size());
        return stats::paired_interval(first(x, n), first(y, n), confidence);
      };
      row.push_back(Cell{stats::mean_interval(x, confidence), paired(0), paired(t.top())});
    }
    t.cells.push_back(std::move(row));
  }
  return t;
}

std::string number(double x) { return fmt::format("{:.4g}", x); }

// "178.7 [171.2, 186.1]", or the mean alone where one run gives no interval.
std::string with_interval(const stats::Interval& i) {
  if (!i.has_interval) return number(i.mean);
  return fmt::format("{} [{}, {}]", number(i.mean), number(i.low), number(i.high));
}

// A difference with its interval, marked * where the interval excludes zero (more than noise).
std::string difference(const stats::Interval& d) {
  if (!d.has_interval) return fmt::format("{:+.4g}", d.mean);
  return fmt::format("{:+.4g} [{:+.4g}, {:+.4g}]{}", d.mean, d.low, d.high, d.excludes_zero() ? " *" : "");
}

std::string percent(double confidence) { return fmt::format("{:g} %", 100.0 * confidence); }

// The metrics comparison.md states runs needed for: the ranking metric and the headline outcomes.
std::vector<std::string> headline_metrics(const scenario::Scenario& s, const Table& t) {
  std::vector<std::string> names{kRankingMetric, "to_city", "incentive_paid"};
  if (s.sumo)
    for (const char* m : {"metric.cbd_vehicle_km", "metric.person_hours", "metric.cbd_halting"})
      if (t.has(m)) names.emplace_back(m);
  return names;
}

// What the incentive costs the commuters (door to door) beside what it buys the City (its congestion):
// the trade-off a planner weighs first, where the plant measures it (SUMO).
void trade_off(fmt::memory_buffer& md, const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
               const Table& t) {
  static constexpr std::pair<const char*, const char*> kColumns[] = {
      {"person_hours", "person-hours door to door"},      {"door_to_door_city_min", "to the City by car, min"},
      {"door_to_door_suburbs_min", "park-and-ride, min"}, {"cbd_vehicle_km", "CBD vehicle-km"},
      {"cbd_mean_speed_kmh", "CBD speed, km/h"},          {"cbd_halting", "CBD halting"},
      {"denied_boardings", "denied boardings"},           {"energy_charged_kwh", "charged, kWh"},
      {"charger_occupancy", "share of chargers in use"},  {"ev_queue", "EVs waiting for a charger"}};
  if (!s.sumo) return;
  std::vector<std::pair<std::string, const char*>> columns;  // metric, title
  for (const auto& [metric, title] : kColumns) {
    if (!plant_measures(s, metric)) continue;
    if (!t.has(std::string("metric.") + metric)) return;
    columns.emplace_back(std::string("metric.") + metric, title);
  }
  const auto out = std::back_inserter(md);
  fmt::format_to(out, "| policy |");
  for (const auto& [metric, title] : columns) fmt::format_to(out, " {} |", title);
  fmt::format_to(out, "\n|---|");
  for (std::size_t i = 0; i < columns.size(); ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  for (std::size_t p = 0; p < outcomes.size(); ++p) {
    fmt::format_to(out, "| {} |", outcomes[p].name);
    for (const auto& [metric, title] : columns) fmt::format_to(out, " {} |", with_interval(t.at(p, metric).own));
    fmt::format_to(out, "\n");
  }
  fmt::format_to(out,
                 "\nThe trade-off, per step: person-hours door to door (in the car, then on foot, waiting and on "
                 "the bus; without persons a trip ends at the car park) against the CBD's congestion.{}\n\n",
                 s.sumo->persons ? " Door to door by where the commuters chose to park." : "");
}

// Net cost per car kept out of the City against none: a ratio of mean differences (no interval).
std::optional<double> cost_per_car(const Table& t, std::size_t p, bool priced) {
  const double kept_out = -t.at(p, "to_city").vs_none.mean;
  if (kept_out < 0.5) return std::nullopt;
  double cost = t.at(p, "incentive_paid").vs_none.mean;
  if (priced) cost -= t.at(p, "fee_charged").vs_none.mean;
  return cost / kept_out;
}

void runs_needed_section(fmt::memory_buffer& md, const scenario::Scenario& s,
                         const std::vector<PolicyOutcome>& outcomes, const Table& t,
                         const ComparisonSettings& settings) {
  const auto out = std::back_inserter(md);
  const Precision& precision = settings.precision;
  const double confidence = settings.confidence;
  std::vector<std::string> names = settings.headline.empty() ? headline_metrics(s, t) : settings.headline;
  fmt::format_to(out, "## Runs needed\n\n");
  if (t.policies.front().runs.front().size() < 2) {
    fmt::format_to(out, "One run gives no spread to plan from: run at least 2 (better 5 or more).\n\n");
    return;
  }
  fmt::format_to(out,
                 "Runs for a {} interval of half-width {} ({}), from the spread of the runs made (approximate: the "
                 "spread is itself estimated); \"tell apart\": runs for the difference against none to exclude zero "
                 "if it stays as measured; -: not to be had (a relative half-width of a mean of 0).\n\n| metric | "
                 "policy | runs | mean: runs for ±{} | vs none: runs for ±{} | "
                 "vs none: runs to tell apart |\n|---|---|---:|---:|---:|---:|\n",
                 percent(confidence), precision.text(),
                 precision.relative ? "of the mean; against none, of none's mean" : "in the metric's unit",
                 precision.text(), precision.text());
  const auto count = [](std::optional<std::size_t> n) { return n ? fmt::format("{}", *n) : std::string("-"); };
  for (const std::string& name : names) {
    if (!t.has(name)) continue;
    for (std::size_t p = 0; p < outcomes.size(); ++p) {
      const Cell& c = t.at(p, name);
      const double none_mean = t.at(0, name).own.mean;
      const bool is_none = p == 0;
      fmt::format_to(out, "| {} | {} | {} | {} | {} | {} |\n", name, outcomes[p].name, c.own.n,
                     c.own.std == 0.0
                         ? std::string("2")
                         : count(stats::runs_needed(c.own.std, precision.half_width(c.own.mean), confidence)),
                     is_none ? std::string("")
                     : c.vs_none.std == 0.0
                         ? std::string("2")
                         : count(stats::runs_needed(c.vs_none.std, precision.half_width(none_mean), confidence)),
                     is_none || c.vs_none.std == 0.0
                         ? std::string("")
                         : count(stats::runs_needed(c.vs_none.std, std::abs(c.vs_none.mean), confidence)));
    }
  }
  fmt::format_to(out, "\n");
  if (settings.goal) {
    const PrecisionGoal& g = *settings.goal;
    fmt::format_to(out, "`--precision {}` on {}: {} after {} runs{}.\n\n", g.precision.text(),
                   fmt::join(g.metrics, ", "),
                   g.met ? "every named interval is that narrow" : "NOT every named interval is that narrow",
                   t.policies.front().runs.front().size(),
                   g.met ? "" : fmt::format(" (the most allowed, --max-runs {})", g.max_runs));
  }
}

void selection_section(fmt::memory_buffer& md, const std::vector<PolicyOutcome>& outcomes, const Selection& sel,
                       double confidence, bool days) {
  const auto out = std::back_inserter(md);
  const char* unit = days ? "SUMO days" : "steps";
  fmt::format_to(out, "## Best policy (Kim & Nelson's fully sequential procedure)\n\n");
  if (sel.truncated)
    fmt::format_to(out,
                   "**{}** has the best mean by {} among the policies left when --max-runs stopped the procedure: "
                   "**no guarantee** (it needs more runs; raise --max-runs or --delta).\n\n",
                   sel.selected, sel.metric);
  else
    fmt::format_to(out,
                   "**{}** is the best by {} ({} is better), or within {:.4g} of the best, with probability at "
                   "least {} (indifference zone delta = {:.4g}; common random numbers; {} first runs each).\n\n",
                   sel.selected, sel.metric, sel.smallest ? "smaller" : "larger", sel.delta, percent(confidence),
                   sel.delta, sel.first_runs);
  fmt::format_to(out, "| policy | runs made | runs the procedure took | dropped after run |\n|---|---:|---:|---:|\n");
  for (std::size_t p = 0; p < outcomes.size(); ++p) {
    const auto& e = sel.eliminated_at[p];
    fmt::format_to(out, "| {} | {} | {} | {} |\n", outcomes[p].name, outcomes[p].stats.runs(), sel.runs_used[p],
                   e ? fmt::format("{}", *e)
                   : outcomes[p].name == sel.selected
                       ? std::string("selected")
                       : fmt::format("not dropped (the procedure ended after run {})", sel.runs_used[p]));
  }
  const auto spent = [&](std::size_t runs) { return fmt::format("{} runs ({} {})", runs, runs * sel.steps, unit); };
  fmt::format_to(out,
                 "\nThe procedure took {}{} against {} for the fixed design with the same guarantee (every policy run "
                 "to the procedure's truncation point, from the first runs' spread): {:.0f} % saved.\n\n",
                 spent(sel.runs_spent),
                 sel.runs_made == sel.runs_spent
                     ? std::string("")
                     : fmt::format(" (made {}: runs come in whole batches here)", spent(sel.runs_made)),
                 spent(sel.fixed_design_runs),
                 sel.fixed_design_runs == 0
                     ? 0.0
                     : 100.0 * (1.0 - static_cast<double>(sel.runs_made) / static_cast<double>(sel.fixed_design_runs)));
}

nlohmann::json interval_json(const stats::Interval& i) {
  nlohmann::json j = {{"mean", i.mean}, {"n", i.n}};
  j["ci_low"] = i.has_interval ? nlohmann::json(i.low) : nlohmann::json();
  j["ci_high"] = i.has_interval ? nlohmann::json(i.high) : nlohmann::json();
  j["excludes_zero"] = i.excludes_zero();
  return j;
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();  // no interval yet

}  // namespace

double Precision::half_width(double mean) const { return relative ? value * std::abs(mean) : value; }
std::string Precision::text() const {
  return relative ? fmt::format("{:g} %", 100.0 * value) : fmt::format("{:g}", value);
}

const std::vector<double>* Observations::find(const std::string& metric) const {
  const auto it = std::find(metrics.begin(), metrics.end(), metric);
  return it == metrics.end() ? nullptr : &runs[static_cast<std::size_t>(it - metrics.begin())];
}

std::vector<std::string> run_columns(const scenario::Scenario& s, const loop::SignalLayout& layout) {
  return loop::RunWindow::columns(s.feedback_loop(), layout);
}

Observations observations(const scenario::Scenario& s, const PolicyOutcome& o) {
  const std::vector<std::string> columns = run_columns(s, o.layout);
  const std::size_t n = o.stats.runs();
  const auto column = [&](std::size_t c) {
    std::vector<double> x(n);
    for (std::size_t r = 0; r < n; ++r) x[r] = o.stats.run_means(r)[c];
    return x;
  };
  const auto index = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  Observations obs;
  const auto add = [&](std::string name, std::vector<double> x) {
    obs.metrics.push_back(std::move(name));
    obs.runs.push_back(std::move(x));
  };
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (!starts_with(columns[c], "square_error.")) add(columns[c], column(c));
  // RMS errors run by run: the root of each run's mean square error.
  std::vector<double> ranking(n, 0.0);
  std::vector<std::string> located = s.suburb_names();
  if (s.city_control.reference) located.push_back(s.city);
  for (const std::string& loc : located) {
    std::vector<double> x = column(index("square_error." + loc));
    for (double& v : x) v = std::sqrt(v);
    const bool counts = s.city_control.reference ? loc == s.city : loc != s.city;
    for (std::size_t r = 0; r < n && counts; ++r) ranking[r] += x[r];
    add("rms_error." + loc, std::move(x));
  }
  if (!s.city_control.reference)
    for (double& v : ranking) v /= static_cast<double>(s.suburbs.size());
  add(kRankingMetric, std::move(ranking));
  std::vector<double> to_city(n, 0.0), paid(n, 0.0);
  for (const auto& c : o.layout.classes()) {
    const std::vector<double> x = column(index("choices." + c + "." + s.city));
    for (std::size_t r = 0; r < n; ++r) to_city[r] += x[r];
  }
  add("to_city", std::move(to_city));
  if (const auto* measured = obs.find("metric.incentive_paid")) {
    paid = *measured;
  } else {
    for (const auto& sub : s.suburbs) {
      const std::vector<double> pi = column(index("incentive." + sub.name)), y = column(index("occupancy." + sub.name));
      for (std::size_t r = 0; r < n; ++r) paid[r] += pi[r] * y[r];
    }
  }
  add("incentive_paid", std::move(paid));
  if (o.layout.priced_city()) {
    const std::vector<double> fee = column(index("fee." + s.city)), y = column(index("occupancy." + s.city));
    std::vector<double> charged(n);
    for (std::size_t r = 0; r < n; ++r) charged[r] = fee[r] * y[r];
    add("fee_charged", std::move(charged));
  }
  return obs;
}

Selection select_best(const SelectionRequest& request, std::size_t policies, const Observe& observe) {
  stats::KimNelson kn(policies, request.first_runs, request.confidence, request.delta, request.smallest);
  std::vector<double> values(policies, 0.0);
  Selection sel;
  for (std::size_t r = 0; !kn.done(); ++r) {
    if (r == request.max_runs) {
      sel.truncated = true;
      break;
    }
    for (std::size_t p = 0; p < policies; ++p)
      values[p] = kn.in_contention(p) ? observe(p, std::max(r + 1, request.first_runs))[r] : 0.0;
    kn.add(values);
  }
  sel.metric = request.metric;
  sel.smallest = request.smallest;
  sel.delta = request.delta;
  sel.first_runs = request.first_runs;
  for (std::size_t p = 0; p < policies; ++p) {
    sel.eliminated_at.push_back(kn.eliminated_at(p));
    sel.runs_used.push_back(kn.eliminated_at(p).value_or(kn.observations()));
  }
  if (kn.done()) {
    sel.selected_index = kn.selected();
  } else {  // --max-runs cut it short: the best mean among those left, without the guarantee
    std::optional<double> best;
    for (std::size_t p = 0; p < policies; ++p) {
      if (!kn.in_contention(p)) continue;
      const double m = stats::mean_std(std::span(observe(p, kn.observations())).first(kn.observations())).mean;
      const double score = request.smallest ? m : -m;
      if (!best || score < *best) sel.selected_index = p, best = score;
    }
  }
  sel.runs_spent = kn.total_observations();
  sel.fixed_design_runs = stats::fixed_design_runs(kn);
  return sel;
}

PrecisionCheck check_precision(const std::vector<Observations>& policies, const std::vector<std::string>& metrics,
                               const Precision& precision, double confidence) {
  PrecisionCheck check;
  const Observations& none = policies.front();
  const std::size_t made = none.runs.front().size();
  check.runs_needed = made;
  const auto need = [&](double std, double half_width, double now_half_width) {
    if (now_half_width <= half_width && made >= 2) return;  // narrow enough already
    check.met = false;
    if (std == 0.0) return check.runs_needed = std::max<std::size_t>(check.runs_needed, 2), void();
    const auto n = stats::runs_needed(std, half_width, confidence);
    check.runs_needed = n ? std::max(check.runs_needed, *n) : std::numeric_limits<std::size_t>::max();
  };
  for (const std::string& name : metrics) {
    const std::vector<double>& base = *none.find(name);
    const double base_mean = stats::mean_std(base).mean;
    for (std::size_t p = 0; p < policies.size(); ++p) {
      const std::vector<double>& x = *policies[p].find(name);
      const stats::Interval own = stats::mean_interval(x, confidence);
      need(own.std, precision.half_width(own.mean), own.has_interval ? own.half_width() : kUnbounded);
      if (p == 0) continue;
      const stats::Interval d = stats::paired_interval(x, base, confidence);
      need(d.std, precision.half_width(base_mean), d.has_interval ? d.half_width() : kUnbounded);
    }
  }
  return check;
}

std::string comparison_csv(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                           const ComparisonSettings& settings) {
  const Table t = tabulate(s, outcomes, settings.confidence);
  fmt::memory_buffer csv;
  const auto out = std::back_inserter(csv);
  fmt::format_to(out,
                 "policy,metric,mean,std,n,ci_low,ci_high,vs_none_mean,vs_none_low,vs_none_high,vs_top_mean,"
                 "vs_top_low,vs_top_high,confidence\n");
  const auto bounds = [](const stats::Interval& i) {
    return i.has_interval ? fmt::format("{},{}", i.low, i.high) : std::string(",");
  };
  for (std::size_t p = 0; p < outcomes.size(); ++p) {
    for (std::size_t m = 0; m < t.metrics().size(); ++m) {
      const Cell& c = t.cells[p][m];
      fmt::format_to(out, "{},{},{},{},{},{},{},{},{},{},{}\n", outcomes[p].name, t.metrics()[m], c.own.mean, c.own.std,
                     c.own.n, bounds(c.own), c.vs_none.mean, bounds(c.vs_none), c.vs_top.mean, bounds(c.vs_top),
                     settings.confidence);
    }
    fmt::format_to(out, "{},window.from_step,{},,,,,,,,,,,\n", outcomes[p].name, settings.from_step);
  }
  return fmt::to_string(csv);
}

nlohmann::json comparison_json(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                               const ComparisonSettings& settings) {
  const Table t = tabulate(s, outcomes, settings.confidence);
  nlohmann::json policies = nlohmann::json::object(), ranking = nlohmann::json::array(), ties = nlohmann::json::array();
  for (std::size_t p = 0; p < outcomes.size(); ++p) {
    nlohmann::json metrics = nlohmann::json::object();
    for (std::size_t m = 0; m < t.metrics().size(); ++m) {
      const Cell& c = t.cells[p][m];
      nlohmann::json j = interval_json(c.own);
      j["std"] = c.own.std;
      j["vs_none"] = interval_json(c.vs_none);
      j["vs_top"] = interval_json(c.vs_top);
      metrics[t.metrics()[m]] = std::move(j);
    }
    policies[outcomes[p].name] = std::move(metrics);
  }
  for (std::size_t p : t.ranked) {
    ranking.push_back(outcomes[p].name);
    const stats::Interval& d = t.at(p, kRankingMetric).vs_top;
    if (p != t.top() && d.has_interval && !d.excludes_zero()) ties.push_back(outcomes[p].name);
  }
  nlohmann::json j = {{"scenario", s.name},
                      {"money_unit", s.money_unit()},
                      {"confidence", settings.confidence},
                      {"from_step", settings.from_step},
                      {"ranking_metric", kRankingMetric},
                      {"ranking", ranking},
                      {"tied_with_top", ties},
                      {"policies", policies}};
  if (settings.selection) {
    const Selection& sel = *settings.selection;
    nlohmann::json dropped = nlohmann::json::object();
    for (std::size_t p = 0; p < outcomes.size(); ++p)
      dropped[outcomes[p].name] = sel.eliminated_at[p] ? nlohmann::json(*sel.eliminated_at[p]) : nlohmann::json();
    j["selected"] = sel.selected;
    j["selection"] = {{"metric", sel.metric},
                      {"smallest_is_best", sel.smallest},
                      {"guaranteed", !sel.truncated},
                      {"delta", sel.delta},
                      {"first_runs", sel.first_runs},
                      {"dropped_at_run", dropped},
                      {"runs_spent", sel.runs_spent},
                      {"runs_made", sel.runs_made},
                      {"fixed_design_runs", sel.fixed_design_runs},
                      {"steps_per_run", sel.steps}};
  }
  if (settings.goal)
    j["precision"] = {{"value", settings.goal->precision.value},
                      {"relative", settings.goal->precision.relative},
                      {"metrics", settings.goal->metrics},
                      {"max_runs", settings.goal->max_runs},
                      {"met", settings.goal->met}};
  return j;
}

std::string comparison_markdown(const scenario::Scenario& s, const std::vector<PolicyOutcome>& outcomes,
                                const ComparisonSettings& settings) {
  const Table t = tabulate(s, outcomes, settings.confidence);
  const std::size_t steps = outcomes.front().stats.steps();
  const std::size_t runs = outcomes.front().stats.runs();
  const std::string conf = percent(settings.confidence);
  fmt::memory_buffer md;
  const auto out = std::back_inserter(md);
  fmt::format_to(out, "# {}: what each policy bought\n\n", s.name);
  fmt::format_to(out, "Steps {}..{} of {} runs on common random numbers", settings.from_step, steps - 1, runs);
  if (!s.events.empty()) fmt::format_to(out, "; events at steps {}", fmt::join(s.events.steps, ", "));
  if (s.sumo && s.sumo->meso_days > 0)
    fmt::format_to(out, "; days 0..{} ran in meso (to settle), days {}..{} in micro{}", s.sumo->meso_days - 1,
                   s.sumo->meso_days, steps - 1,
                   settings.from_step < s.sumo->meso_days ? " (**the window reaches into the meso days**)" : "");
  fmt::format_to(out, ". ");
  if (runs < 2)
    fmt::format_to(out,
                   "**One run: no interval can be given**, and no difference below can be told from noise; run "
                   "`--runs 5` or more (see Runs needed).\n\n");
  else
    fmt::format_to(out,
                   "Every value is the mean over runs of each run's window mean, with its {} confidence interval "
                   "[low, high] (Student's t on the {} runs); differences are paired run by run (run r of every "
                   "policy shares its seed), and * marks a difference whose interval excludes zero: more than "
                   "noise.\n\n",
                   conf, runs);
  const bool city_regulated = s.city_control.reference.has_value();
  const bool priced = outcomes.front().layout.priced_city();
  trade_off(md, s, outcomes, t);
  fmt::format_to(
      out, "Ranked by the RMS error of {}.\n\n",
      city_regulated
          ? fmt::format("the {0}'s occupancy to its reference (the target of the policies that regulate the {0})",
                        s.city)
          : std::string("the suburbs' occupancy to their references (their mean)"));

  fmt::format_to(out, "| policy | RMS error | vs top |");
  std::size_t columns = s.suburbs.size() + 6;
  if (city_regulated) fmt::format_to(out, " RMS error {} |", s.city), ++columns;
  for (const auto& sub : s.suburbs) fmt::format_to(out, " RMS error {} |", sub.name);
  fmt::format_to(out, " to the {0} | {0} parked | incentive paid, {1}{2} |", s.city, s.money_unit(),
                 t.has("metric.incentive_paid") ? "" : " (from the means)");
  if (priced) fmt::format_to(out, " fee charged, {} (from the means) |", s.money_unit()), ++columns;
  fmt::format_to(out, " {} per car kept out of the {}, {} |\n|---|", priced ? "net cost" : "paid", s.city, s.money_unit());
  for (std::size_t i = 0; i < columns; ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  std::vector<std::string> tied;
  for (std::size_t p : t.ranked) {
    const stats::Interval& vs_top = t.at(p, kRankingMetric).vs_top;
    const bool tie = p != t.top() && vs_top.has_interval && !vs_top.excludes_zero();
    if (tie) tied.push_back(outcomes[p].name);
    fmt::format_to(out, "| {} | {} | {} |", outcomes[p].name, with_interval(t.at(p, kRankingMetric).own),
                   p == t.top() ? std::string("top") : difference(vs_top) + (tie ? " (tie)" : ""));
    if (city_regulated) fmt::format_to(out, " {} |", with_interval(t.at(p, "rms_error." + s.city).own));
    for (const auto& sub : s.suburbs) fmt::format_to(out, " {} |", with_interval(t.at(p, "rms_error." + sub.name).own));
    fmt::format_to(out, " {} | {} | {} |", with_interval(t.at(p, "to_city").own),
                   with_interval(t.at(p, "occupancy." + s.city).own), with_interval(t.at(p, "incentive_paid").own));
    if (priced) fmt::format_to(out, " {} |", with_interval(t.at(p, "fee_charged").own));
    const auto cost = cost_per_car(t, p, priced);
    fmt::format_to(out, " {} |\n", cost ? number(*cost) : std::string("-"));
  }
  fmt::format_to(out,
                 "\nRMS error: per run, the root of the mean over the window's steps of (y - r)^2, vehicles; vs "
                 "top: the paired difference from the top-ranked policy; to the {0}: commuters who chose it, parked "
                 "there or not; {1} per car kept out: ({2}) / (commuters to the {0} under none - those now), a "
                 "ratio of mean differences (no interval){3}.\n\n",
                 s.city, priced ? "net cost" : "paid",
                 priced ? "incentive paid - fee charged, less the same under none" : "paid - paid under none",
                 priced ? "; negative: the policy earns more than it pays" : "");
  if (runs >= 2) {
    if (tied.empty())
      fmt::format_to(out, "**{}** ranks first, and its lead over every other policy is more than noise ({}).\n\n",
                     outcomes[t.top()].name, conf);
    else
      fmt::format_to(out,
                     "**Statistical tie**: {} cannot be told apart from {} on the ranking metric at {} (the paired "
                     "interval of the difference includes zero); more runs, or `compare --select-best`, settle it.\n\n",
                     fmt::join(tied, ", "), outcomes[t.top()].name, conf);
  }
  if (runs >= 2 && outcomes.size() > 2) {
    // The headline outcomes against the top-ranked policy, paired: is its lead on them more than noise?
    fmt::format_to(out,
                   "Against **{}** (the top-ranked), paired run by run [{} interval], * where the interval "
                   "excludes zero:\n\n| metric |",
                   outcomes[t.top()].name, conf);
    for (std::size_t p : t.ranked)
      if (p != t.top()) fmt::format_to(out, " {} |", outcomes[p].name);
    fmt::format_to(out, "\n|---|");
    for (std::size_t i = 1; i < outcomes.size(); ++i) fmt::format_to(out, "---:|");
    fmt::format_to(out, "\n");
    for (const std::string& name : settings.headline.empty() ? headline_metrics(s, t) : settings.headline) {
      if (!t.has(name)) continue;
      fmt::format_to(out, "| {} |", name);
      for (std::size_t p : t.ranked)
        if (p != t.top()) fmt::format_to(out, " {} |", difference(t.at(p, name).vs_top));
      fmt::format_to(out, "\n");
    }
    fmt::format_to(out, "\n");
  }
  if (settings.selection)
    selection_section(md, outcomes, *settings.selection, settings.confidence,
                      s.sumo && s.sumo->time_scale == sumo::TimeScale::day_to_day);
  runs_needed_section(md, s, outcomes, t, settings);

  std::vector<std::string> unmeasured;
  for (const std::string& name : t.metrics())
    if (starts_with(name, "metric.") && !plant_measures(s, name.substr(7))) unmeasured.push_back(name.substr(7));
  fmt::format_to(out,
                 "## Every signal\n\nMean over runs of each run's window mean{}; change against none, paired run by "
                 "run{}.{}\n\n| signal |",
                 runs >= 2 ? fmt::format(" [{} interval]", conf) : std::string(""),
                 runs >= 2 ? fmt::format(" [{} interval], * where it excludes zero", conf) : std::string(""),
                 unmeasured.empty() ? ""
                                    : fmt::format(" Not measured by this plant, so left out (0 in stats.csv): {}.",
                                                  fmt::join(unmeasured, ", ")));
  for (const auto& o : outcomes) fmt::format_to(out, " {} |", o.name);
  for (std::size_t i = 1; i < outcomes.size(); ++i) fmt::format_to(out, " change ({}) |", outcomes[i].name);
  fmt::format_to(out, "\n|---|");
  for (std::size_t i = 0; i < 2 * outcomes.size() - 1; ++i) fmt::format_to(out, "---:|");
  fmt::format_to(out, "\n");
  for (const std::string& name : t.metrics()) {
    if (starts_with(name, "choices.")) continue;  // the table shows outcomes; choices are in the CSV
    if (starts_with(name, "metric.") && !plant_measures(s, name.substr(7))) continue;
    fmt::format_to(out, "| {} |", name);
    for (std::size_t p = 0; p < outcomes.size(); ++p) fmt::format_to(out, " {} |", with_interval(t.at(p, name).own));
    for (std::size_t p = 1; p < outcomes.size(); ++p) fmt::format_to(out, " {} |", difference(t.at(p, name).vs_none));
    fmt::format_to(out, "\n");
  }
  return fmt::to_string(md);
}

}  // namespace ergopark::analysis
