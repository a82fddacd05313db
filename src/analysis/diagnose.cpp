#include "analysis/diagnose.hpp"

#include "abstract/abstract_plant.hpp"
#include "analysis/diagnose_statistics.hpp"
#include "io/threads.hpp"
#include "loop/ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>

namespace ergopark::analysis {
namespace {

// Ordered: the verdict before the long per-step series.
using json = nlohmann::ordered_json;

// The seed of ensemble e: 0 is the random reference, drawn as `ergopark ensemble --seed S` would; 1 its
// random twin; then one per other initial distribution, the long run and the noise splits.
std::uint64_t ensemble_seed(std::uint64_t seed, std::size_t e) {
  return e == 0 ? seed : random::mix64(seed ^ random::mix64(e));
}

// Where step 0's choices come from: the paper's random probabilities (no table) or one table for all.
struct InitialDistribution {
  std::string name;
  std::string description;
  std::optional<std::vector<double>> probabilities;  // classes x locations
};

// random, city, then each suburb: everyone of every class at that location.
std::vector<InitialDistribution> initial_distributions(const scenario::Scenario& s) {
  const std::size_t locations = s.suburbs.size() + 1;
  const auto everyone_at = [&](std::size_t l) {
    std::vector<double> p(s.classes.size() * locations, 0.0);
    for (std::size_t c = 0; c < s.classes.size(); ++c) p[c * locations + l] = 1.0;
    return p;
  };
  std::vector<InitialDistribution> d;
  d.push_back({"random", "each class's step-0 choice probabilities uniform on the simplex (the paper's)",
               std::nullopt});
  d.push_back({"all in " + s.city, "everyone in the City at step 0", everyone_at(s.suburbs.size())});
  for (std::size_t j = 0; j < s.suburbs.size(); ++j)
    d.push_back({"all in " + s.suburbs[j].name, "everyone in " + s.suburbs[j].name + " at step 0", everyone_at(j)});
  return d;
}

std::size_t signal_index(const loop::SignalLayout& layout, const std::string& name) {
  const auto& names = layout.names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw std::logic_error("diagnose: no signal " + name);
  return static_cast<std::size_t>(it - names.begin());
}

// What diagnose keeps of one ensemble: statistics across runs per step, every run's occupancies, and
// each run's mean of every signal over the late window.
struct EnsembleData {
  loop::StepStatistics stats;
  std::vector<double> occupancy;  // runs x steps x locations
  std::vector<double> late_mean;  // runs x signals
};

// The long run after burn-in: every signal's series and its autocorrelation.
struct LongRun {
  std::size_t signals = 0;
  std::vector<double> rows;  // steps after burn-in x signals
  std::vector<Autocorrelation> autocorrelation;
  // The first signal and step (burn-in included) that is not finite: an incentive that ran off to
  // infinity, as an unstable controller's does.
  std::optional<std::pair<std::string, std::size_t>> diverged;
  std::vector<double> column(std::size_t i) const {
    std::vector<double> c(rows.size() / signals);
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = rows[k * signals + i];
    return c;
  }
};

// Per step and location, the runs' occupancies sorted ascending: [k * locations + l][run].
using SortedOccupancies = std::vector<std::vector<double>>;

class Diagnosis {
 public:
  Diagnosis(const scenario::Scenario& s, const DiagnoseSettings& settings,
            const std::function<void(std::size_t done)>& on_progress)
      : s_(s),
        settings_(settings),
        distributions_(initial_distributions(s)),
        layout_(s.signal_layout()),
        loop_(s.feedback_loop()),
        locations_(layout_.locations()),
        on_progress_(on_progress) {
    for (const auto& l : locations_) occupancy_index_.push_back(signal_index(layout_, "occupancy." + l));
  }

  json run() {
    // Ensemble 0 is the random reference every other is measured against; ensemble 1 a second,
    // independent random one, whose distance to the reference is the noise level.
    const EnsembleData reference = run_ensemble_from(0, std::nullopt);
    const SortedOccupancies reference_sorted = sorted_occupancies(reference);
    const EnsembleData twin = run_ensemble_from(1, std::nullopt);
    const json noise = distances(sorted_occupancies(twin), reference_sorted);
    const std::vector<double> split_maxima = noise_maxima(reference, twin);
    const double threshold = *std::max_element(split_maxima.begin(), split_maxima.end());

    json initial = json::array();
    std::optional<std::size_t> mixing_step = 0;
    std::string slowest;
    for (std::size_t d = 0; d < distributions_.size(); ++d) {
      const InitialDistribution& dist = distributions_[d];
      json entry = {{"name", dist.name}, {"description", dist.description}};
      if (!dist.probabilities) {
        entry["seed"] = ensemble_seed(settings_.seed, 0);
        entry["trajectories"] = trajectories(reference.stats);
      } else {
        const std::size_t e = d + 1;  // after the twin
        const EnsembleData data = run_ensemble_from(e, dist.probabilities);
        json distance = distances(sorted_occupancies(data), reference_sorted);
        const auto at_noise = step_at_noise(distance["smoothed"].get<std::vector<double>>(), threshold);
        if (!at_noise) mixing_step.reset();
        else if (mixing_step && *at_noise >= *mixing_step) {
          mixing_step = *at_noise;
          slowest = dist.name;
        }
        entry["seed"] = ensemble_seed(settings_.seed, e);
        entry["mixing_step"] = optional_json(at_noise);
        entry["trajectories"] = trajectories(data.stats);
        entry["distance"] = std::move(distance);
      }
      initial.push_back(std::move(entry));
    }

    const LongRun long_run = run_long();
    json averages = compare_averages(reference, twin, long_run);
    json stationary = json::object(), integrated = json::object(), memory = json::object();
    for (std::size_t i = 0; i < layout_.size(); ++i) {
      const std::string& name = layout_.names()[i];
      if (!name.starts_with("occupancy.") && !name.starts_with("incentive.")) continue;
      stationary[name] = stationary_distribution(long_run.column(i), long_run.autocorrelation[i]);
      if (!name.starts_with("occupancy.")) continue;
      integrated[name] = long_run.autocorrelation[i].integrated;
      memory[name] = long_run.autocorrelation[i].memory;
    }
    json mixing = {{"step", optional_json(mixing_step)},
                   {"slowest_initial_distribution", mixing_step ? json(slowest) : json(nullptr)},
                   {"integrated_autocorrelation_time", std::move(integrated)},
                   {"autocorrelation_memory", std::move(memory)}};
    json verdict = judge(long_run, mixing_step, averages);
    return {{"verdict", std::move(verdict)},
            {"mixing", std::move(mixing)},
            {"averages", std::move(averages)},
            {"stationary", std::move(stationary)},
            {"noise", {{"about", "distance between the two independent random-initial ensembles; threshold: the "
                                 "largest over random splits of their pooled runs of the late maximum of the "
                                 "smoothed distance between the halves"},
                       {"seed", ensemble_seed(settings_.seed, 1)},
                       {"threshold", threshold},
                       {"split_late_maxima", split_maxima},
                       {"distance", noise}}},
            {"initial_distributions", std::move(initial)}};
  }

 private:
  static json optional_json(const std::optional<std::size_t>& v) { return v ? json(*v) : json(nullptr); }

  // The long run and the noise splits draw after every ensemble (see ensemble_seed).
  std::uint64_t long_run_seed() const { return ensemble_seed(settings_.seed, distributions_.size() + 1); }
  std::uint64_t splits_seed() const { return ensemble_seed(settings_.seed, distributions_.size() + 2); }

  EnsembleData run_ensemble_from(std::size_t e, const std::optional<std::vector<double>>& probabilities) {
    const std::size_t runs = settings_.runs, steps = settings_.steps, locations = locations_.size();
    const std::size_t signals = layout_.size(), late = settings_.late_from();
    EnsembleData data;
    data.occupancy.assign(runs * steps * locations, 0.0);
    data.late_mean.assign(runs * signals, 0.0);
    loop::EnsembleOptions options;
    options.runs = runs;
    options.steps = steps;
    options.seed = ensemble_seed(settings_.seed, e);
    options.threads = settings_.threads;
    const std::size_t offset = done_;
    options.on_progress = [this, offset](std::size_t done) { on_progress_(offset + done); };
    // Each run writes only its own slots, so the tables do not depend on which thread ran it.
    options.on_row = [&](std::size_t run, std::size_t k, std::span<const double> row) {
      double* occupancy = data.occupancy.data() + (run * steps + k) * locations;
      for (std::size_t l = 0; l < locations; ++l) occupancy[l] = row[occupancy_index_[l]];
      if (k < late) return;
      double* mean = data.late_mean.data() + run * signals;
      for (std::size_t i = 0; i < signals; ++i) mean[i] += row[i] / static_cast<double>(steps - late);
    };
    const std::vector<choice::DriverClass>& classes = s_.classes;
    data.stats = loop::run_ensemble(
        loop_, [&classes, &probabilities] { return std::make_unique<abstract::AbstractPlant>(classes, probabilities); },
        layout_, options);
    done_ += runs * steps;
    return data;
  }

  SortedOccupancies sorted_occupancies(const EnsembleData& data) const {
    const std::size_t runs = settings_.runs, steps = settings_.steps, locations = locations_.size();
    SortedOccupancies sorted(steps * locations, std::vector<double>(runs));
    for (std::size_t r = 0; r < runs; ++r)
      for (std::size_t k = 0; k < steps; ++k)
        for (std::size_t l = 0; l < locations; ++l)
          sorted[k * locations + l][r] = data.occupancy[(r * steps + k) * locations + l];
    for (auto& column : sorted) std::sort(column.begin(), column.end());
    return sorted;
  }

  // Wasserstein-1 distances per step between two ensembles' occupancy distributions: per location, the
  // largest over locations, and that averaged over kDistanceWindowSteps steps (what is compared with the noise).
  json distances(const SortedOccupancies& a, const SortedOccupancies& b) const {
    const std::size_t locations = locations_.size();
    std::vector<double> largest(settings_.steps, 0.0);
    json by_location = json::object();
    for (std::size_t l = 0; l < locations; ++l) {
      std::vector<double> d(settings_.steps);
      for (std::size_t k = 0; k < settings_.steps; ++k) {
        d[k] = wasserstein1_sorted(a[k * locations + l], b[k * locations + l]);
        largest[k] = std::max(largest[k], d[k]);
      }
      by_location[locations_[l]] = std::move(d);
    }
    return {{"smoothed", moving_average(largest, kDistanceWindowSteps)},
            {"largest", largest},
            {"by_location", std::move(by_location)}};
  }

  // The noise level. kNoiseSplits times, the 2R random runs are split at random into two halves of R
  // runs, two independent ensembles from the random start as the twin and the reference are; for each
  // split, the largest over steps K/2..K-1 of the smoothed distance between its halves. The noise level
  // is the largest of these maxima: an ensemble whose law is the random start's (one that has forgotten
  // its own start) stays below it over those steps with probability about kNoiseSplits / (kNoiseSplits + 1).
  // The mixing step is a last crossing, so a level at the noise's typical size (the twin's distance,
  // which jumps by a factor of 2-3 from step to step even smoothed) would be crossed late by chance.
  std::vector<double> noise_maxima(const EnsembleData& a, const EnsembleData& b) const {
    const std::size_t runs = settings_.runs, steps = settings_.steps, locations = locations_.size();
    // Per step and location, the pooled runs' (value, run) in ascending order (runs of b after a's).
    std::vector<std::vector<std::pair<double, std::uint32_t>>> pooled(
        steps * locations, std::vector<std::pair<double, std::uint32_t>>(2 * runs));
    for (std::size_t r = 0; r < 2 * runs; ++r) {
      const double* occupancy = (r < runs ? a : b).occupancy.data() + (r % runs) * steps * locations;
      for (std::size_t i = 0; i < steps * locations; ++i) pooled[i][r] = {occupancy[i], static_cast<std::uint32_t>(r)};
    }
    for (auto& column : pooled) std::sort(column.begin(), column.end());
    // Split s draws from make_rng(splits_seed(), s) and writes only maxima[s]: the same for any threads.
    std::vector<double> maxima(kNoiseSplits);
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      std::vector<std::uint32_t> permutation(2 * runs);
      std::vector<char> in_first(2 * runs);
      std::vector<double> first(runs), second(runs), largest(steps);
      for (std::size_t split = next++; split < kNoiseSplits; split = next++) {
        random::Rng rng = random::make_rng(splits_seed(), split);
        for (std::uint32_t r = 0; r < permutation.size(); ++r) permutation[r] = r;
        for (std::size_t i = permutation.size() - 1; i > 0; --i) {  // Fisher-Yates
          const auto j = static_cast<std::size_t>(random::uniform01(rng) * static_cast<double>(i + 1));
          std::swap(permutation[i], permutation[j]);
        }
        for (std::size_t i = 0; i < permutation.size(); ++i) in_first[permutation[i]] = i < runs;
        for (std::size_t k = 0; k < steps; ++k) {
          largest[k] = 0.0;
          for (std::size_t l = 0; l < locations; ++l) {
            // Walking the pooled order hands each half its values already sorted.
            std::size_t n1 = 0, n2 = 0;
            for (const auto& [value, r] : pooled[k * locations + l]) (in_first[r] ? first[n1++] : second[n2++]) = value;
            largest[k] = std::max(largest[k], wasserstein1_sorted(first, second));
          }
        }
        const std::vector<double> smoothed = moving_average(largest, kDistanceWindowSteps);
        maxima[split] = *std::max_element(smoothed.begin() + static_cast<std::ptrdiff_t>(settings_.late_from()),
                                          smoothed.end());
      }
    };
    io::run_on_threads(std::min(settings_.threads, kNoiseSplits), worker);
    return maxima;
  }

  // The first step from which the distance stays at or below the threshold; none if the last step's is above.
  static std::optional<std::size_t> step_at_noise(const std::vector<double>& distance, double threshold) {
    std::size_t k = distance.size();
    while (k > 0 && distance[k - 1] <= threshold) --k;
    if (k == distance.size()) return std::nullopt;
    return k;
  }

  // Mean and std across runs per step of the occupancies and incentives.
  json trajectories(const loop::StepStatistics& stats) const {
    json t = json::object();
    for (std::size_t i = 0; i < layout_.size(); ++i) {
      const std::string& name = layout_.names()[i];
      if (!name.starts_with("occupancy.") && !name.starts_with("incentive.")) continue;
      std::vector<double> mean(stats.steps()), std(stats.steps());
      for (std::size_t k = 0; k < stats.steps(); ++k) {
        mean[k] = stats.mean(k, i);
        std[k] = stats.stddev(k, i);
      }
      t[name] = {{"mean", mean}, {"std", std}};
    }
    return t;
  }

  LongRun run_long() {
    const std::size_t signals = layout_.size(), burn_in = settings_.burn_in();
    LongRun run;
    run.signals = signals;
    run.rows.reserve((settings_.long_steps - burn_in) * signals);
    random::Rng rng = random::make_rng(long_run_seed(), 0);
    abstract::AbstractPlant plant(s_.classes);
    loop_.simulate(0, settings_.long_steps, plant, rng, layout_, [&](std::size_t k, std::span<const double> row) {
      if (k >= burn_in) run.rows.insert(run.rows.end(), row.begin(), row.end());
      const auto bad = std::find_if(row.begin(), row.end(), [](double v) { return !std::isfinite(v); });
      if (bad != row.end() && !run.diverged)
        run.diverged.emplace(layout_.names()[static_cast<std::size_t>(bad - row.begin())], k);
      if ((k + 1) % 1024 == 0) on_progress_(done_ + k + 1);
    });
    done_ += settings_.long_steps;
    for (std::size_t i = 0; i < signals; ++i) run.autocorrelation.push_back(autocorrelation(run.column(i)));
    return run;
  }

  // (a): per signal, the random ensembles' late-window averages against the long run's time average.
  json compare_averages(const EnsembleData& a, const EnsembleData& b, const LongRun& long_run) const {
    const std::size_t signals = layout_.size();
    json out = json::object();
    for (std::size_t i = 0; i < signals; ++i) {
      std::vector<double> per_run;
      for (const EnsembleData* data : {&a, &b})
        for (std::size_t r = 0; r < settings_.runs; ++r) per_run.push_back(data->late_mean[r * signals + i]);
      const MeanStd ensemble = mean_std(per_run);
      const double ensemble_se = ensemble.std / std::sqrt(static_cast<double>(per_run.size()));
      const BatchMeans time = batch_means(long_run.column(i), long_run.autocorrelation[i].memory);
      const double se = std::hypot(ensemble_se, time.standard_error);
      const double difference = ensemble.mean - time.mean;
      // Both exact (a signal that never moves): they agree or they do not.
      const double in_se = se > 0.0 ? difference / se
                                    : (difference == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
      out[layout_.names()[i]] = {
          {"ensemble", {{"mean", ensemble.mean}, {"se", ensemble_se}, {"runs", per_run.size()}}},
          {"time",
           {{"mean", time.mean}, {"se", time.standard_error}, {"batch_size", time.batch_size}, {"batches", time.batches}}},
          {"difference_in_se", in_se}};
    }
    return out;
  }

  // (c): mean, std, quantiles and histogram of one signal's values after burn-in.
  static json stationary_distribution(std::vector<double> values, const Autocorrelation& autocorrelation) {
    if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); }))
      return {{"finite", false}};
    const MeanStd m = mean_std(values);
    std::sort(values.begin(), values.end());
    json quantiles = json::object();
    for (double q : kQuantiles) quantiles[fmt::format("{}", q)] = quantile_sorted(values, q);
    const Histogram h = histogram_sorted(values);
    return {{"mean", m.mean},
            {"std", m.std},
            {"quantiles", std::move(quantiles)},
            {"histogram", {{"edges", h.edges}, {"counts", h.counts}}},
            {"integrated_autocorrelation_time", autocorrelation.integrated},
            {"autocorrelation_memory", autocorrelation.memory},
            {"autocorrelation_memory_found", autocorrelation.memory_found}};
  }

  // The verdict: convergence from (b); each location's stationary spread against the binomial floor at
  // the realised class shares (suburbs judged, the City reported); and whether each suburb's mean
  // occupancy is within its floor of the reference.
  json judge(const LongRun& long_run, const std::optional<std::size_t>& mixing_step, const json& averages) const {
    json spread = json::object();
    double worst = 0.0;
    std::string worst_suburb, missed;
    for (std::size_t l = 0; l < locations_.size(); ++l) {
      const std::string& location = locations_[l];
      const MeanStd occupancy = mean_std(long_run.column(occupancy_index_[l]));
      const double std = occupancy.std;
      double variance = 0.0;
      json classes = json::object();
      for (const auto& c : s_.classes) {
        const double n = static_cast<double>(c.count);
        const std::size_t choices = signal_index(layout_, "choices." + c.name + "." + location);
        const double share = mean_std(long_run.column(choices)).mean / n;
        variance += n * share * (1.0 - share);
        classes[c.name] = {{"count", c.count}, {"share", share}};
      }
      const double floor = std::sqrt(variance);
      // A location nobody (or everybody) ever chooses has no randomness: no spread beyond the floor.
      const double ratio = floor > 0.0 ? std / floor : (std == 0.0 ? 1.0 : std::numeric_limits<double>::infinity());
      spread[location] = {{"mean", occupancy.mean}, {"std", std}, {"binomial_floor", floor}, {"ratio", ratio},
                          {"classes", std::move(classes)}};
      if (l + 1 == locations_.size()) continue;  // the City: no reference, not judged
      const double reference = s_.suburbs[l].control.reference;
      spread[location]["reference"] = reference;
      spread[location]["mean_error"] = reference - occupancy.mean;
      if (std::abs(reference - occupancy.mean) > floor)
        missed += fmt::format("{}{} {:.1f} against {:g}", missed.empty() ? "" : ", ", location, occupancy.mean,
                              reference);
      if (worst_suburb.empty() || ratio > worst) {
        worst = ratio;
        worst_suburb = location;
      }
    }
    double largest_gap = 0.0;
    std::string largest_gap_signal;
    for (const auto& [name, a] : averages.items()) {
      const double in_se = a["difference_in_se"].get<double>();
      const double gap = std::isnan(in_se) ? std::numeric_limits<double>::infinity() : std::abs(in_se);
      if (largest_gap_signal.empty() || gap > largest_gap) {
        largest_gap = gap;
        largest_gap_signal = name;
      }
    }
    const bool agree = largest_gap <= kAgreementStandardErrors;
    // (b) alone can be fooled: every initial distribution starts the controllers at zero, so a loop too
    // slow to leave that common start looks converged; its late averages then differ from the long run's.
    const bool converges = mixing_step && agree && !long_run.diverged;
    const char* design = long_run.diverged         ? "unstable"
                         : worst <= kGoodSpreadRatio     ? "good"
                         : worst <= kHerdingSpreadRatio  ? "amplified"
                                                   : "herding";
    std::string text;
    if (long_run.diverged) {
      text = fmt::format("diverges: {} is no longer finite from step {} of the long run (an unstable controller or "
                         "filter); no stationary distribution",
                         long_run.diverged->first, long_run.diverged->second);
    } else {
      const std::string convergence =
          converges ? fmt::format("converges (initial conditions forgotten by step {})", *mixing_step)
          : !mixing_step
              ? fmt::format("does NOT converge within {} steps (the initial conditions are still remembered; try "
                            "more --steps)",
                            settings_.steps)
              : fmt::format("does NOT converge within {} steps (late ensemble averages differ from the long run's: "
                            "{} by {:.1f} SE; try more --steps)",
                            settings_.steps, largest_gap_signal, largest_gap);
      const std::string tracking = missed.empty() ? "mean occupancies within the floor of their references"
                                                  : "mean occupancies miss their references (" + missed + ")";
      text = fmt::format("{}; stationary spread {:.1f}x the binomial floor ({}): {}; {}", convergence, worst,
                         worst_suburb, design, tracking);
    }
    return {{"text", text},
            {"converges", converges},
            {"diverged", long_run.diverged
                             ? json({{"signal", long_run.diverged->first}, {"step", long_run.diverged->second}})
                             : json(nullptr)},
            {"holds_references", missed.empty()},
            {"mixing_step", optional_json(mixing_step)},
            {"design", design},
            {"worst_ratio", worst},
            {"worst_suburb", worst_suburb},
            {"ratio_thresholds", {{"good", kGoodSpreadRatio}, {"herding", kHerdingSpreadRatio}}},
            {"averages_agree", agree},
            {"largest_average_difference_in_se", largest_gap},
            {"largest_average_difference_signal", largest_gap_signal},
            {"agreement_standard_errors", kAgreementStandardErrors},
            {"spread", std::move(spread)}};
  }

  const scenario::Scenario& s_;
  DiagnoseSettings settings_;
  std::vector<InitialDistribution> distributions_;
  loop::SignalLayout layout_;
  loop::FeedbackLoop loop_;
  std::vector<std::string> locations_;
  std::vector<std::size_t> occupancy_index_;
  std::function<void(std::size_t done)> on_progress_;
  std::size_t done_ = 0;  // steps finished by earlier ensembles, for the progress display
};

}  // namespace

std::size_t diagnose_steps(const scenario::Scenario& s, const DiagnoseSettings& settings) {
  return (initial_distributions(s).size() + 1) * settings.runs * settings.steps + settings.long_steps;
}

json diagnose(const scenario::Scenario& s, const DiagnoseSettings& settings,
              const std::function<void(std::size_t done)>& on_progress) {
  return Diagnosis(s, settings, on_progress).run();
}

}  // namespace ergopark::analysis
