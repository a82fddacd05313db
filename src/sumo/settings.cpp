#include "sumo/settings.hpp"

#include "io/count.hpp"
#include "io/input_file.hpp"
#include "sumo/loaded_files.hpp"
#include "sumo/xml_tags.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <utility>
#include <sstream>
#include <stdexcept>

namespace ergopark::sumo {

namespace {

// The id attributes of every <tag ...> element in an XML text.
std::set<std::string> element_ids(const std::string& text, const std::string& tag) {
  std::set<std::string> ids;
  for (const std::string& element : tags_of(text, tag))
    if (std::string id = attribute_of(element, "id"); !id.empty()) ids.insert(std::move(id));
  return ids;
}

// Whether a passenger car may use a lane: netconvert writes its permissions as allow or disallow lists.
bool cars_may_use(const std::string& lane_tag) {
  const auto lists = [](const std::string& list, const char* word) {
    return (" " + list + " ").find(std::string(" ") + word + " ") != std::string::npos;
  };
  const std::string allow = attribute_of(lane_tag, "allow"), disallow = attribute_of(lane_tag, "disallow");
  if (!allow.empty()) return lists(allow, "passenger") || lists(allow, "all");
  return !lists(disallow, "passenger") && !lists(disallow, "all");
}

// For each edge, the edges a passenger car can enter it from (connections between lanes cars may use),
// the graph SUMO's router searches for a car.
std::map<std::string, std::vector<std::string>> car_predecessors(const std::string& net_text) {
  std::set<std::string> car_lanes;
  for (const auto& lane : tags_of(net_text, "lane"))
    if (cars_may_use(lane)) car_lanes.insert(attribute_of(lane, "id"));
  std::map<std::string, std::vector<std::string>> before;
  for (const auto& c : tags_of(net_text, "connection")) {
    const std::string from = attribute_of(c, "from"), to = attribute_of(c, "to");
    if (!from.empty() && from[0] != ':' && car_lanes.count(from + "_" + attribute_of(c, "fromLane")) &&
        car_lanes.count(to + "_" + attribute_of(c, "toLane")))
      before[to].push_back(from);
  }
  return before;
}

// Every edge from which a car can drive to `target` (reverse breadth-first search).
std::set<std::string> reaching(const std::string& target, const std::map<std::string, std::vector<std::string>>& before) {
  std::set<std::string> seen{target};
  std::vector<std::string> todo{target};
  while (!todo.empty()) {
    const std::string edge = todo.back();
    todo.pop_back();
    if (const auto it = before.find(edge); it != before.end())
      for (const auto& e : it->second)
        if (seen.insert(e).second) todo.push_back(e);
  }
  return seen;
}

std::string join(const std::vector<std::string>& problems) {
  std::string text;
  for (const auto& p : problems) text += (text.empty() ? "" : "; ") + p;
  return text;
}

// Each <parkingArea> (or <rerouter>) of an additional file, by ID: its opening tag and the opening tags of
// its children up to the closing tag (a plain scan, as xml_tags' tags_of).
std::map<std::string, std::pair<std::string, std::vector<std::string>>> elements(const std::string& text,
                                                                                 const std::string& tag,
                                                                                 const std::string& child) {
  std::map<std::string, std::pair<std::string, std::vector<std::string>>> found;
  for (std::size_t at = text.find("<" + tag + " "); at != std::string::npos; at = text.find("<" + tag + " ", at + 1)) {
    const std::size_t tag_end = text.find('>', at);
    if (tag_end == std::string::npos) break;
    auto& [opening, children] = found[attribute_of(text.substr(at, tag_end - at), "id")];
    opening = text.substr(at, tag_end - at);
    if (opening.back() == '/') continue;
    const std::size_t close = text.find("</" + tag + ">", tag_end);
    for (std::size_t c = text.find("<" + child, tag_end); c < close; c = text.find("<" + child, c + 1))
      children.push_back(text.substr(c, text.find('>', c) - c));
  }
  return found;
}

// The capacity SUMO gives each <parkingArea> of an additional file: roadsideCapacity plus its <space> children.
std::map<std::string, int> parking_capacities(const std::filesystem::path& file) {
  std::map<std::string, int> capacities;
  for (const auto& [id, element] : elements(io::read_input(file), "parkingArea", "space")) {
    const std::string roadside = attribute_of(element.first, "roadsideCapacity");
    capacities[id] = (roadside.empty() ? 0 : std::atoi(roadside.c_str())) + static_cast<int>(element.second.size());
  }
  return capacities;
}

// A <rerouter> of an additional file: the edges it acts on and the parking areas it offers, in order.
struct Rerouter {
  std::string id;
  std::set<std::string> edges;
  std::vector<std::string> alternatives;
};

std::vector<Rerouter> rerouters_in(const std::filesystem::path& file) {
  std::vector<Rerouter> rerouters;
  for (const auto& [id, element] : elements(io::read_input(file), "rerouter", "parkingAreaReroute")) {
    Rerouter& r = rerouters.emplace_back(Rerouter{id, {}, {}});
    std::istringstream edges(attribute_of(element.first, "edges"));
    for (std::string edge; edges >> edge;) r.edges.insert(edge);
    for (const auto& alternative : element.second) r.alternatives.push_back(attribute_of(alternative, "id"));
  }
  return rerouters;
}

// A rerouter may send searchers only to areas of a location (elsewhere ergopark does not count them; a
// scenario's own rerouters list the nearest areas, mostly outside ergopark's locations), and only to its
// own location's (that of the areas on its edges) but for a suburb's fallback to other suburbs: a City
// searcher sent to a suburb, or a suburb's to the City, would be counted where it did not choose to go.
void check_rerouter(const std::filesystem::path& file, const Rerouter& rerouter,
                    const std::map<std::string, std::string>& location_of,
                    const std::map<std::string, std::set<std::string>>& locations_on_edge, const std::string& city,
                    std::vector<std::string>& problems) {
  std::set<std::string> own;
  for (const auto& edge : rerouter.edges)
    if (const auto it = locations_on_edge.find(edge); it != locations_on_edge.end()) own.insert(it->second.begin(), it->second.end());
  std::vector<std::string> outside, leaving;
  for (const auto& alternative : rerouter.alternatives) {
    const auto it = location_of.find(alternative);
    if (it == location_of.end()) outside.push_back(alternative);
    else if (!own.empty() && !own.count(it->second) && (own.count(city) || it->second == city))
      leaving.push_back("'" + it->first + "' of " + it->second);
  }
  const std::string where = file.string() + ": rerouter '" + rerouter.id + "' ";
  if (!outside.empty())
    problems.push_back(where + "sends searchers to " + std::to_string(outside.size()) +
                       " parking areas of no location (first '" + outside.front() +
                       "'; expected only areas that layout.json's locations name)");
  if (!leaving.empty()) {
    std::string named;
    for (const auto& l : own) named += (named.empty() ? "" : ", ") + l;
    problems.push_back(where + "of " + named + " sends searchers out of its location to " +
                       std::to_string(leaving.size()) + " parking areas (first " + leaving.front() + "; expected " +
                       (own.count(city) ? "only " + city + "'s areas" : "its own areas, then other suburbs'") + ")");
  }
}

// Reads every rerouter once: checks it (problems) and fills layout.rerouter_files and
// layout.search_alternatives (settings.hpp: a rerouter acts on the parking areas that lie on its edges).
void read_rerouters(NetworkLayout& layout, const std::map<std::string, std::string>& location_of,
                    const std::map<std::string, std::string>& edge_of_area, const std::string& city,
                    std::vector<std::string>& problems) {
  std::map<std::string, std::set<std::string>> locations_on_edge;
  for (const auto& [area, edge] : edge_of_area)
    if (const auto l = location_of.find(area); l != location_of.end()) locations_on_edge[edge].insert(l->second);
  for (const auto& file : layout.additional_files) {
    const std::vector<Rerouter> rerouters = rerouters_in(file);
    if (rerouters.empty()) continue;
    layout.rerouter_files.push_back(file);
    for (const Rerouter& rerouter : rerouters) {
      check_rerouter(file, rerouter, location_of, locations_on_edge, city, problems);
      for (const auto& [area, edge] : edge_of_area)
        if (rerouter.edges.count(edge)) layout.search_alternatives[area] = rerouter.alternatives;
    }
  }
}

}  // namespace


TrafficModel model_on_day(const SumoSettings& settings, std::size_t day) {
  return day < settings.meso_days ? TrafficModel::meso : settings.model;
}

double period_starting_at(const SumoSettings& s, double time_s) {
  return std::ceil((time_s - s.peak_start_s) / s.control_period_s - 1e-9);
}

std::size_t periods_per_day(const SumoSettings& s) {
  return static_cast<std::size_t>(period_starting_at(s, s.day_end_s));
}

std::optional<std::string> insertion_warning(const SumoSettings& s, std::size_t drivers) {
  const auto& lanes = s.network.origin_lanes;
  if (lanes.empty() || drivers == 0) return std::nullopt;
  // A triangular profile peaks at twice the mean rate, half-way through the peak.
  const double peak_per_hour =
      (s.profile == DepartureProfile::triangular ? 2.0 : 1.0) * static_cast<double>(drivers) / s.peak_duration_s * 3600.0;
  const double per_home = peak_per_hour / static_cast<double>(lanes.size());
  const int fewest = std::max(1, *std::min_element(lanes.begin(), lanes.end()));
  if (per_home / fewest <= kInsertionsPerLaneHour) return std::nullopt;
  return fmt::format("the homes cannot absorb the peak's departures: {:.0f} commuters/h at the peak over {} home edges "
                     "is {:.0f}/h per home, {:.0f}/h per lane on the narrowest ({} lane{}), where a lane inserts about "
                     "{:.0f}/h; commuters will wait to depart (metric.depart_delay_min): add homes or lengthen the peak",
                     peak_per_hour, lanes.size(), per_home, per_home / fewest, fewest, fewest == 1 ? "" : "s",
                     kInsertionsPerLaneHour);
}

NetworkLayout load_network_layout(const std::filesystem::path& directory, const std::string& city) {
  namespace fs = std::filesystem;
  const fs::path layout_file = directory / "layout.json";
  std::string text;
  try {
    text = io::read_input(layout_file);
  } catch (const io::InputFileError& e) {
    if (e.cannot_open())
      throw std::runtime_error(layout_file.string() + ": cannot read the network layout (does it exist?)");
    throw;
  }
  NetworkLayout layout;
  layout.directory = directory;
  // Messages name the key, not nlohmann's "[json.exception.out_of_range.403] ...".
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(layout_file.string() + ": not valid JSON");
  const auto read = [&](const char* key, auto& value, const char* expected, bool required = true) {
    if (!j.contains(key)) {
      if (required) throw std::runtime_error(layout_file.string() + ": " + key + ": missing (required)");
      return;
    }
    try {
      j.at(key).get_to(value);
    } catch (const nlohmann::json::exception&) {
      throw std::runtime_error(layout_file.string() + ": " + key + ": expected " + expected);
    }
  };
  // Where the files are, relative to the folder; without the keys, the bundled networks' fixed names.
  std::string net = directory.filename().string() + ".net.xml", vehicle_types = "../vtypes.add.xml",
              parking = "parking.add.xml";
  std::vector<std::string> additional{"rerouters.add.xml"}, routes{"buses.rou.xml"};
  read("net", net, "a file name (the SUMO net, relative to the folder)", false);
  read("vehicle_types", vehicle_types, "a file name (an additional file with the vTypes)", false);
  read("parking", parking, "a file name (the additional file with the parkingAreas)", false);
  read("additional", additional, "a list of file names (additional files loaded after the parking areas)", false);
  read("routes", routes, "a list of file names (route files: background traffic, may be empty)", false);
  read("locations", layout.parking_areas, "a map from location to a list of parking area ids");
  // Read as JSON numbers and checked here: a converted 250.7 or 2^32 + 1 would become 250 or 1 spaces.
  std::map<std::string, nlohmann::json> capacities;
  read("capacities", capacities, "a map from parking area id to a whole number of spaces");
  read("origins", layout.origins, "a list of edge ids");
  read("cbd_edges", layout.cbd_edges, "a list of edge ids");
  std::map<std::string, std::vector<std::string>> bus_stops;
  read("bus_stops", bus_stops, "a map from location to a list of busStop ids", false);
  for (const auto& [location, stops] : bus_stops) layout.bus_stops.insert(layout.bus_stops.end(), stops.begin(), stops.end());
  read("bus_lines", layout.bus_lines, "a list of public transport lines (the line attribute of the buses)", false);
  read("charging_stations", layout.charging_stations, "a map from location to a list of chargingStation ids", false);
  // Every problem at once, on one line: a run would crash on an empty list (no origin to draw a home
  // from, no area to park in) or count an area listed twice for neither location correctly.
  std::vector<std::string> problems;
  for (const auto& [area, capacity] : capacities) {
    std::uint64_t spaces = 0;
    if (const std::string problem = io::count_problem(capacity.dump(), io::kAreaSpaces, spaces); problem.empty())
      layout.capacities[area] = static_cast<int>(spaces);
    else
      problems.push_back("capacities." + area + ": " + problem);
  }
  // A line's ID names stats.csv columns (bus_load_max.LINE): refused rather than quoted there, as the
  // scenario's names are (letters, digits, '_', '-').
  const auto breaks_csv = [](unsigned char c) { return c == ',' || c == '"' || c < 0x20 || c == 0x7f; };
  for (std::string line : layout.bus_lines)
    if (line.empty() || std::any_of(line.begin(), line.end(), breaks_csv)) {
      std::replace_if(line.begin(), line.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }, '?');  // one line
      problems.push_back("bus_lines: expected a line ID without commas, quotes or control characters (it names "
                         "stats.csv columns), found '" + line + "'");
    }
  if (layout.origins.empty()) problems.push_back("origins: expected at least one edge where commuters start, found none");
  std::map<std::string, std::string> location_of;
  for (const auto& [location, areas] : layout.parking_areas) {
    if (areas.empty()) problems.push_back("locations." + location + ": expected at least one parking area, found none");
    for (const auto& area : areas) {
      if (!capacities.count(area))
        problems.push_back("capacities: no entry for parking area '" + area + "' of " + location);
      if (const auto [it, fresh] = location_of.emplace(area, location); !fresh)
        problems.push_back("locations." + location + ": parking area '" + area + "' is already listed under " + it->second);
    }
  }
  const auto in_folder = [&directory](const std::string& file) { return (directory / file).lexically_normal(); };
  layout.net_file = in_folder(net);
  layout.parking_file = in_folder(parking);
  layout.additional_files = {in_folder(vehicle_types), layout.parking_file};
  for (const auto& file : additional) layout.additional_files.push_back(in_folder(file));
  for (const auto& file : routes) layout.route_files.push_back(in_folder(file));
  std::vector<fs::path> files = layout.additional_files;
  files.insert(files.end(), layout.route_files.begin(), layout.route_files.end());
  files.push_back(layout.net_file);
  // SUMO opens these itself: each must be a regular file, as ergopark's own reads check.
  for (const auto& file : files) {
    try {
      io::check_input(file);
    } catch (const io::InputFileError& e) {
      problems.push_back(e.cannot_open() ? file.string() + ": missing (layout.json names it, or its default)"
                                         : std::string(e.what()));
    }
  }
  if (!problems.empty()) throw std::runtime_error(layout_file.string() + ": " + join(problems));
  // Nothing SUMO loads may make it write outside --out (loaded_files.hpp).
  for (const auto& file : files)
    if (file != layout.net_file)
      for (std::string& problem : loaded_file_problems(file)) problems.push_back(std::move(problem));
  if (!problems.empty()) throw std::runtime_error(layout_file.string() + ": " + join(problems));
  // Every ID that layout.json names must exist in SUMO's files, with the capacity SUMO will give it.
  const std::map<std::string, int> areas = parking_capacities(layout.parking_file);
  for (const auto& [area, capacity] : layout.capacities) {
    const auto it = areas.find(area);
    if (it == areas.end())
      problems.push_back("parking area '" + area + "' is not defined in " + layout.parking_file.string());
    else if (it->second != capacity)
      problems.push_back("capacities." + area + ": " + std::to_string(capacity) + " spaces, but " +
                         layout.parking_file.string() + " gives it " + std::to_string(it->second));
  }
  const auto parking_tags = elements(io::read_input(layout.parking_file), "parkingArea", "space");
  std::map<std::string, std::string> edge_of_area;
  for (const auto& [area, capacity] : layout.capacities)
    if (const auto it = parking_tags.find(area); it != parking_tags.end()) {
      const std::string lane = attribute_of(it->second.first, "lane");
      edge_of_area[area] = lane.substr(0, lane.rfind('_'));
    }
  read_rerouters(layout, location_of, edge_of_area, city, problems);
  const std::string net_text = io::read_input(layout.net_file);
  const std::set<std::string> edges = element_ids(net_text, "edge");
  const std::set<std::string> lanes = element_ids(net_text, "lane");
  for (const auto& origin : layout.origins) {
    int n = 0;
    while (lanes.count(origin + "_" + std::to_string(n))) ++n;
    layout.origin_lanes.push_back(n);
  }
  for (const auto* list : {&layout.origins, &layout.cbd_edges})
    for (const auto& edge : *list)
      if (!edges.count(edge))
        problems.push_back((list == &layout.origins ? "origins: edge '" : "cbd_edges: edge '") + edge + "' is not in " +
                           layout.net_file.string());
  if (!problems.empty()) throw std::runtime_error(layout_file.string() + ": " + join(problems));
  // A run stops at the first (home, area) pair without a route; name every one now.
  const auto before = car_predecessors(net_text);
  std::map<std::string, std::vector<std::string>> unreachable;  // home -> areas
  for (const auto& [area, edge] : edge_of_area) {
    const std::set<std::string> from = reaching(edge, before);
    for (const auto& home : layout.origins)
      if (!from.count(home)) unreachable[home].push_back(area);
  }
  for (const auto& [home, cut_off] : unreachable)
    for (const auto& area : cut_off)
      problems.push_back("origins: no route from origin edge '" + home + "' to parking area '" + area + "' for cars in " +
                         layout.net_file.string() + " (expected every home to reach every area)");
  if (!problems.empty()) throw std::runtime_error(layout_file.string() + ": " + join(problems));
  return layout;
}

}  // namespace ergopark::sumo
