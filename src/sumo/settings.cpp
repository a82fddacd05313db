#include "sumo/settings.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>

namespace ergopark::sumo {
namespace {

// The id attributes of every <tag ...> element in an XML file (a plain scan: SUMO's files put the id
// first, as netconvert and our builder write them).
std::set<std::string> element_ids(const std::filesystem::path& file, const std::string& tag) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::set<std::string> ids;
  const std::string open = "<" + tag + " ";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t id = text.find("id=\"", at);
    const std::size_t end = id == std::string::npos ? id : text.find('"', id + 4);
    if (end != std::string::npos && id < text.find('>', at)) ids.insert(text.substr(id + 4, end - id - 4));
  }
  return ids;
}

}  // namespace

std::vector<std::string> metric_names() {
  return {"vehicle_hours", "time_loss_h", "mean_trip_min", "cbd_vehicle_km", "cbd_mean_speed_kmh",
          "cbd_halting",   "cbd_parked",  "search_time_h", "overflows",      "failed_parkings",
          "teleports",     "co2_kg",      "fuel_l",        "incentive_paid"};
}

std::size_t periods_per_day(const SumoSettings& s) {
  return static_cast<std::size_t>(std::ceil((s.day_end_s - s.peak_start_s) / s.control_period_s - 1e-9));
}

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
  // Every ID that layout.json names must exist in SUMO's files.
  const std::set<std::string> areas = element_ids(layout.additional_files[1], "parkingArea");
  for (const auto& [area, capacity] : layout.capacities)
    if (!areas.count(area))
      throw std::runtime_error(layout_file.string() + ": parking area '" + area + "' is not defined in " +
                               layout.additional_files[1].string());
  const std::set<std::string> edges = element_ids(layout.net_file, "edge");
  for (const auto* list : {&layout.origins, &layout.cbd_edges})
    for (const auto& edge : *list)
      if (!edges.count(edge))
        throw std::runtime_error(layout_file.string() + ": edge '" + edge + "' is not in " + layout.net_file.string());
  return layout;
}

}  // namespace ergopark::sumo
