// Rewriting a scenario's text in place (scenario/rewrite.hpp): only what is replaced changes.
#include "scenario/input_error.hpp"
#include "scenario/rewrite.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ergopark::scenario {
namespace {

const std::string kText = R"(# A comment that must survive.
name: t
city: city
suburbs:
  - name: a    # block style
    reference: 25
    controller:
      type: lag   # the paper's
      alpha: -0.01
      beta: 0.9
      kappa: 0.15

    filter: {type: delay, steps: 1}
  - {name: b, reference: 35, controller: {type: pi, kp: 1, ki: {x: 1}}, filter: {type: delay, steps: 2}}
classes: []
)";

std::string replaced(std::size_t j, const YAML::Node&) { return j == 0 ? "{type: A}" : "{type: B}"; }

TEST(Rewrite, ReplacesBlockAndFlowValuesAndKeepsEverythingElse) {
  const std::string out = with_suburb_values(kText, "t.yaml", "controller", replaced);
  EXPECT_EQ(out, R"(# A comment that must survive.
name: t
city: city
suburbs:
  - name: a    # block style
    reference: 25
    controller: {type: A}

    filter: {type: delay, steps: 1}
  - {name: b, reference: 35, controller: {type: B}, filter: {type: delay, steps: 2}}
classes: []
)");
}

TEST(Rewrite, EditsAFilterThroughItsNode) {
  const std::string out = with_suburb_values(kText, "t.yaml", "filter", [](std::size_t, const YAML::Node& f) {
    YAML::Node g = YAML::Clone(f);
    g["initial"] = "reference";
    return flow_yaml(g);
  });
  EXPECT_NE(out.find("    filter: {type: delay, steps: 1, initial: reference}\n"), std::string::npos) << out;
  EXPECT_NE(out.find("filter: {type: delay, steps: 2, initial: reference}}"), std::string::npos) << out;
}

TEST(Rewrite, DesignCommentGoesBeforeSuburbsAndReplacesAnEarlierOne) {
  const std::string once = with_design_comment(kText, "t.yaml", "# design 1\n");
  EXPECT_NE(once.find(std::string("city: city\n") + kTunedBegin + "\n# design 1\n" + kTunedEnd + "\nsuburbs:"),
            std::string::npos)
      << once;
  const std::string twice = with_design_comment(once, "t.yaml", "# design 2");
  EXPECT_EQ(twice.find("design 1"), std::string::npos);
  EXPECT_EQ(twice.size(), once.size());
}

TEST(Rewrite, ScalarsAreQuotedAndMissingKeysLeaveTheTextAlone) {
  const std::string text = "plant:\n  type: sumo\n  network: ../networks/small  # here\nname: x\n";
  EXPECT_EQ(with_scalar(text, "t.yaml", {"plant", "network"}, "../../n"),
            "plant:\n  type: sumo\n  network: \"../../n\"  # here\nname: x\n");
  EXPECT_EQ(with_scalar(text, "t.yaml", {"plant", "nowhere"}, "x"), text);
}

TEST(Rewrite, ASuburbWithoutTheKeyIsAnInputError) {
  EXPECT_THROW(with_suburb_values("suburbs:\n  - {name: a}\n", "t.yaml", "controller", replaced), InputError);
  EXPECT_THROW(with_design_comment("name: x\n", "t.yaml", "# c"), InputError);
}

}  // namespace
}  // namespace ergopark::scenario
