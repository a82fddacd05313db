// `check`'s routing of every home to every parking area, in the SUMO plant library (it needs SUMO).
#include "sumo/plant_factory.hpp"
#include "sumo/traffic.hpp"

#include <map>
#include <string>
#include <vector>

namespace ergopark::sumo {
namespace {

std::vector<UnreachablePair> find_unreachable_pairs(const SumoSettings& settings) {
  const NetworkLayout& n = settings.network;
  std::string additional;
  for (const auto& f : n.additional_files) additional += (additional.empty() ? "" : ",") + f.string();
  // The network and its parking areas are all routing needs; no demand, no outputs.
  const std::unique_ptr<Traffic> traffic = make_libsumo_traffic();
  traffic->begin({"-n", n.net_file.string(), "-a", additional, "--no-step-log", "true", "--no-warnings", "true",
                  "--duration-log.disable", "true"});
  std::map<std::string, std::vector<std::string>> unreachable_from;  // area edge -> origins, each routed once
  std::vector<UnreachablePair> pairs;
  for (const auto& [location, areas] : n.parking_areas)
    for (const auto& area : areas) {
      const std::string edge = traffic->parking_area_edge(area);
      auto [origins, fresh] = unreachable_from.try_emplace(edge);
      if (fresh)
        for (const auto& origin : n.origins)
          if (traffic->route(origin, edge).empty()) origins->second.push_back(origin);
      for (const auto& origin : origins->second) pairs.push_back({origin, area, edge});
    }
  traffic->end();
  return pairs;
}

}  // namespace
}  // namespace ergopark::sumo

// The entry point plant_factory.cpp looks up for unreachable_pairs.
extern "C" void ergopark_unreachable_pairs(const ergopark::sumo::SumoSettings* settings,
                                           std::vector<ergopark::sumo::UnreachablePair>* pairs) {
  *pairs = ergopark::sumo::find_unreachable_pairs(*settings);
}
