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
  const std::string once = with_comment_block(kText, "t.yaml", kDesignBlock, "# design 1\n");
  EXPECT_NE(once.find(std::string("city: city\n") + kDesignBlock.begin + "\n# design 1\n" + kDesignBlock.end + "\nsuburbs:"),
            std::string::npos)
      << once;
  const std::string twice = with_comment_block(once, "t.yaml", kDesignBlock, "# design 2");
  EXPECT_EQ(twice.find("design 1"), std::string::npos);
  EXPECT_EQ(twice.size(), once.size());
}

TEST(Rewrite, ScalarsAreQuotedAndMissingKeysLeaveTheTextAlone) {
  const std::string text = "plant:\n  type: sumo\n  network: ../networks/small  # here\nname: x\n";
  EXPECT_EQ(with_scalar(text, "t.yaml", {"plant", "network"}, "../../n"),
            "plant:\n  type: sumo\n  network: \"../../n\"  # here\nname: x\n");
  EXPECT_EQ(with_scalar(text, "t.yaml", {"plant", "nowhere"}, "x"), text);
}

// Whole list items (`estimate --scenario` rewrites classes): block or flow, written at the item's
// indentation; the items not replaced, comments between items and the rest stay.
TEST(Rewrite, ReplacesListItemsInBlockOrFlowStyle) {
  const std::string text = "suburbs:\n  - name: a    # block style\n    reference: 25\n    # about b\n"
                           "  - {name: b, reference: 35}  # flow\n  - {name: c}\ncity: x\n";
  const auto edit = [](std::size_t i, const YAML::Node& item) -> std::optional<std::string> {
    if (i == 2) return std::nullopt;
    return "name: " + item["name"].as<std::string>() + "\nreference: 1\n";
  };
  EXPECT_EQ(with_list_items(text, "t.yaml", "suburbs", edit),
            "suburbs:\n  - name: a\n    reference: 1\n    # about b\n  - name: b\n    reference: 1  # flow\n"
            "  - {name: c}\ncity: x\n");
  EXPECT_THROW(with_list_items("name: x\n", "t.yaml", "classes", edit), InputError);
}

TEST(Rewrite, ATopLevelScalarIsReplacedOrAdded) {
  EXPECT_EQ(with_top_level_scalar("a: 1\nb: 2\n", "t.yaml", "c", "x", "b"), "a: 1\nc: \"x\"\nb: 2\n");
  EXPECT_EQ(with_top_level_scalar("c: y  # unit\nb: 2\n", "t.yaml", "c", "x", "b"), "c: \"x\"  # unit\nb: 2\n");
}

TEST(Rewrite, ASuburbWithoutTheKeyIsAnInputError) {
  EXPECT_THROW(with_suburb_values("suburbs:\n  - {name: a}\n", "t.yaml", "controller", replaced), InputError);
  EXPECT_THROW(with_comment_block("name: x\n", "t.yaml", kDesignBlock, "# c"), InputError);
}

}  // namespace
}  // namespace ergopark::scenario
