// A scenario's bus service written into a network's route file (sumo/bus_service.hpp), on the bundled
// networks/small files, and the tag edits it is made of (sumo/xml_tags.hpp).
#include "io/input_file.hpp"
#include "sumo/bus_service.hpp"
#include "sumo/xml_tags.hpp"
#include "support/test_support.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ergopark {
namespace {

using sumo::attribute_of;
using sumo::tags_of;

TEST(XmlTags, AttributesAreReplacedOrAddedAndNothingElseMoves) {
  EXPECT_EQ(sumo::with_attribute(R"(<flow id="a" period="600">)", "period", "300"), R"(<flow id="a" period="300">)");
  EXPECT_EQ(sumo::with_attribute(R"(<vType id="bus"/>)", "personCapacity", "10"), R"(<vType id="bus" personCapacity="10"/>)");
  // "id" is a whole attribute name: a vType's "typeid"-like neighbours are left alone.
  EXPECT_EQ(sumo::with_attribute(R"(<x lineid="1" id="2"/>)", "id", "3"), R"(<x lineid="1" id="3"/>)");
  EXPECT_EQ(attribute_of(R"(<x lineid="1" id="2"/>)", "id"), "2");
  EXPECT_EQ(attribute_of(R"(<x id="2"/>)", "line"), "");
  const std::string xml = "<a>\n  <b id=\"1\"/>  <!-- kept -->\n  <b id=\"2\">\n</a>\n";
  EXPECT_EQ(sumo::edit_tags(xml, "b", [](std::string tag) { return sumo::with_attribute(tag, "id", "x" + attribute_of(tag, "id")); }),
            "<a>\n  <b id=\"x1\"/>  <!-- kept -->\n  <b id=\"x2\">\n</a>\n");
}

TEST(BusService, PeriodAndCapacityPerLine) {
  const std::string routes = io::read_input(test_support::source_path("networks/small/buses.rou.xml"));
  const std::string types = io::read_input(test_support::source_path("networks/vtypes.add.xml"));
  std::map<std::string, sumo::BusService> lines;
  lines["L12"] = {300.0, 10};
  lines["L21"] = {std::nullopt, 40};
  const std::string out = sumo::with_bus_service(routes, types, lines);
  const auto flows = tags_of(out, "flow");
  ASSERT_EQ(flows.size(), 2U);
  EXPECT_EQ(attribute_of(flows[0], "line"), "L12");
  EXPECT_EQ(attribute_of(flows[0], "period"), "300");
  EXPECT_EQ(attribute_of(flows[0], "type"), "bus_L12");
  EXPECT_EQ(attribute_of(flows[1], "period"), "600");  // the network's own, not set by the scenario
  EXPECT_EQ(attribute_of(flows[1], "type"), "bus_L21");
  const auto vtypes = tags_of(out, "vType");
  ASSERT_EQ(vtypes.size(), 2U);
  for (const auto& [id, capacity] : {std::pair{"bus_L12", "10"}, std::pair{"bus_L21", "40"}}) {
    const auto it = std::find_if(vtypes.begin(), vtypes.end(), [&](const std::string& t) { return attribute_of(t, "id") == id; });
    ASSERT_NE(it, vtypes.end()) << id;
    EXPECT_EQ(attribute_of(*it, "personCapacity"), capacity);
    EXPECT_EQ(attribute_of(*it, "vClass"), "bus");  // the rest of the bus type as the network has it
    EXPECT_EQ(attribute_of(*it, "length"), "12");
  }
  // The stops and routes stay as they were.
  EXPECT_EQ(tags_of(out, "stop"), tags_of(routes, "stop"));
  EXPECT_EQ(tags_of(out, "route"), tags_of(routes, "route"));
  // A line alone with a period keeps its type.
  const std::string period_only = sumo::with_bus_service(routes, types, {{"L21", {900.0, std::nullopt}}});
  EXPECT_EQ(attribute_of(tags_of(period_only, "flow")[1], "type"), "bus");
  EXPECT_TRUE(tags_of(period_only, "vType").empty());
}

TEST(BusService, UnknownLineOrTypeIsNamed) {
  const std::string routes = io::read_input(test_support::source_path("networks/small/buses.rou.xml"));
  try {
    sumo::with_bus_service(routes, "<additional/>", {{"L12", {std::nullopt, 10}}});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bus_lines.L12: its buses' vType 'bus'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(sumo::with_bus_service(routes, "<additional/>", {{"L99", {300.0, std::nullopt}}}), std::runtime_error);
}

}  // namespace
}  // namespace ergopark
