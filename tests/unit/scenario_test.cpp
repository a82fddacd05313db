// Scenario files: the paper's numbers, and precise error reports (scenario/scenario.hpp, input_error.hpp).
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "scenario/yaml_reader.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using ergopark::scenario::InputError;
using ergopark::scenario::load_scenario;
using ergopark::scenario::parse_scenario;
using ergopark::scenario::Problem;
using ergopark::scenario::Scenario;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Scenario, PaperFileGivesThePapersNumbers) {
  const std::string text = read_text(ergopark::test_support::source_path("scenarios/paper.yaml"));
  ASSERT_FALSE(text.empty());
  const Scenario s = parse_scenario(text, "paper.yaml");
  EXPECT_EQ(s.name, "paper");
  EXPECT_EQ(s.city, "city");
  EXPECT_EQ(s.source, text);
  ASSERT_EQ(s.suburbs.size(), 2U);
  EXPECT_EQ(s.suburb_names(), (std::vector<std::string>{"suburb1", "suburb2"}));

  struct Expected {
    double reference, alpha, beta, kappa;
  };
  const Expected expected[] = {{25.0, -0.01, 0.9, 0.15}, {35.0, -0.01, 0.99, 0.2}};
  for (std::size_t j = 0; j < 2; ++j) {
    SCOPED_TRACE(s.suburbs[j].name);
    const auto& sub = s.suburbs[j];
    const auto& [reference, alpha, beta, kappa] = expected[j];
    EXPECT_EQ(sub.control.reference, reference);
    EXPECT_EQ(sub.controller_kind, ergopark::scenario::ControllerKind::lag);
    EXPECT_EQ(sub.filter_kind, ergopark::scenario::FilterKind::delay);
    EXPECT_FALSE(sub.accept_unstable);
    EXPECT_FALSE(sub.capacity.has_value());
    EXPECT_FALSE(sub.control.controller.limits().has_value());
    // The lag's realisation: A = beta, B = 1, C = kappa (beta - alpha), D = kappa.
    const auto& c = sub.control.controller.system();
    ASSERT_EQ(c.nstates(), 1U);
    EXPECT_EQ(c.A()(0, 0), beta);
    EXPECT_EQ(c.B()(0, 0), 1.0);
    EXPECT_DOUBLE_EQ(c.C()(0, 0), kappa * (beta - alpha));
    EXPECT_EQ(c.D()(0, 0), kappa);
    EXPECT_TRUE(c.is_stable());
    // One-step delay filter.
    const auto& f = sub.control.filter;
    ASSERT_EQ(f.nstates(), 1U);
    EXPECT_EQ(f.A()(0, 0), 0.0);
    EXPECT_EQ(f.C()(0, 0), 1.0);
    EXPECT_EQ(f.D()(0, 0), 0.0);
  }

  ASSERT_EQ(s.classes.size(), 2U);
  EXPECT_EQ(s.class_names(), (std::vector<std::string>{"electric", "combustion"}));
  EXPECT_EQ(s.num_drivers(), 100U);
  const auto& electric = s.classes[0];
  EXPECT_EQ(electric.count, 20U);
  EXPECT_EQ(electric.city_bias, 35.0);
  EXPECT_EQ(electric.incentive_weight, (std::vector<double>{10.0, 10.0}));
  EXPECT_EQ(electric.attribute_utility, (std::vector<double>{-62.28, -66.0, -53.12}));
  EXPECT_FALSE(electric.taste.heterogeneous());
  const auto& combustion = s.classes[1];
  EXPECT_EQ(combustion.count, 80U);
  EXPECT_EQ(combustion.city_bias, 35.0);
  EXPECT_EQ(combustion.incentive_weight, (std::vector<double>{10.0, 10.0}));
  EXPECT_EQ(combustion.attribute_utility, (std::vector<double>{-51.5, -61.0, -35.0}));

  EXPECT_EQ(s.ensemble.runs, 1000U);
  EXPECT_EQ(s.ensemble.steps, 1000U);
  EXPECT_EQ(s.ensemble.seed, 1U);

  EXPECT_EQ(s.signal_layout().size(), 2U + 2U + 3U + 6U + 2U);
  EXPECT_EQ(s.signal_layout({"m"}).names().back(), "metric.m");
  EXPECT_EQ(s.feedback_loop().num_suburbs(), 2U);
}

TEST(Scenario, LoadScenarioReadsTheFile) {
  const auto path = ergopark::test_support::source_path("scenarios/paper.yaml");
  const Scenario s = load_scenario(path);
  EXPECT_EQ(s.path, path);
  EXPECT_EQ(s.name, "paper");
}

TEST(Scenario, MissingFileIsAnInputError) {
  try {
    load_scenario("/nonexistent/ergopark/none.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    ASSERT_EQ(e.problems().size(), 1U);
    EXPECT_EQ(e.problems()[0].file, "/nonexistent/ergopark/none.yaml");
    EXPECT_EQ(e.problems()[0].line, 0);
  }
}

// A small valid scenario; the line numbers of its keys are used below (line 1 is "name: small").
const std::string kSmall = R"(name: small
city: city
suburbs:
  - name: s1
    reference: 25
    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}
    filter: {type: delay, steps: 1}
classes:
  - name: ev
    count: 40
    bias: 35
    incentive_weight: 10
    utility: {s1: -62.28, city: -53.12}
ensemble: {runs: 10, steps: 20, seed: 3}
)";

// kSmall with `from` replaced by `to` (which must occur exactly once).
std::string edited(const std::string& from, const std::string& to, std::string text = kSmall) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << from << " occurs twice";
  return text.replace(at, from.size(), to);
}

// The problems parsing `text` reports (none if it parses).
std::vector<Problem> problems_of(const std::string& text) {
  try {
    parse_scenario(text, "test.yaml");
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

std::string describe(const std::vector<Problem>& problems) {
  std::string out;
  for (const auto& p : problems) out += p.to_string() + "\n";
  return out;
}

// Exactly one problem, at `key`, on `line`, with `fragment` in its message.
void expect_one_problem(const std::string& text, const std::string& key, int line, const std::string& fragment) {
  const auto problems = problems_of(text);
  ASSERT_EQ(problems.size(), 1U) << describe(problems);
  const Problem& p = problems[0];
  EXPECT_EQ(p.file, "test.yaml");
  EXPECT_EQ(p.key, key) << p.to_string();
  EXPECT_EQ(p.line, line) << p.to_string();
  EXPECT_GT(p.column, 0) << p.to_string();
  EXPECT_NE(p.message.find(fragment), std::string::npos) << p.to_string();
}

TEST(ScenarioErrors, SmallScenarioIsValid) {
  EXPECT_TRUE(problems_of(kSmall).empty()) << describe(problems_of(kSmall));
  const Scenario s = parse_scenario(kSmall, "test.yaml");
  EXPECT_EQ(s.num_drivers(), 40U);
  EXPECT_EQ(s.classes[0].incentive_weight, std::vector<double>{10.0});
  EXPECT_EQ(s.classes[0].attribute_utility, (std::vector<double>{-62.28, -53.12}));
  EXPECT_EQ(s.ensemble.runs, 10U);
  EXPECT_EQ(s.ensemble.seed, 3U);
}

TEST(ScenarioErrors, UnknownKeySuggestsTheClosestKnownKey) {
  expect_one_problem(edited("    reference: 25\n", "    reference: 25\n    capacty: 50\n"), "suburbs[0].capacty", 6,
                     "did you mean 'capacity'");
  expect_one_problem(edited("city: city\n", "city: city\ndescriptin: x\n"), "descriptin", 3,
                     "did you mean 'description'");
  // Far from every known key: unknown, without a suggestion.
  const auto problems = problems_of(edited("city: city\n", "city: city\nzzzzzzzzzz: 1\n"));
  ASSERT_EQ(problems.size(), 1U) << describe(problems);
  EXPECT_NE(problems[0].message.find("unknown key"), std::string::npos);
  EXPECT_EQ(problems[0].message.find("did you mean"), std::string::npos);
}

TEST(ScenarioErrors, MisspeltRequiredKeyIsMissingAndUnknown) {
  const auto problems = problems_of(edited("    reference: 25", "    refrence: 25"));
  ASSERT_EQ(problems.size(), 2U) << describe(problems);
  std::string all = describe(problems);
  EXPECT_NE(all.find("suburbs[0].reference: missing (required)"), std::string::npos) << all;
  EXPECT_NE(all.find("did you mean 'reference'"), std::string::npos) << all;
}

TEST(ScenarioErrors, MissingKey) {
  // Reported at the mapping that lacks it: the class starting on line 9.
  expect_one_problem(edited("    count: 40\n", ""), "classes[0].count", 9, "missing (required)");
  expect_one_problem(edited(", kappa: 0.15}", "}"), "suburbs[0].controller.kappa", 6, "missing (required)");
}

// One YAML document per file, told without yaml-cpp's LoadAll (which loops on some malformed input).
TEST(ScenarioErrors, OneYamlDocumentPerFile) {
  using ergopark::scenario::load_document;
  const auto second_document_at = [](const std::string& text) -> int {
    try {
      load_document(text, "test.yaml");
      return 0;
    } catch (const InputError& e) {
      EXPECT_EQ(e.problems().size(), 1U);
      EXPECT_NE(e.problems().front().message.find("more than one YAML document"), std::string::npos) << e.what();
      return e.problems().front().line;
    }
  };
  EXPECT_EQ(second_document_at("a: 1\n---\nb: 2\n"), 2);
  EXPECT_EQ(second_document_at("a: 1\n...\nb: 2\n"), 3);
  EXPECT_EQ(second_document_at("--- {a: 1}\n--- {b: 2}\n"), 2);
  EXPECT_EQ(second_document_at("# comment\n---\na: 1\n"), 0);
  EXPECT_EQ(second_document_at("%YAML 1.2\n---\na: 1\n...\n# done\n"), 0);
  EXPECT_EQ(second_document_at("a: |\n  ---\n  text\nb: 2\n"), 0);
  // The fuzzer's input on which LoadAll ran for minutes, taking gigabytes: now refused at once.
  const std::string fuzzed =
      "# One mistake: no charge points at a suburb \xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""\xff""  network: ../../../networks/small\n"
      "  ,hargers: {subur[b2: 4, suburb2: 0}\n"
      "  vehicle_types: {electric: commuter_electric}\n"
      "city: city\n"
      "suburbs:\n"
      "  - name: suburb0\n"
      "    reference: 25\n"
      "    contr   utility: {suburb1: -62.28, cuburb2: -66, city: -53.12}\n"
      "\n";
  EXPECT_THROW(ergopark::scenario::parse_scenario(fuzzed, "fuzzed.yaml"), InputError);
}

TEST(ScenarioErrors, WrongType) {
  expect_one_problem(edited("count: 40", "count: many"), "classes[0].count", 10, "expected a whole number from 1 to 1000000, found 'many'");
  expect_one_problem(edited("beta: 0.9", "beta: high"), "suburbs[0].controller.beta", 6, "expected a number, found 'high'");
  expect_one_problem(edited("reference: 25", "reference: [25]"), "suburbs[0].reference", 5, "expected a number");
}

TEST(ScenarioErrors, OutOfRangeValues) {
  expect_one_problem(edited("count: 40", "count: 0"), "classes[0].count", 10, "expected 1 to 1000000 drivers, found 0");
  expect_one_problem(edited("reference: 25", "reference: -5"), "suburbs[0].reference", 5, "reference >= 0");
  expect_one_problem(edited("reference: 25", "reference: 150"), "suburbs[0].reference", 5,
                     "reference <= the number of drivers 40");
  expect_one_problem(edited("steps: 1}", "steps: 0}"), "suburbs[0].filter.steps", 7, "expected 1 to 500 steps, found 0");
}

TEST(ScenarioErrors, UnstableControllerNeedsAcceptUnstable) {
  const std::string unstable = edited("beta: 0.9", "beta: 1.5");
  expect_one_problem(unstable, "suburbs[0].controller", 6, "spectral radius 1.5");
  const Scenario s = parse_scenario(edited("    reference: 25\n", "    reference: 25\n    accept_unstable: true\n", unstable),
                                    "test.yaml");
  EXPECT_TRUE(s.suburbs[0].accept_unstable);
  EXPECT_FALSE(s.suburbs[0].control.controller.system().is_stable());
  EXPECT_DOUBLE_EQ(s.suburbs[0].control.controller.system().spectral_radius(), 1.5);
}

TEST(ScenarioErrors, ProblemCarriesFileLineColumnAndKey) {
  const auto problems = problems_of(edited("reference: 25", "reference: -5"));
  ASSERT_EQ(problems.size(), 1U);
  // "    reference: -5": the value starts in column 16.
  EXPECT_EQ(problems[0].line, 5);
  EXPECT_EQ(problems[0].column, 16);
  EXPECT_EQ(problems[0].to_string().rfind("test.yaml:5:16: suburbs[0].reference: expected", 0), 0U)
      << problems[0].to_string();
}

TEST(ScenarioErrors, SeveralProblemsAreReportedAtOnce) {
  std::string text = edited("reference: 25", "reference: -5");
  text = edited("steps: 1}", "steps: 0}", text);
  text = edited("count: 40", "count: 0", text);
  const auto problems = problems_of(text);
  ASSERT_EQ(problems.size(), 3U) << describe(problems);
  EXPECT_EQ(problems[0].key, "suburbs[0].reference");
  EXPECT_EQ(problems[0].line, 5);
  EXPECT_EQ(problems[1].key, "suburbs[0].filter.steps");
  EXPECT_EQ(problems[1].line, 7);
  EXPECT_EQ(problems[2].key, "classes[0].count");
  EXPECT_EQ(problems[2].line, 10);
  // what() lists them all, one per line.
  try {
    parse_scenario(text, "test.yaml");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), describe(problems).substr(0, describe(problems).size() - 1));
  }
}

TEST(ScenarioErrors, InvalidYaml) {
  const auto problems = problems_of("name: x\nsuburbs: [\n");
  ASSERT_EQ(problems.size(), 1U);
  EXPECT_NE(problems[0].message.find("not valid YAML"), std::string::npos);
  EXPECT_GT(problems[0].line, 0);
}

TEST(ScenarioErrors, DuplicateNames) {
  const std::string twice = edited("  - name: s1\n    reference: 25\n    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}\n"
                                   "    filter: {type: delay, steps: 1}\n",
                                   "  - name: s1\n    reference: 5\n    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}\n"
                                   "    filter: {type: delay, steps: 1}\n"
                                   "  - name: s1\n    reference: 5\n    controller: {type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}\n"
                                   "    filter: {type: delay, steps: 1}\n");
  const auto problems = problems_of(twice);
  ASSERT_EQ(problems.size(), 1U) << describe(problems);
  EXPECT_EQ(problems[0].key, "suburbs[1].name");
  EXPECT_EQ(problems[0].line, 8);
}

TEST(ScenarioErrors, IncentiveLimits) {
  const Scenario s = parse_scenario(
      edited("    reference: 25\n", "    reference: 25\n    incentive_limits: {min: 0, max: 10}\n"), "test.yaml");
  ASSERT_TRUE(s.suburbs[0].control.controller.limits().has_value());
  EXPECT_EQ(s.suburbs[0].control.controller.limits()->min, 0.0);
  EXPECT_EQ(s.suburbs[0].control.controller.limits()->max, 10.0);
  expect_one_problem(edited("    reference: 25\n", "    reference: 25\n    incentive_limits: {min: 5, max: 1}\n"),
                     "suburbs[0].incentive_limits.max", 6, "max >= min");
}

TEST(ScenarioForms, AttributesWithSharedWeights) {
  const Scenario s = parse_scenario(edited("    utility: {s1: -62.28, city: -53.12}\n",
                                           "    attributes:\n"
                                           "      s1: {time: 45, fare: 4.5}\n"
                                           "      city: {time: 35, fare: 0}\n"
                                           "    weights: {time: -1, fare: -1.444}\n"),
                                    "test.yaml");
  ASSERT_EQ(s.classes[0].attribute_utility.size(), 2U);
  EXPECT_NEAR(s.classes[0].attribute_utility[0], -45.0 - 1.444 * 4.5, 1e-12);
  EXPECT_NEAR(s.classes[0].attribute_utility[1], -35.0, 1e-12);
}

TEST(ScenarioForms, AttributesWithPerLocationWeights) {
  const Scenario s = parse_scenario(edited("    utility: {s1: -62.28, city: -53.12}\n",
                                           "    attributes:\n"
                                           "      s1: {time: 45, fare: 4.5}\n"
                                           "      city: {time: 35, fare: 1}\n"
                                           "    weights: {s1: {time: -1, fare: -2}, city: {time: -0.5, fare: -1}}\n"),
                                    "test.yaml");
  EXPECT_NEAR(s.classes[0].attribute_utility[0], -45.0 - 9.0, 1e-12);
  EXPECT_NEAR(s.classes[0].attribute_utility[1], -17.5 - 1.0, 1e-12);
}

TEST(ScenarioForms, AttributeWithoutAWeightIsReported) {
  expect_one_problem(edited("    utility: {s1: -62.28, city: -53.12}\n",
                            "    attributes:\n"
                            "      s1: {time: 45, fare: 4.5}\n"
                            "      city: {time: 35}\n"
                            "    weights: {time: -1}\n"),
                     "classes[0].weights.fare", 16, "expected a weight for attribute 'fare'");
}

TEST(ScenarioForms, UtilityAndAttributesTogetherAreRefused) {
  const auto problems = problems_of(edited("    utility: {s1: -62.28, city: -53.12}\n",
                                           "    utility: {s1: -62.28, city: -53.12}\n"
                                           "    weights: {time: -1}\n"));
  ASSERT_EQ(problems.size(), 1U) << describe(problems);
  EXPECT_NE(problems[0].message.find("not both"), std::string::npos);
}

TEST(ScenarioForms, PerSuburbIncentiveWeightsAndTastes) {
  const Scenario s = parse_scenario(edited("    incentive_weight: 10\n",
                                           "    incentive_weight: {s1: 7.5}\n"
                                           "    taste: {incentive_weight_sd: 2, bias_sd: 5}\n"),
                                    "test.yaml");
  EXPECT_EQ(s.classes[0].incentive_weight, std::vector<double>{7.5});
  EXPECT_EQ(s.classes[0].taste.incentive_weight_sd, 2.0);
  EXPECT_EQ(s.classes[0].taste.bias_sd, 5.0);
  expect_one_problem(edited("    incentive_weight: 10\n", "    incentive_weight: 10\n    taste: {bias_sd: -1}\n"),
                     "classes[0].taste.bias_sd", 13, "a standard deviation >= 0");
}

TEST(ScenarioForms, OtherControllersAndFilters) {
  const Scenario pi = parse_scenario(
      edited("{type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}", "{type: pi, kp: 0.5, ki: 0.1}"), "test.yaml");
  EXPECT_EQ(pi.suburbs[0].controller_kind, ergopark::scenario::ControllerKind::pi);
  EXPECT_EQ(pi.suburbs[0].control.controller.system().spectral_radius(), 1.0);  // marginal: accepted
  const Scenario ma = parse_scenario(edited("{type: delay, steps: 1}", "{type: moving_average, steps: 4}"), "test.yaml");
  EXPECT_EQ(ma.suburbs[0].filter_kind, ergopark::scenario::FilterKind::moving_average);
  EXPECT_EQ(ma.suburbs[0].control.filter.nstates(), 4U);
  const Scenario ss = parse_scenario(
      edited("{type: delay, steps: 1}", "{type: state_space, A: [[0.5]], B: [[1]], C: [[0.5]], D: 0}"), "test.yaml");
  EXPECT_EQ(ss.suburbs[0].control.filter.A()(0, 0), 0.5);
  EXPECT_EQ(ss.suburbs[0].control.filter.C()(0, 0), 0.5);
  // A filter with D != 0 is refused, and so is an unknown type.
  expect_one_problem(edited("{type: delay, steps: 1}", "{type: state_space, A: [[0.5]], B: [[1]], C: [[1]], D: 1}"),
                     "suburbs[0].filter.D", 7, "strictly proper");
  expect_one_problem(edited("{type: lag, alpha: -0.01, beta: 0.9, kappa: 0.15}", "{type: pid}"),
                     "suburbs[0].controller.type", 6, "expected lag, pi or state_space, found 'pid'");
}

TEST(ScenarioForms, CapacityBoundsTheReference) {
  const Scenario s = parse_scenario(edited("    reference: 25\n", "    reference: 25\n    capacity: 30\n"), "test.yaml");
  ASSERT_TRUE(s.suburbs[0].capacity.has_value());
  EXPECT_EQ(*s.suburbs[0].capacity, 30.0);
  expect_one_problem(edited("    reference: 25\n", "    reference: 25\n    capacity: 20\n"), "suburbs[0].reference", 5,
                     "a reference <= capacity 20");
}

// scenarios/small.yaml (a SUMO plant) with its network by absolute path and `extra` added to its plant.
std::string small_sumo(const std::string& extra) {
  std::ifstream in(ergopark::test_support::source_path("scenarios/small.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  return edited("  network: ../networks/small\n",
                "  network: " + ergopark::test_support::source_path("networks/small").string() + "\n" + extra, text.str());
}

// The 1-based line on which `what` first begins in `text` (so the tests follow the files' comments).
int line_of(const std::string& text, const std::string& what) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(text.find(what)), '\n'));
}

// The line small_sumo's `extra` starts on.
int small_plant_line() { return line_of(small_sumo(""), "  network: ") + 1; }

TEST(ScenarioForms, SumoSearchLimit) {
  EXPECT_FALSE(parse_scenario(small_sumo(""), "test.yaml").sumo->search_limit_s.has_value());
  const Scenario s = parse_scenario(small_sumo("  search_limit_s: 600\n"), "test.yaml");
  ASSERT_TRUE(s.sumo->search_limit_s.has_value());
  EXPECT_EQ(*s.sumo->search_limit_s, 600.0);
  expect_one_problem(small_sumo("  search_limit_s: 0\n"), "plant.search_limit_s", small_plant_line(), "a duration > 0");
}

// The traffic model (micro by default) and what the network's rerouters give meso's own search: small's
// rerouters.add.xml holds them, and a CBD area's searchers try the CBD's areas only.
TEST(ScenarioForms, SumoTrafficModel) {
  const Scenario micro = parse_scenario(small_sumo(""), "test.yaml");
  EXPECT_EQ(micro.sumo->model, ergopark::sumo::TrafficModel::micro);
  const Scenario meso = parse_scenario(small_sumo("  model: meso\n"), "test.yaml");
  EXPECT_EQ(meso.sumo->model, ergopark::sumo::TrafficModel::meso);
  const auto& network = meso.sumo->network;
  ASSERT_EQ(network.rerouter_files.size(), 1U);
  EXPECT_EQ(network.rerouter_files[0].filename(), "rerouters.add.xml");
  EXPECT_EQ(network.search_alternatives.at("pa_cbd_0"), network.parking_areas.at("city"));
  EXPECT_EQ(network.search_alternatives.at("pa_s1"), (std::vector<std::string>{"pa_s1", "pa_s2"}));
  expect_one_problem(small_sumo("  model: nano\n"), "plant.model", small_plant_line(), "expected micro or meso, found 'nano'");
  expect_one_problem(small_sumo("  model: meso\n  persons: true\n"), "plant.persons", small_plant_line() + 1,
                     "persons need model: micro (SUMO 1.15's meso reports no parked cars to walk on from)");
}

TEST(ScenarioForms, SumoPersonsAndBusLines) {
  const Scenario plain = parse_scenario(small_sumo(""), "test.yaml");
  EXPECT_FALSE(plain.sumo->persons);
  EXPECT_TRUE(plain.sumo->bus_lines.empty());
  const Scenario s = parse_scenario(small_sumo("  persons: true\n  bus_lines: {L12: {period_s: 300, capacity: 10}, L21: {capacity: 40}}\n"),
                                    "test.yaml");
  EXPECT_TRUE(s.sumo->persons);
  ASSERT_EQ(s.sumo->bus_lines.size(), 2U);
  EXPECT_EQ(*s.sumo->bus_lines.at("L12").period_s, 300.0);
  EXPECT_EQ(*s.sumo->bus_lines.at("L12").capacity_persons, 10);
  EXPECT_FALSE(s.sumo->bus_lines.at("L21").period_s.has_value());
  EXPECT_EQ(s.sumo->network.bus_stops.size(), 6U);  // layout.json's, where persons wait
  expect_one_problem(small_sumo("  bus_lines: {L99: {capacity: 10}}\n"), "plant.bus_lines.L99", small_plant_line(),
                     "expected a bus line of the network (layout.json bus_lines: L12, L21), found 'L99'");
  expect_one_problem(small_sumo("  bus_lines: {L12: {capacity: 0}}\n"), "plant.bus_lines.L12.capacity", small_plant_line(),
                     "expected 1 to 10000 persons, found 0");
  expect_one_problem(small_sumo("  bus_lines: {L12: {headway: 300}}\n"), "plant.bus_lines.L12.headway", small_plant_line(), "unknown");
}

// plant.meso_days: a micro day-to-day study's first days in meso; nothing else takes it.
TEST(ScenarioForms, SumoMesoDays) {
  EXPECT_EQ(parse_scenario(small_sumo(""), "test.yaml").sumo->meso_days, 0U);
  EXPECT_EQ(parse_scenario(small_sumo("  meso_days: 5\n"), "test.yaml").sumo->meso_days, 5U);
  expect_one_problem(small_sumo("  meso_days: 0\n"), "plant.meso_days", small_plant_line(), "expected 1 to 100000 days, found 0");
  expect_one_problem(small_sumo("  model: meso\n  meso_days: 5\n"), "plant.meso_days", small_plant_line() + 1,
                     "expected model: micro and time_scale: day_to_day");
  expect_one_problem(small_sumo("  meso_days: 5\n  persons: true\n"), "plant.persons", small_plant_line() + 1,
                     "persons need model: micro on every day, no meso_days");
}

// Finite chargers per location with charging stations (layout.json charging_stations); none: unlimited.
TEST(ScenarioForms, SumoChargers) {
  EXPECT_TRUE(parse_scenario(small_sumo(""), "test.yaml").sumo->chargers.empty());
  const Scenario s = parse_scenario(small_sumo("  chargers: {suburb1: 4, suburb2: 2}\n"), "test.yaml");
  EXPECT_EQ(s.sumo->chargers, (std::map<std::string, int>{{"suburb1", 4}, {"suburb2", 2}}));
  EXPECT_EQ(s.sumo->network.charging_stations.at("suburb1"), (std::vector<std::string>{"cs_s1"}));
  expect_one_problem(small_sumo("  chargers: {city: 4}\n"), "plant.chargers.city", small_plant_line(),
                     "expected a location with charging stations (layout.json charging_stations: suburb1, suburb2), found 'city'");
  expect_one_problem(small_sumo("  chargers: {suburb1: 0}\n"), "plant.chargers.suburb1", small_plant_line(), "expected 1 to 10000 chargers, found 0");
  expect_one_problem(small_sumo("  chargers: {suburb1: 2.5}\n"), "plant.chargers.suburb1", small_plant_line(), "expected a whole number from 1 to 10000, found '2.5'");
  expect_one_problem(small_sumo("  model: meso\n  chargers: {suburb1: 4}\n"), "plant.chargers", small_plant_line() + 1,
                     "chargers need model: micro");
}

// Measured attributes (choice/learning.hpp): the attribute's weight and value per location are kept,
// the value as the initial one; only a day-to-day SUMO plant measures them.
const std::string kTimes = "    utility: {s1: -62.28, city: -53.12}\n";
std::string with_measured(const std::string& measured, const std::string& city_attributes = "{time: 35, travel_time_min: 20}") {
  return edited(kTimes, "    attributes:\n"
                        "      s1: {time: 45, travel_time_min: 30}\n"
                        "      city: " + city_attributes + "\n"
                        "    weights: {time: -1, travel_time_min: -0.5}\n"
                        "    measured: " + measured + "\n");
}

TEST(ScenarioForms, MeasuredAttributesNeedASumoPlantAndAreChecked) {
  expect_one_problem(with_measured("{travel_time_min: 0.5}"), "classes[0].measured", 17,
                     "measured attributes need plant: sumo");
  expect_one_problem(with_measured("{fare: 0.5}"), "classes[0].measured.fare", 17, "expected a measured attribute");
  expect_one_problem(with_measured("{travel_time_min: 0}"), "classes[0].measured.travel_time_min", 17,
                     "a smoothing weight in (0, 1]");
  expect_one_problem(with_measured("{travel_time_min: 0.5}", "{time: 35}"), "classes[0].attributes", 14,
                     "expected measured attribute 'travel_time_min' at every location, missing at city");
  expect_one_problem(edited(kTimes, "    utility: {s1: -62.28, city: -53.12}\n    measured: {travel_time_min: 1}\n"),
                     "classes[0].measured", 14, "measured attributes need attributes with weights");
  // An event cannot bring in what the plant does not measure either.
  const std::string learning_event = "events:\n  - step: 5\n    classes:\n      ev: {measured: {travel_time_min: 1}}\n";
  std::string without = with_measured("{travel_time_min: 1}");
  without = edited("    measured: {travel_time_min: 1}\n", "", without) + learning_event;
  expect_one_problem(without, "events", 19, "measured attributes need plant: sumo (the abstract plant measures no trips), found in class ev");
}

TEST(ScenarioForms, SumoMeasuredAttributes) {
  const std::string learn = "    measured: {travel_time_min: 0.5}\n";
  const std::string utility = "    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}\n";
  const std::string attributes = "    attributes: {suburb1: {travel_time_min: 30}, suburb2: {travel_time_min: 40},"
                                 " city: {travel_time_min: 10}}\n    weights: {travel_time_min: -0.5}\n";
  const Scenario s = parse_scenario(edited(utility, attributes + learn, small_sumo("")), "test.yaml");
  ASSERT_EQ(s.classes[0].measured.size(), 1U);
  const ergopark::choice::MeasuredAttribute& m = s.classes[0].measured[0];
  EXPECT_EQ(m.measure, ergopark::choice::Measure::travel_time_min);
  EXPECT_EQ(m.smoothing, 0.5);
  EXPECT_EQ(m.initial, (std::vector<double>{30.0, 40.0, 10.0}));
  EXPECT_EQ(m.weight, (std::vector<double>{-0.5, -0.5, -0.5}));
  EXPECT_EQ(s.classes[0].attribute_utility, (std::vector<double>{-15.0, -20.0, -5.0}));
  EXPECT_TRUE(s.classes[1].measured.empty());
  const auto problems = problems_of(edited(utility, attributes + learn,
                                           edited("time_scale: day_to_day", "time_scale: within_day", small_sumo(""))));
  const auto refused = std::find_if(problems.begin(), problems.end(), [](const Problem& p) { return p.key == "classes[0].measured"; });
  ASSERT_NE(refused, problems.end()) << describe(problems);
  EXPECT_NE(refused->message.find("time_scale: day_to_day"), std::string::npos) << refused->to_string();
}

// charge_kwh: learned from the energy the electric cars took (micro only: meso reports no parked cars).
TEST(ScenarioForms, SumoMeasuredChargeKwh) {
  const std::string utility = "    utility: {suburb1: -62.28, suburb2: -66, city: -53.12}\n";
  const std::string attributes = "    attributes: {suburb1: {charge_kwh: 20}, suburb2: {charge_kwh: 20}, city: {charge_kwh: 0}}\n"
                                 "    weights: {charge_kwh: 0.2}\n    measured: {charge_kwh: 0.5}\n";
  const Scenario s = parse_scenario(edited(utility, attributes, small_sumo("")), "test.yaml");
  ASSERT_EQ(s.classes[0].measured.size(), 1U);
  EXPECT_EQ(s.classes[0].measured[0].measure, ergopark::choice::Measure::charge_kwh);
  EXPECT_EQ(s.classes[0].measured[0].initial, (std::vector<double>{20.0, 20.0, 0.0}));
  EXPECT_EQ(s.classes[0].measured[0].weight, (std::vector<double>{0.2, 0.2, 0.2}));
  const auto problems = problems_of(edited(utility, attributes, small_sumo("  model: meso\n")));
  ASSERT_EQ(problems.size(), 1U) << describe(problems);
  EXPECT_EQ(problems[0].key, "classes[0].measured.charge_kwh");
  EXPECT_NE(problems[0].message.find("charge_kwh needs model: micro"), std::string::npos) << problems[0].to_string();
}

TEST(ScenarioForms, UnknownPlantType) {
  expect_one_problem(edited("city: city\n", "city: city\nplant: {type: magic}\n"), "plant.type", 3,
                     "found 'magic'");
}

}  // namespace

TEST(ScenarioForms, FeedforwardAndFilterStart) {
  const std::string text = read_text(ergopark::test_support::source_path("scenarios/paper.yaml"));
  const std::string first = "kappa: 0.15}\n    filter: {type: delay, steps: 1}\n";
  const Scenario s = parse_scenario(
      edited(first, "kappa: 0.15, feedforward: 5.1}\n    filter: {type: delay, steps: 1, initial: reference}\n", text),
      "test.yaml");
  EXPECT_EQ(s.suburbs[0].control.controller.offset(), 5.1);
  EXPECT_EQ(s.suburbs[1].control.controller.offset(), 0.0);
  EXPECT_EQ(s.suburbs[0].control.filter_start, ergopark::loop::FilterStart::reference);
  EXPECT_EQ(s.suburbs[1].control.filter_start, ergopark::loop::FilterStart::zero);
  const std::string full = edited(first, "kappa: 0.15}\n    filter: {type: delay, steps: 1, initial: full}\n", text);
  expect_one_problem(full, "suburbs[0].filter.initial", line_of(full, "initial: full"), "expected zero or reference");
}

TEST(ScenarioForms, CommittedFeedbackIsWithinDayOnly) {
  EXPECT_EQ(parse_scenario(small_sumo(""), "test.yaml").sumo->feedback, ergopark::sumo::Feedback::occupancy);
  expect_one_problem(small_sumo("  feedback: committed\n"), "plant.feedback", small_plant_line(), "within_day only");
  expect_one_problem(small_sumo("  feedback: bookings\n"), "plant.feedback", small_plant_line(), "expected occupancy or committed");
  const Scenario s = parse_scenario(
      edited("  time_scale: day_to_day\n", "  time_scale: within_day\n", small_sumo("  feedback: committed\n")), "test.yaml");
  EXPECT_EQ(s.sumo->feedback, ergopark::sumo::Feedback::committed);
}
