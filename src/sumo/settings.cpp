#include "sumo/settings.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>

namespace ergopark::sumo {

NetworkLayout load_network_layout(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  const fs::path layout_file = directory / "layout.json";
  std::ifstream in(layout_file);
  if (!in) throw std::runtime_error(layout_file.string() + ": cannot read the network layout (does it exist?)");
  NetworkLayout layout;
  layout.directory = directory;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    layout.parking_areas = j.at("locations").get<std::map<std::string, std::vector<std::string>>>();
    layout.capacities = j.at("capacities").get<std::map<std::string, int>>();
    layout.origins = j.at("origins").get<std::vector<std::string>>();
    layout.cbd_edges = j.at("cbd_edges").get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(layout_file.string() + ": " + e.what());
  }
  for (const auto& [location, areas] : layout.parking_areas)
    for (const auto& area : areas)
      if (!layout.capacities.count(area))
        throw std::runtime_error(layout_file.string() + ": capacities: no entry for parking area '" + area + "' of " + location);
  const std::string name = directory.filename().string();
  layout.net_file = directory / (name + ".net.xml");
  layout.additional_files = {directory.parent_path() / "vtypes.add.xml", directory / "parking.add.xml",
                             directory / "rerouters.add.xml"};
  layout.route_files = {directory / "buses.rou.xml"};
  for (const auto& file : {layout.net_file, layout.additional_files[0], layout.additional_files[1],
                           layout.additional_files[2], layout.route_files[0]})
    if (!fs::exists(file)) throw std::runtime_error(file.string() + ": missing from the network folder");
  return layout;
}

}  // namespace ergopark::sumo
