#include "analysis/gate.hpp"

#include "scenario/input_error.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <system_error>
#include <tuple>

namespace ergopark::analysis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using scenario::InputError;
using scenario::Problem;

constexpr std::string_view kHeader = "policy,run,signal,value";
constexpr std::string_view kSquareError = "square_error.";
constexpr std::string_view kRmsError = "rms_error.";

[[noreturn]] void refuse_line(const std::string& file, int line, int column, const std::string& message) {
  throw InputError({Problem{file, line, column, "", message}});
}

// A whole field as a number: from_chars takes "nan" and "inf" (a diverged run), never "+1" or " 1".
template <class T>
bool parse_number(std::string_view field, T& value) {
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return !field.empty() && error == std::errc() && end == field.data() + field.size();
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// Signals that are not tested by default: choices are counts behind the occupancies, errors repeat
// them (reference - occupancy), and square errors are tested as their roots.
bool tested_by_default(std::string_view signal) {
  return !starts_with(signal, "choices.") && !starts_with(signal, "error.") && !starts_with(signal, kSquareError);
}

// (fmt::join's formatter trips GCC 12's -Wstringop-overflow inside fmt 9.)
std::string joined(std::span<const std::string> names, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i > 0 ? std::string(separator) : "") + names[i];
  return out;
}

std::string listed(const std::vector<std::string>& names, std::size_t most = 5) {
  if (names.size() <= most) return joined(names, ", ");
  return fmt::format("{} and {} more", joined(std::span(names).first(most), ", "), names.size() - most);
}

// A metric's values per run: a signal's, or for rms_error.<location> the root of square_error.<location>.
const std::vector<double>* signal_of(const PolicyRuns& p, std::string_view metric) {
  if (starts_with(metric, kRmsError))
    return p.find(std::string(kSquareError) + std::string(metric.substr(kRmsError.size())));
  return p.find(metric);
}

std::vector<double> values_of(const PolicyRuns& p, std::string_view metric) {
  std::vector<double> v = *signal_of(p, metric);
  if (starts_with(metric, kRmsError))
    for (double& x : v) x = std::sqrt(std::max(0.0, x));
  return v;
}

std::string percent(double fraction) { return fmt::format("{:g}%", fraction * 100.0); }

std::string number(double v) { return fmt::format("{:.5g}", v); }

std::string difference_text(const stats::Interval& d) {
  if (!d.has_interval) return fmt::format("{:+.4g}", d.mean);
  return fmt::format("{:+.4g} [{:.4g}, {:.4g}]", d.mean, d.low, d.high);
}

std::string qualified(const MetricResult& m) { return m.policy + "/" + m.metric; }

}  // namespace

const std::vector<double>* PolicyRuns::find(std::string_view signal) const {
  for (std::size_t s = 0; s < signals.size(); ++s)
    if (signals[s] == signal) return &values[s];
  return nullptr;
}

const PolicyRuns* RunTable::find(std::string_view policy) const {
  for (const PolicyRuns& p : policies)
    if (p.name == policy) return &p;
  return nullptr;
}

RunTable parse_run_table(std::string_view text, const std::string& file) {
  // Per policy and signal, the value of each run and the line it came from (for a repeat's message).
  struct Signal {
    std::string name;
    std::map<std::uint64_t, std::pair<double, int>> runs;
  };
  struct Policy {
    std::string name;
    std::vector<Signal> signals;
    std::map<std::string, std::size_t, std::less<>> index;
  };
  std::vector<Policy> policies;
  if (text.empty()) refuse_line(file, 1, 1, fmt::format("expected the header {}, found an empty file", kHeader));
  int line = 0;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string_view row = text.substr(at, end - at);
    at = end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (line == 1) {
      if (row != kHeader)
        refuse_line(file, 1, 1, fmt::format("expected the header {}, found '{}'", kHeader, row.substr(0, 80)));
      continue;
    }
    if (row.empty()) {
      if (at >= text.size()) break;  // the last line's newline
      refuse_line(file, line, 1, "expected policy,run,signal,value, found an empty line");
    }
    std::vector<std::string_view> fields;
    std::vector<int> columns;
    for (std::size_t from = 0;;) {
      const std::size_t comma = row.find(',', from);
      fields.push_back(row.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from));
      columns.push_back(static_cast<int>(from) + 1);
      if (comma == std::string_view::npos) break;
      from = comma + 1;
    }
    if (fields.size() != 4)
      refuse_line(file, line, 1, fmt::format("expected 4 fields policy,run,signal,value, found {} in '{}'",
                                             fields.size(), row.substr(0, 80)));
    if (fields[0].empty()) refuse_line(file, line, columns[0], "expected a policy name, found nothing");
    std::uint64_t run = 0;
    if (!parse_number(fields[1], run))
      refuse_line(file, line, columns[1], fmt::format("expected a run index (a whole number), found '{}'", fields[1]));
    if (fields[2].empty()) refuse_line(file, line, columns[2], "expected a signal name, found nothing");
    double value = 0.0;
    if (!parse_number(fields[3], value))
      refuse_line(file, line, columns[3], fmt::format("expected a number, found '{}'", fields[3]));

    auto policy = std::find_if(policies.begin(), policies.end(), [&](const Policy& p) { return p.name == fields[0]; });
    if (policy == policies.end()) policy = policies.insert(policies.end(), Policy{std::string(fields[0]), {}, {}});
    auto found = policy->index.find(fields[2]);
    if (found == policy->index.end()) {
      found = policy->index.emplace(std::string(fields[2]), policy->signals.size()).first;
      policy->signals.push_back(Signal{std::string(fields[2]), {}});
    }
    const auto [entry, fresh] = policy->signals[found->second].runs.emplace(run, std::pair(value, line));
    if (!fresh)
      refuse_line(file, line, columns[0], fmt::format("expected one value per policy, run and signal, found {} of "
                                                      "run {} of policy {} again (first at line {})",
                                                      fields[2], run, fields[0], entry->second.second));
  }
  if (policies.empty())
    refuse_line(file, 0, 0, "expected one line per policy, run and signal after the header, found no runs");

  RunTable table;
  table.source = file;
  for (const Policy& p : policies) {
    PolicyRuns out{p.name, {}, {}, {}};
    std::set<std::uint64_t> runs;
    for (const Signal& s : p.signals)
      for (const auto& [run, value] : s.runs) runs.insert(run);
    out.runs.assign(runs.begin(), runs.end());
    for (const Signal& s : p.signals) {
      for (const std::uint64_t run : out.runs)
        if (!s.runs.contains(run))
          refuse_line(file, 0, 0, fmt::format("expected every run of policy {} to have every signal, found run {} "
                                              "without {}", p.name, run, s.name));
      out.signals.push_back(s.name);
      std::vector<double>& v = out.values.emplace_back();
      for (const auto& [run, value] : s.runs) v.push_back(value.first);
    }
    table.policies.push_back(std::move(out));
  }
  return table;
}

RunTable read_run_table(const fs::path& path) {
  const bool directory = fs::is_directory(path);
  const fs::path csv = directory ? path / "runs.csv" : path;
  const fs::path dir = directory ? path : path.parent_path();
  if (!fs::is_regular_file(csv))
    throw InputError({Problem{path.string(), 0, 0, "",
                              directory
                                  ? "expected a result of `ergopark ensemble` or `compare`, found no runs.csv in it"
                                  : "expected a result directory (or its runs.csv), found nothing there"}});
  RunTable table = parse_run_table(scenario::read_input_file(csv.string(), "cannot read it"), csv.string());
  table.source = directory ? path.string() : csv.string();

  // summary.json of an ensemble, or one per policy of a compare: the seed, and the runs as a check that
  // runs.csv belongs with them (not left from an earlier result).
  std::vector<std::optional<std::uint64_t>> seeds;
  std::vector<std::string> scenarios;
  const auto read_summary = [&](const fs::path& file, const PolicyRuns* policy) {
    const std::string text = scenario::read_input_file(file.string(), "expected a summary.json of ergopark (a JSON object)");
    const json j = json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw InputError({Problem{file.string(), 0, 0, "", "expected a summary.json of ergopark (a JSON object)"}});
    if (!j.contains("seed") || !j["seed"].is_number_unsigned())
      throw InputError({Problem{file.string(), 0, 0, "seed", "expected the seed (a whole number)"}});
    seeds.push_back(j["seed"].get<std::uint64_t>());
    if (j.contains("scenario") && j["scenario"].is_object() && j["scenario"].contains("name") &&
        j["scenario"]["name"].is_string())
      scenarios.push_back(j["scenario"]["name"].get<std::string>());
    if (!policy && j.contains("policy") && j["policy"].is_string()) policy = table.find(j["policy"].get<std::string>());
    if (policy && j.contains("runs") && j["runs"].is_number_unsigned() &&
        j["runs"].get<std::uint64_t>() != policy->runs.size())
      throw InputError({Problem{file.string(), 0, 0, "runs",
                                fmt::format("expected {} runs, as runs.csv has of policy {}, found {} (is runs.csv "
                                            "left from another result?)",
                                            policy->runs.size(), policy->name, j["runs"].get<std::uint64_t>())}});
  };
  if (fs::is_regular_file(dir / "summary.json")) {
    read_summary(dir / "summary.json", nullptr);
  } else {
    for (const PolicyRuns& p : table.policies) {
      if (fs::is_regular_file(dir / p.name / "summary.json"))
        read_summary(dir / p.name / "summary.json", &p);
      else
        seeds.push_back(std::nullopt);
    }
  }
  if (!seeds.empty() && std::all_of(seeds.begin(), seeds.end(), [&](const auto& s) { return s && s == seeds[0]; }))
    table.seed = seeds[0];
  if (!scenarios.empty()) table.scenario = scenarios[0];
  return table;
}

void set_tolerances(GateSettings& settings, const std::vector<std::string>& texts) {
  bool default_given = false;
  for (const std::string& text : texts) {
    const auto refuse = [&](const std::string& what) {
      throw InputError({Problem{"command line", 0, 0, "--tolerance", what}});
    };
    // "P%" or "V", finite and at least 0.
    const auto amount = [&](std::string_view v, bool percent_only) {
      Tolerance t;
      t.relative = !v.empty() && v.back() == '%';
      if (t.relative) v.remove_suffix(1);
      double x = 0.0;
      if (!parse_number(v, x) || !std::isfinite(x) || x < 0.0 || (percent_only && !t.relative))
        refuse(fmt::format("expected P% (relative) or NAME=ABS (absolute, for metric NAME), e.g. 5% or "
                           "metric.cbd_vehicle_km=2.5, with a finite number >= 0, found '{}'",
                           text));
      t.value = t.relative ? x / 100.0 : x;
      return t;
    };
    const std::size_t eq = text.rfind('=');
    if (eq == std::string::npos) {
      if (default_given) refuse(fmt::format("expected one default tolerance P%, found a second, '{}'", text));
      settings.tolerance = amount(text, true);
      default_given = true;
      continue;
    }
    const std::string name = text.substr(0, eq);
    if (name.empty()) refuse(fmt::format("expected a metric's name before '=', found '{}'", text));
    if (settings.tolerances.contains(name))
      refuse(fmt::format("expected one tolerance per metric, found {} again", name));
    settings.tolerances[name] = amount(std::string_view(text).substr(eq + 1), false);
  }
}

const char* name(MetricVerdict verdict) {
  switch (verdict) {
    case MetricVerdict::equivalent: return "equivalent";
    case MetricVerdict::changed: return "changed";
    case MetricVerdict::undecided: return "undecided";
  }
  return "?";
}

GateReport gate(const RunTable& base, const RunTable& next, const GateSettings& settings) {
  if (!(settings.confidence > 0.0 && settings.confidence < 1.0))
    throw std::invalid_argument("gate: confidence must be in (0, 1)");
  GateReport report;
  report.base_source = base.source;
  report.new_source = next.source;
  report.confidence = settings.confidence;
  report.default_tolerance = settings.tolerance;
  std::vector<std::string>& problems = report.problems;
  report.base_seed = base.seed;
  report.new_seed = next.seed;
  report.base_scenario = base.scenario;
  report.new_scenario = next.scenario;
  // Problems say BASE and NEW; the sources are the report's.
  const std::string base_side = "BASE", new_side = "NEW";

  struct Planned {
    const PolicyRuns* base;
    const PolicyRuns* next;
    std::string metric;
  };
  std::vector<Planned> planned;
  std::set<const PolicyRuns*> used;
  const auto plan = [&](const PolicyRuns* b, const PolicyRuns* n, const std::string& metric) {
    for (const Planned& p : planned)
      if (p.base == b && p.metric == metric) return;
    planned.push_back({b, n, metric});
    used.insert(b);
  };

  if (settings.metrics.empty()) {
    // Every metric: the results must hold the same policies and signals.
    for (const PolicyRuns& b : base.policies)
      if (!next.find(b.name)) problems.push_back(fmt::format("policy {} is in {} only", b.name, base_side));
    for (const PolicyRuns& n : next.policies)
      if (!base.find(n.name)) problems.push_back(fmt::format("policy {} is in {} only", n.name, new_side));
    for (const PolicyRuns& b : base.policies) {
      const PolicyRuns* n = next.find(b.name);
      if (!n) continue;
      std::vector<std::string> only_base, only_new;
      for (const auto& s : b.signals)
        if (!n->find(s)) only_base.push_back(s);
      for (const auto& s : n->signals)
        if (!b.find(s)) only_new.push_back(s);
      if (!only_base.empty() || !only_new.empty())
        problems.push_back(fmt::format("policy {} has other signals (another scenario?): {}{}{}", b.name,
                                       only_base.empty() ? "" : "in " + base_side + " only " + listed(only_base),
                                       only_base.empty() || only_new.empty() ? "" : "; ",
                                       only_new.empty() ? "" : "in " + new_side + " only " + listed(only_new)));
      for (const auto& s : b.signals)
        if (tested_by_default(s) && n->find(s)) plan(&b, n, s);
      for (const auto& s : b.signals)
        if (starts_with(s, kSquareError) && n->find(s))
          plan(&b, n, std::string(kRmsError) + s.substr(kSquareError.size()));
    }
  } else {
    for (const std::string& entry : settings.metrics) {
      const std::size_t slash = entry.find('/');
      const std::string metric = slash == std::string::npos ? entry : entry.substr(slash + 1);
      std::vector<const PolicyRuns*> candidates;
      if (slash != std::string::npos) {
        const std::string policy = entry.substr(0, slash);
        const PolicyRuns* b = base.find(policy);
        const PolicyRuns* n = next.find(policy);
        if (!b) problems.push_back(fmt::format("--metrics {}: policy {} is not in {}", entry, policy, base_side));
        if (!n) problems.push_back(fmt::format("--metrics {}: policy {} is not in {}", entry, policy, new_side));
        if (!b || !n) continue;
        candidates.push_back(b);
      } else {
        for (const PolicyRuns& b : base.policies)
          if (next.find(b.name)) candidates.push_back(&b);
        if (candidates.empty())
          problems.push_back(fmt::format("--metrics {}: {} and {} have no policy in common", entry, base_side,
                                         new_side));
      }
      bool any = false;
      for (const PolicyRuns* b : candidates) {
        const PolicyRuns* n = next.find(b->name);
        const bool in_base = signal_of(*b, metric), in_new = signal_of(*n, metric);
        if (in_base && in_new) {
          plan(b, n, metric);
          any = true;
        } else if (in_base || in_new || slash != std::string::npos) {
          problems.push_back(fmt::format("--metrics {}: metric {} of policy {} is missing in {}", entry, metric,
                                         b->name, in_base ? new_side : in_new ? base_side : "neither result"));
          any = true;
        }
      }
      if (!any && !candidates.empty())
        problems.push_back(fmt::format("--metrics {}: no policy of {} or {} has a metric {}", entry, base_side,
                                       new_side, metric));
    }
  }
  for (const PolicyRuns* b : used) {
    const PolicyRuns* n = next.find(b->name);
    for (const auto& [p, which] : {std::pair{b, &base_side}, std::pair{n, &new_side}})
      if (p->runs.size() < 2)
        problems.push_back(fmt::format("policy {} has {} run in {}: an interval needs at least 2", p->name,
                                       p->runs.size(), *which));
  }
  for (const auto& entry : settings.tolerances) {
    const std::string& key = entry.first;  // not a structured binding: clang 14 cannot capture those
    const bool matches = std::any_of(planned.begin(), planned.end(), [&](const Planned& p) {
      return key == p.metric || key == p.base->name + "/" + p.metric;
    });
    if (!matches) problems.push_back(fmt::format("--tolerance {}: no metric tested is called so", key));
  }
  if (planned.empty() && problems.empty()) problems.push_back("no metric to test");

  // Each metric's interval and tests.
  const double alpha = 1.0 - settings.confidence;
  if (problems.empty()) {
    for (const Planned& p : planned) {
      MetricResult m;
      m.policy = p.base->name;
      m.metric = p.metric;
      const std::vector<double> b = values_of(*p.base, p.metric), n = values_of(*p.next, p.metric);
      bool finite = true;
      for (const auto& [values, runs, which] :
           {std::tuple{&b, &p.base->runs, &base_side}, std::tuple{&n, &p.next->runs, &new_side}})
        for (std::size_t i = 0; i < values->size() && finite; ++i)
          if (!std::isfinite((*values)[i])) {
            problems.push_back(fmt::format("{}: run {} of {} is not a finite number ({}): a diverged run?",
                                           qualified(m), (*runs)[i], *which, (*values)[i]));
            finite = false;
          }
      if (!finite) continue;
      m.base_runs = b.size();
      m.new_runs = n.size();
      const stats::MeanStd mb = stats::mean_std(b), mn = stats::mean_std(n);
      m.base_mean = mb.mean;
      m.base_std = mb.std;
      m.new_mean = mn.mean;
      // Common random numbers only when run r of both drew from the same (seed, r).
      m.paired = base.seed && next.seed && *base.seed == *next.seed && p.base->runs == p.next->runs;
      m.difference = m.paired ? stats::paired_interval(n, b, settings.confidence)
                              : stats::welch_interval(n, b, settings.confidence);
      if (m.paired)
        m.identical = std::equal(b.begin(), b.end(), n.begin());
      else
        m.identical = std::all_of(b.begin(), b.end(), [&](double v) { return v == b[0]; }) &&
                      std::all_of(n.begin(), n.end(), [&](double v) { return v == b[0]; });
      const auto given = settings.tolerances.find(m.policy + "/" + m.metric);
      const auto plain = settings.tolerances.find(m.metric);
      const Tolerance t = given != settings.tolerances.end()   ? given->second
                          : plain != settings.tolerances.end() ? plain->second
                                                               : settings.tolerance;
      if (t.relative) {
        const bool by_mean = std::abs(m.base_mean) >= m.base_std;
        m.tolerance = t.value * (by_mean ? std::abs(m.base_mean) : m.base_std);
        m.tolerance_rule = fmt::format("{} of {}", percent(t.value), by_mean ? "|base mean|" : "base std");
      } else {
        m.tolerance = t.value;
        m.tolerance_rule = "absolute";
      }
      m.tost_p = m.identical ? 0.0 : stats::tost_p_value(m.difference, m.tolerance);
      m.beyond_p = m.identical ? 1.0 : stats::beyond_tolerance_p_value(m.difference, m.tolerance);
      report.metrics.push_back(std::move(m));
    }
  }
  if (!problems.empty()) {
    report.metrics.clear();
    report.verdict = "incomparable";
    report.verdict_line = fmt::format("verdict: cannot compare: {}", joined(problems, "; "));
    report.exit_code = 2;
    return report;
  }

  // Holm over every metric, once for the false alarms (beyond) and once for the equivalence claims (TOST).
  std::vector<double> tost, beyond;
  for (const MetricResult& m : report.metrics) {
    tost.push_back(m.tost_p);
    beyond.push_back(m.beyond_p);
  }
  const std::vector<bool> equivalent = stats::holm_reject(tost, alpha), changed = stats::holm_reject(beyond, alpha);
  std::size_t not_equivalent = 0, not_changed = 0;
  for (std::size_t i = 0; i < report.metrics.size(); ++i) {
    MetricResult& m = report.metrics[i];
    m.verdict = changed[i]      ? MetricVerdict::changed
                : equivalent[i] ? MetricVerdict::equivalent
                                : MetricVerdict::undecided;
    not_equivalent += m.verdict != MetricVerdict::equivalent;
    not_changed += m.verdict != MetricVerdict::changed;
  }
  // Runs to decide an undecided metric at its observed difference and spread: the interval that decides
  // must clear the tolerance by the observed margin, at Holm's strictest level among those left (alpha / k,
  // one-sided: a two-sided confidence of 1 - 2 alpha / k). Per result: Welch's std is that of one NEW run
  // minus one BASE run, so at n runs each its se is std / sqrt(n), as the paired one is.
  std::vector<std::string> undecided, unknown;
  std::size_t more = 0;
  std::string most;  // the metric that needs them
  for (MetricResult& m : report.metrics) {
    if (m.verdict != MetricVerdict::undecided) continue;
    undecided.push_back(qualified(m));
    const double d = std::abs(m.difference.mean);
    const bool within = d <= m.tolerance;
    const double k = static_cast<double>(within ? not_equivalent : not_changed);
    const double confidence = 1.0 - 2.0 * alpha / k;
    if (confidence > 0.0) m.runs_needed = stats::runs_needed(m.difference.std, std::abs(m.tolerance - d), confidence);
    if (!m.runs_needed) {
      unknown.push_back(qualified(m));
      continue;
    }
    const std::size_t have = std::min(m.base_runs, m.new_runs);
    const std::size_t extra = *m.runs_needed > have ? *m.runs_needed - have : 1;
    if (extra > more) {
      more = extra;
      most = qualified(m);
    }
  }

  std::vector<std::string> changes;
  for (const MetricResult& m : report.metrics)
    if (m.verdict == MetricVerdict::changed)
      changes.push_back(fmt::format("{} by {} beyond its tolerance {}", qualified(m), difference_text(m.difference),
                                    number(m.tolerance)));
  if (!changes.empty()) {
    report.verdict = "changed";
    report.exit_code = 1;
    report.verdict_line = fmt::format("verdict: changed: {}", joined(changes, "; "));
  } else if (undecided.empty()) {
    report.verdict = "equivalent";
    report.exit_code = 0;
    report.verdict_line =
        fmt::format("verdict: equivalent: all {} metrics within their tolerances (TOST, Holm-corrected, {} confidence)",
                    report.metrics.size(), percent(settings.confidence));
  } else {
    report.verdict = "inconclusive";
    report.exit_code = 3;
    if (more > 0) report.more_runs = more;
    std::string line = more > 0 ? fmt::format("verdict: inconclusive: about {} more runs needed (per result, for {})",
                                              more, most)
                                : std::string("verdict: inconclusive");
    line += fmt::format("; {} of {} metrics undecided: {}", undecided.size(), report.metrics.size(), listed(undecided));
    if (!unknown.empty())
      line += fmt::format("; no number of runs decides {} (a difference at its tolerance, or a tolerance of 0)",
                          listed(unknown));
    report.verdict_line = line;
  }
  return report;
}

std::string format_gate_report(const GateReport& report) {
  std::string out;
  if (report.metrics.empty()) return report.verdict_line + "\n";
  const std::size_t paired = static_cast<std::size_t>(
      std::count_if(report.metrics.begin(), report.metrics.end(), [](const MetricResult& m) { return m.paired; }));
  const std::string unpaired = !report.base_seed || !report.new_seed ? "a seed is unknown (no summary.json)"
                               : report.base_seed != report.new_seed ? "the seeds differ"
                                                                     : "the runs differ";
  const std::string kind = paired == report.metrics.size()
                               ? "paired run by run (same seed and runs: common random numbers)"
                           : paired == 0 ? fmt::format("Welch's (unpaired: {})", unpaired)
                                         : fmt::format("paired for {} of {} metrics, Welch's for the others ({})",
                                                       paired, report.metrics.size(), unpaired);
  const auto describe = [](const std::string& source, const std::string& scenario,
                           const std::optional<std::uint64_t>& seed) {
    return fmt::format("{} (scenario {}, seed {})", source, scenario.empty() ? "?" : scenario,
                       seed ? std::to_string(*seed) : "?");
  };
  out += fmt::format("BASE {}\nNEW  {}\n", describe(report.base_source, report.base_scenario, report.base_seed),
                     describe(report.new_source, report.new_scenario, report.new_seed));
  if (!report.base_scenario.empty() && !report.new_scenario.empty() && report.base_scenario != report.new_scenario)
    out += fmt::format("note: the scenarios are named differently ({}, {})\n", report.base_scenario,
                       report.new_scenario);
  out += fmt::format("Differences NEW - BASE with {} intervals, {}.\n", percent(report.confidence), kind);
  out += fmt::format("Tests at alpha {:g}, Holm-corrected over {} metrics; tolerance: {} of max(|base mean|, base "
                     "std across runs) unless given per metric.\n",
                     1.0 - report.confidence, report.metrics.size(), percent(report.default_tolerance.value));
  std::vector<std::array<std::string, 6>> rows{{"metric", "base", "new", "difference [low, high]", "tolerance",
                                                "verdict"}};
  for (const MetricResult& m : report.metrics) {
    std::string verdict = name(m.verdict);
    if (m.verdict == MetricVerdict::undecided)
      verdict += m.runs_needed ? fmt::format(" (~{} runs)", *m.runs_needed) : " (no run count decides)";
    if (m.identical) verdict += " (identical)";
    rows.push_back({qualified(m), number(m.base_mean), number(m.new_mean), difference_text(m.difference),
                    fmt::format("{} ({})", number(m.tolerance), m.tolerance_rule), verdict});
  }
  std::array<std::size_t, 6> width{};
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c)
      line += c + 1 < row.size() ? row[c] + std::string(width[c] - row[c].size() + 2, ' ') : row[c];
    out += line + "\n";
  }
  out += report.verdict_line + "\n";
  return out;
}

std::string gate_report_json(const GateReport& report) {
  json metrics = json::array();
  for (const MetricResult& m : report.metrics) {
    const stats::Interval& d = m.difference;
    metrics.push_back({{"policy", m.policy},
                       {"metric", m.metric},
                       {"base_runs", m.base_runs},
                       {"new_runs", m.new_runs},
                       {"base_mean", m.base_mean},
                       {"base_std", m.base_std},
                       {"new_mean", m.new_mean},
                       {"paired", m.paired},
                       {"identical", m.identical},
                       {"difference", {{"mean", d.mean}, {"low", d.low}, {"high", d.high}, {"se", d.se}, {"df", d.df},
                                       {"std", d.std}}},
                       {"tolerance", m.tolerance},
                       {"tolerance_rule", m.tolerance_rule},
                       {"tost_p", m.tost_p},
                       {"beyond_tolerance_p", m.beyond_p},
                       {"verdict", name(m.verdict)},
                       {"runs_needed", m.runs_needed ? json(*m.runs_needed) : json(nullptr)}});
  }
  const auto result = [](const std::string& source, const std::string& scenario,
                          const std::optional<std::uint64_t>& seed) {
    return json{{"source", source},
                {"scenario", scenario.empty() ? json(nullptr) : json(scenario)},
                {"seed", seed ? json(*seed) : json(nullptr)}};
  };
  const json j = {{"base", result(report.base_source, report.base_scenario, report.base_seed)},
                  {"new", result(report.new_source, report.new_scenario, report.new_seed)},
                  {"confidence", report.confidence},
                  {"alpha", 1.0 - report.confidence},
                  {"multiple_testing", "Holm over every metric, for the beyond-tolerance and the TOST tests apart"},
                  {"default_tolerance", {{"value", report.default_tolerance.value},
                                         {"relative", report.default_tolerance.relative},
                                         {"scale", "max(|base mean|, base std across runs)"}}},
                  {"metrics", metrics},
                  {"problems", report.problems},
                  {"verdict", report.verdict},
                  {"verdict_line", report.verdict_line},
                  {"more_runs", report.more_runs ? json(*report.more_runs) : json(nullptr)},
                  {"exit_code", report.exit_code}};
  return j.dump(2) + "\n";
}

}  // namespace ergopark::analysis
