#include "sumo/sumo_plant.hpp"

#include "io/atomic_write.hpp"
#include "io/input_file.hpp"
#include "loop/interrupt.hpp"
#include "sumo/bus_service.hpp"
#include "sumo/plant_factory.hpp"
#include "sumo/xml_tags.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <stdlib.h>  // mkdtemp

#include <utility>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace ergopark::sumo {
namespace {

std::string join(const std::vector<std::filesystem::path>& files) {
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.string());
  return fmt::format("{}", fmt::join(names, ","));
}

// SUMO's own outputs of a day: its option and the file. SUMO writes them as the day runs, under the
// name with kUnfinished appended; they are renamed once SUMO has closed them at the end of the day.
constexpr std::pair<const char*, const char*> kSumoOutputs[] = {
    {"--summary-output", "summary.xml"}, {"--tripinfo-output", "tripinfo.xml"}, {"--statistic-output", "statistics.xml"}};
constexpr const char* kUnfinished = ".part";

constexpr std::size_t kEmissionSampleSteps = 5;

// The edge a route enters `area_edge` from, first after `from` (where the car is); "" when the route
// starts on it.
std::string approach_edge(const std::vector<std::string>& route, const std::string& from, const std::string& area_edge) {
  auto at = std::find(route.begin(), route.end(), from);
  if (at == route.end()) at = route.begin();
  const auto area = std::find(at, route.end(), area_edge);
  return area == route.begin() || area == route.end() ? std::string() : *(area - 1);
}

// Locations in signal order: the suburbs, then the City.
std::vector<std::string> with_city(std::vector<std::string> suburbs, std::string city) {
  suburbs.push_back(std::move(city));
  return suburbs;
}

}  // namespace


SumoPlant::SumoPlant(SumoSettings settings, std::vector<std::string> suburbs, std::string city,
                     std::vector<choice::DriverClass> classes, std::optional<std::filesystem::path> outputs,
                     std::vector<choice::ClassesFrom> class_changes, std::vector<CapacitiesFrom> capacity_changes)
    : settings_(std::move(settings)), locations_(with_city(std::move(suburbs), std::move(city))), classes_(std::move(classes)),
      class_changes_(std::move(class_changes)), capacity_changes_(std::move(capacity_changes)),
      capacities_(settings_.network.capacities), additional_files_(settings_.network.additional_files),
      outputs_(std::move(outputs)),
      traffic_(settings_.transport.traci ? make_libtraci_traffic(settings_.transport.binary, settings_.transport.connect,
                                                                    settings_.transport.connect_timeout_s)
                                         : make_libsumo_traffic()),
      metric_shape_(metric_shape(settings_, locations_)),
      onward_(*traffic_, settings_.persons, settings_.network.bus_stops, settings_.network.bus_lines),
      charging_(*traffic_, locations_, settings_.chargers) {
  for (std::size_t l = 0; l < locations_.size(); ++l)
    for (const auto& area : settings_.network.parking_areas.at(locations_[l])) area_location_[area] = l;
  if (!settings_.bus_lines.empty()) apply_bus_service();
}

SumoPlant::~SumoPlant() {
  traffic_->end();  // SUMO closes the last finished day's outputs
  try {
    publish_outputs();
  } catch (const std::exception&) {
    // A rename that failed leaves the file under its unfinished name, which says what it is.
  }
  std::error_code ignored;
  if (scratch_) std::filesystem::remove_all(*scratch_, ignored);
}

void SumoPlant::apply_capacities(const CapacitiesFrom& change) {
  // Kept with the day's outputs when there are any (sumo_options.txt names it, to replay the day).
  const std::filesystem::path directory = outputs_ ? day_directory(change.step) : scratch_directory();
  std::filesystem::create_directories(directory);
  // The parking file with each area's roadsideCapacity replaced; everything else as the network has it.
  const std::string rewritten = edit_tags(io::read_input(settings_.network.parking_file), "parkingArea", [&change](std::string tag) {
    const auto spaces = change.capacities.find(attribute_of(tag, "id"));
    return spaces == change.capacities.end() ? tag : with_attribute(tag, "roadsideCapacity", std::to_string(spaces->second));
  });
  const std::filesystem::path file = directory / fmt::format("parking-from-day{}.add.xml", change.step);
  io::write_atomically(file, rewritten);
  additional_files_ = settings_.network.additional_files;
  std::replace(additional_files_.begin(), additional_files_.end(), settings_.network.parking_file, file);
  for (const auto& [area, spaces] : change.capacities) capacities_[area] = spaces;
}

std::filesystem::path SumoPlant::scratch_directory() {
  if (!scratch_) {
    std::string pattern = (std::filesystem::temp_directory_path() / "ergopark-plant-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a private directory for " + pattern);
    scratch_ = pattern;
  }
  return *scratch_;
}

void SumoPlant::apply_bus_service() {
  std::string vehicle_types;
  for (const auto& file : settings_.network.additional_files) vehicle_types += io::read_input(file);
  // Kept beside the run's outputs when there are any (sumo_options.txt names it, to replay a day).
  const std::filesystem::path directory = outputs_ ? *outputs_ : scratch_directory();
  std::filesystem::create_directories(directory);
  for (auto& file : settings_.network.route_files) {
    const std::string xml = io::read_input(file);
    std::map<std::string, BusService> here;  // the lines this file runs
    for (const auto& [line, service] : settings_.bus_lines)
      if (xml.find("line=\"" + line + "\"") != std::string::npos) here[line] = service;
    if (here.empty()) continue;
    const std::filesystem::path rewritten = directory / ("bus-service-" + file.filename().string());
    io::write_atomically(rewritten, with_bus_service(xml, vehicle_types, here));
    file = rewritten;
  }
}

std::filesystem::path SumoPlant::day_directory(std::size_t day) const {
  std::filesystem::path dir = *outputs_ / fmt::format("run{}", run_);
  if (settings_.time_scale == TimeScale::day_to_day) dir /= fmt::format("day{}", day);
  return dir;
}

double SumoPlant::added_s(const Commuter& c) const {
  return std::ceil(c.depart_s / settings_.step_length_s) * settings_.step_length_s;
}

double SumoPlant::insertion_wait_s(const Commuter& c, double entered_s) const {
  const double steps = std::round((entered_s - added_s(c)) / settings_.step_length_s);
  return std::max(0.0, steps) * settings_.step_length_s;
}

void SumoPlant::write_demand(std::size_t day) const {
  fmt::memory_buffer xml;
  fmt::format_to(std::back_inserter(xml), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<routes>\n");
  // Persons set off from where their car parked, routed by SUMO as the plant had them routed; written
  // among the vehicles in order of departure, as SUMO reads a route file.
  const auto& persons = onward_.set_off();
  auto person = persons.begin();
  const auto persons_until = [&](double time_s) {
    for (; person != persons.end() && person->time_s <= time_s; ++person)
      fmt::format_to(std::back_inserter(xml),
                     "    <person id=\"{}\" depart=\"{}\" departPos=\"{}\">\n"
                     "        <personTrip from=\"{}\" to=\"{}\" modes=\"public\"/>\n    </person>\n",
                     person->person, person->time_s, person->from.pos_m, person->from.edge, person->to_edge);
  };
  for (const Commuter& c : commuters_) {
    if (c.vehicle.empty()) continue;
    persons_until(added_s(c));
    const std::string type = settings_.vehicle_types.at(classes_[population_->class_of_driver(c.driver)].name);
    fmt::format_to(std::back_inserter(xml),
                   "    <vehicle id=\"{}\" type=\"{}\" depart=\"{}\" departLane=\"best\" departSpeed=\"max\">\n"
                   "        <route edges=\"{}\"/>\n"
                   "        <stop parkingArea=\"{}\" duration=\"{}\" parking=\"true\"/>\n",
                   c.vehicle, type, added_s(c),
                   fmt::join(route_edges_.at(c.route), " "), c.chosen_area, settings_.parking_duration_s);
    // SUMO ignores this; a replay that wants the same day removes the vehicle then (tools/bench_sumo.py).
    if (c.gave_up_s >= 0.0)
      fmt::format_to(std::back_inserter(xml), "        <param key=\"ergopark.gave_up_s\" value=\"{}\"/>\n", c.gave_up_s);
    fmt::format_to(std::back_inserter(xml), "    </vehicle>\n");
  }
  persons_until(settings_.day_end_s);
  fmt::format_to(std::back_inserter(xml), "</routes>\n");
  io::write_atomically(day_directory(day) / "demand.rou.xml", std::string_view(xml.data(), xml.size()));
}

void SumoPlant::publish_outputs() {
  if (!closing_outputs_) return;
  const std::filesystem::path dir = *std::exchange(closing_outputs_, std::nullopt);
  for (const auto& [option, file] : kSumoOutputs) {
    std::error_code missing;  // SUMO writes some outputs only if the day had something to say
    std::filesystem::rename(dir / (std::string(file) + kUnfinished), dir / file, missing);
  }
}

std::vector<std::string> SumoPlant::day_options(std::size_t day, std::uint64_t sumo_seed) const {
  const NetworkLayout& n = settings_.network;
  const bool meso = model_on_day(settings_, day) == TrafficModel::meso;
  std::vector<std::filesystem::path> additional = additional_files_;
  if (meso)  // SUMO 1.15's meso refuses parking rerouters ("parkingZoneReroute not implemented for meso")
    std::erase_if(additional, [&n](const auto& f) { return std::count(n.rerouter_files.begin(), n.rerouter_files.end(), f) > 0; });
  std::vector<std::string> options{"-n", n.net_file.string(), "-a", join(additional)};
  if (meso) {
    options.insert(options.end(), {"--mesosim", "true"});
    // Junctions that hold traffic as micro's do (right of way, signals): without them meso's cars crossed
    // city faster and overflowed to farther areas in time (docs/sumo-plants.md, "Meso that parts less").
    // SUMO refuses an option given twice, so a scenario's own choice stands.
    const bool chosen = std::any_of(settings_.sumo_options.begin(), settings_.sumo_options.end(), [](const std::string& o) {
      return o.substr(0, o.find('=')) == "--meso-junction-control";
    });
    if (!chosen) options.insert(options.end(), {"--meso-junction-control", "true"});
  }
  if (!n.route_files.empty()) options.insert(options.end(), {"-r", join(n.route_files)});  // a network may have none
  options.insert(options.end(), {"--seed", std::to_string(sumo_seed), "--step-length", fmt::format("{}", settings_.step_length_s),
                                 "--no-step-log", "true", "--duration-log.disable", "true"});
  std::vector<std::size_t> output_files;  // indices of the output file names, which SUMO gets unfinished
  if (outputs_) {
    const std::filesystem::path dir = day_directory(day);
    std::filesystem::create_directories(dir);
    for (const auto& [option, file] : kSumoOutputs) {
      options.push_back(option);
      output_files.push_back(options.size());
      options.push_back((dir / file).string());
    }
    options.insert(options.end(), {"--tripinfo-output.write-unfinished", "true"});
  } else {
    options.insert(options.end(), {"--no-warnings", "true"});
  }
  // The bundled networks have no sidewalks: SUMO's default (striping) walkers share the car lanes, where
  // on city crowds bound for the bus stops jammed and cars ran into them. Walkers that do not interact
  // take their edges' length at their own speed, which is what door-to-door times need.
  if (settings_.persons) options.insert(options.end(), {"--pedestrian.model", "nonInteracting"});
  options.insert(options.end(), settings_.sumo_options.begin(), settings_.sumo_options.end());
  if (outputs_) {
    // The options of the day, one per line, with the outputs' final names: with demand.rou.xml added
    // to -r they replay the day.
    std::string text;
    for (const auto& o : options) text += o + "\n";
    io::write_atomically(day_directory(day) / "sumo_options.txt", text);
    for (const std::size_t i : output_files) {
      options[i] += kUnfinished;
      // Whatever sits there (an earlier attempt's, or a planted symlink) goes: SUMO creates its own.
      std::filesystem::remove(options[i]);
    }
  }
  return options;
}

void SumoPlant::start_run(std::uint64_t run, random::Rng& rng) {
  run_ = run;
  route_edges_.clear();  // routing results stay within a run, so runs do not depend on each other
  routes_model_.reset();
  taste_rng_ = rng;
  population_.emplace(classes_, rng);
  learning_.emplace(classes_);
  initial_probabilities_ =
      choice::random_choice_probabilities(population_->num_classes(), population_->num_locations(), rng);
  homes_.resize(population_->num_drivers());
  for (auto& home : homes_) home = static_cast<std::size_t>(rng() % settings_.network.origins.size());
  sumo_seed_ = rng() >> 34;
  onward_.start_run(settings_.network.cbd_edges, homes_.size(), rng);
  if (settings_.time_scale == TimeScale::within_day) begin_day(0, rng);
}

void SumoPlant::change_classes(std::size_t k) {
  if (const choice::ClassesFrom* change = choice::change_at(class_changes_, k)) {
    random::Rng taste = *taste_rng_;  // the same drivers keep the same tastes
    population_.emplace(change->classes, taste);
    learning_->adopt(change->classes);
  }
}

void SumoPlant::begin_day(std::size_t day, random::Rng& rng) {
  day_ = day;
  day_wall_start_ = std::chrono::steady_clock::now();
  if (day == 0) {  // a run starts with the network as it is
    capacities_ = settings_.network.capacities;
    additional_files_ = settings_.network.additional_files;
  }
  for (const CapacitiesFrom& change : capacity_changes_)
    if (change.step == day) apply_capacities(change);
  change_classes(day);
  traffic_->begin(day_options(day, sumo_seed_ + day),
                  outputs_ ? day_directory(day) / "sumo_messages.log" : std::filesystem::path{});
  publish_outputs();  // the begin closed the previous day's
  onward_.begin_day();
  charging_.begin_day();
  if (area_edge_.empty())
    for (const auto& [area, location] : area_location_) area_edge_[area] = traffic_->parking_area_edge(area);
  if (model_on_day(settings_, day) == TrafficModel::meso) {
    if (!search_)
      search_.emplace(settings_.network.search_alternatives, [this](const std::string& from, const std::string& to) {
        return traffic_->distance_m(area_edge_.at(from), area_edge_.at(to));
      });
    search_->reset(capacities_);
  } else {
    search_.reset();  // a micro day after meso ones: SUMO's rerouters search again
  }
  route_ids_.clear();  // routes live in one simulation; their edges are kept for the run
  // ...and for the model: meso's edges cost their junction penalties too, so its router broke the ties
  // of small's CBD grid otherwise than micro's, and the micro days after meso ones drove other routes
  // than an all-micro study's (CBD halting 12 % low on small's window).
  if (const TrafficModel model = model_on_day(settings_, day); routes_model_ != model) {
    route_edges_.clear();
    routes_model_ = model;
  }
  observed_steps_ = 0;  // each day samples emissions from its own first step, whatever ran before
  commuters_.clear();
  vehicle_index_.clear();
  en_route_.clear();
  next_departure_ = 0;
  for (std::size_t i = 0; i < homes_.size(); ++i) {
    const double u = random::uniform01(rng);
    const double shape = settings_.profile == DepartureProfile::uniform ? u : 0.5 * (u + random::uniform01(rng));
    Commuter c;
    c.driver = i;
    c.home = homes_[i];
    c.depart_s = settings_.peak_start_s + shape * settings_.peak_duration_s;
    commuters_.push_back(c);
  }
  std::stable_sort(commuters_.begin(), commuters_.end(), [](const Commuter& a, const Commuter& b) { return a.depart_s < b.depart_s; });
}

void SumoPlant::depart(Commuter& c, std::size_t k, std::span<const double> offer, random::Rng& rng, StepTotals& totals) {
  const std::size_t cls = population_->class_of_driver(c.driver);
  const std::size_t n_locations = locations_.size();
  c.chosen_location = k == 0 ? choice::draw_location(std::span(initial_probabilities_).subspan(cls * n_locations, n_locations), rng)
                             : population_->sample_driver(c.driver, offer, rng, learning_->utility_shift(cls));
  totals.choices[cls * n_locations + c.chosen_location] += 1.0;
  // One of the location's areas, in proportion to capacity.
  const auto& areas = settings_.network.parking_areas.at(locations_[c.chosen_location]);
  double total = 0.0;
  for (const auto& a : areas) total += capacities_.at(a);
  // A location whose every area closed still draws its commuters, who then find it full and search.
  const bool closed = total <= 0.0;
  if (closed)
    for (const auto& a : areas) total += settings_.network.capacities.at(a);
  double u = random::uniform01(rng) * total;
  c.chosen_area = areas.back();
  for (const auto& a : areas)
    if ((u -= (closed ? settings_.network.capacities : capacities_).at(a)) < 0.0) {
      c.chosen_area = a;
      break;
    }
  auto [route, fresh] = route_ids_.try_emplace({c.home, c.chosen_area}, fmt::format("r{}_{}", c.home, c.chosen_area));
  if (fresh) {
    // A home's route to an area is computed once per run (SUMO's shortest path at its first use) and
    // re-added to each day's fresh simulation: on city, routing every day cost more than the traffic.
    auto [edges, unknown] = route_edges_.try_emplace(route->second);
    if (unknown) {
      const std::string& origin = settings_.network.origins[c.home];
      edges->second = traffic_->route(origin, area_edge_.at(c.chosen_area));
      if (edges->second.empty())
        throw SumoError(fmt::format("no route from origin edge '{}' to parking area '{}' (`ergopark check` names "
                                    "every such pair)", origin, c.chosen_area));
    }
    traffic_->add_route(route->second, edges->second);
  }
  c.route = route->second;
  c.target_area = c.chosen_area;
  c.driving = &route_edges_.at(c.route);
  c.approach_edge = approach_edge(*c.driving, c.driving->front(), area_edge_.at(c.chosen_area));
  c.watch_from_s = 0.0;
  c.vehicle = fmt::format("commuter{}", c.driver);
  traffic_->add_parking_vehicle(c.vehicle, route->second, settings_.vehicle_types.at(classes_[cls].name), c.chosen_area,
                                settings_.parking_duration_s);
  c.en_route = true;
}

void SumoPlant::observe(double dt, StepTotals& totals) {
  const double now = traffic_->time_s();
  for (const std::string& v : traffic_->parking_started()) {
    const auto it = vehicle_index_.find(v);
    if (it == vehicle_index_.end()) continue;  // not a commuter
    Commuter& c = commuters_[it->second];
    const std::string area = traffic_->next_parking_area(v);
    count_parked(c, area, now, totals);
    onward_.parked(c.driver, v, now, c.depart_s, c.chosen_location, totals);
    const auto at = area_location_.find(area);
    charging_.parked(v, at == area_location_.end() ? std::nullopt : std::optional(at->second), c.chosen_location, totals);
  }
  const std::vector<std::string> left = traffic_->arrived();
  for (const std::string& v : left) {
    const auto it = vehicle_index_.find(v);
    if (it == vehicle_index_.end() || !commuters_[it->second].en_route || commuters_[it->second].off_road)
      continue;  // parked, gave up, or searching off the road
    commuters_[it->second].en_route = false;  // left the network without parking (e.g. teleported past its stop)
    count_failed(commuters_[it->second], now, totals);
  }
  // Per en-route commuter and step, at most one libsumo call: its road until it first reaches its
  // chosen area (search time starts there; meso: until it parks, since ergopark sees it arrive), and its
  // emission rates every kEmissionSampleSteps steps (SUMO computes emissions on demand; sampled, they
  // cost a fifth and integrate the same over a trip).
  const bool sample_emissions = ++observed_steps_ % kEmissionSampleSteps == 0;
  double cruising = 0.0;  // meso: City searchers with every area full, off the road in SUMO
  for (std::size_t i : en_route_) {
    Commuter& c = commuters_[i];
    if (!c.en_route) continue;
    totals.vehicle_s += dt;
    if (c.enter_s >= 0.0) {  // meso: queued at its area's entrance
      if (now >= c.enter_s) {
        search_->enter(c.target_area);
        count_parked(c, c.target_area, now, totals);
        continue;
      }
    } else if (c.off_road && search_) {
      // (an area a rerouter lists need not belong to a location)
      const auto at = area_location_.find(c.target_area);
      if (at != area_location_.end() && at->second + 1 == locations_.size()) ++cruising;
    } else if (!c.off_road && (c.reached_target_s < 0.0 || search_) && now >= c.watch_from_s) {
      const std::string road = traffic_->road(c.vehicle);
      if (road.empty()) continue;  // waiting for insertion
      if (!c.inserted) {
        // On the road after the step that began at now - dt: inserted at once, it waited nothing.
        totals.depart_delay_s += insertion_wait_s(c, now - dt);
        ++totals.insertions;
      }
      c.inserted = true;
      if (search_) {
        search_step(c, road, now);
        if (!c.en_route) continue;
        c.watch_from_s = earliest_at_approach(c, road, now);
      } else if (road == area_edge_.at(c.chosen_area)) {
        c.reached_target_s = now;
      }
    }
    if (c.reached_target_s >= 0.0 && settings_.search_limit_s && now - c.reached_target_s >= *settings_.search_limit_s) {
      give_up(c, now, totals);
      continue;
    }
    if (sample_emissions && c.inserted && !c.off_road) {
      totals.co2_mg += traffic_->co2_mg_per_s(c.vehicle) * dt * static_cast<double>(kEmissionSampleSteps);
      totals.fuel_mg += traffic_->fuel_per_s(c.vehicle) * dt * static_cast<double>(kEmissionSampleSteps);
    }
  }
  std::erase_if(en_route_, [this](std::size_t i) { return !commuters_[i].en_route; });
  totals.teleports += static_cast<std::size_t>(traffic_->teleports_started());
  const double cbd_m_before = totals.cbd_vehicle_m, cbd_s_before = totals.cbd_vehicle_s;
  for (const std::string& e : settings_.network.cbd_edges) {
    const EdgeLoad load = traffic_->edge_load(e);
    totals.cbd_vehicle_m += load.vehicles * load.mean_speed_m_s * dt;
    totals.cbd_vehicle_s += load.vehicles * dt;
    totals.cbd_halting_s += load.halting * dt;
  }
  // A micro searcher with nowhere to park drives the CBD's loops: a meso one, stopped at its full area,
  // is counted as driving them at the speed the CBD's traffic moves at now.
  if (const double moving_s = totals.cbd_vehicle_s - cbd_s_before; cruising > 0.0 && moving_s > 0.0) {
    totals.cbd_vehicle_m += cruising * dt * (totals.cbd_vehicle_m - cbd_m_before) / moving_s;
    totals.cbd_vehicle_s += cruising * dt;
  }
  onward_.observe(now, dt, left, totals);
  charging_.observe(dt, left, totals);
}

// Every commuter who set off has a trip, parked or not: one who gave up, left the net or was still on the
// road (or at home, never inserted) at the end of the day counts until then, a lower bound of the trip it
// would have had. Leaving those out would make the mean fall exactly when searching gets worst.
void SumoPlant::count_trip(const Commuter& c, double now, StepTotals& totals) {
  totals.trip_s += now - c.depart_s;
  ++totals.trips;
}

void SumoPlant::count_failed(const Commuter& c, double now, StepTotals& totals) {
  ++totals.failed;
  count_trip(c, now, totals);
  onward_.unfinished(now, c.depart_s, c.chosen_location, totals);
}

void SumoPlant::give_up(Commuter& c, double now, StepTotals& totals) {
  totals.search_s += now - c.reached_target_s;
  count_failed(c, now, totals);
  // Meso keeps the car in SUMO's traffic, uncounted: removing a driving car there can trip an assertion
  // in MESegment::send (SUMO 1.15; Debian's build keeps assertions), as removing a stopped one does in
  // MESegment::Queue::remove.
  if (!c.off_road && !search_) {
    totals.time_loss_s += traffic_->time_loss_s(c.vehicle);
    traffic_->remove(c.vehicle);
  }
  if (search_ && c.claimed) search_->release(c.target_area);  // it gave up in the entrance queue
  c.en_route = false;
  c.gave_up_s = now;
}

void SumoPlant::count_parked(Commuter& c, const std::string& area, double now, StepTotals& totals) {
  c.parked = true;
  c.en_route = false;
  count_trip(c, now, totals);
  if (!settings_.persons) {  // with persons, the trip ends at the destination (onward_trips.hpp)
    totals.trip_s_by_choice[c.chosen_location] += now - c.depart_s;
    totals.trips_by_choice[c.chosen_location] += 1.0;
  }
  totals.time_loss_s += traffic_->time_loss_s(c.vehicle);
  if (area != c.chosen_area) {
    ++totals.overflows;
    if (c.reached_target_s >= 0.0) totals.search_s += now - c.reached_target_s;
  }
  if (const auto l = area_location_.find(area); l != area_location_.end()) totals.paid_for[l->second] += 1.0;
}

// A car claims its space as it enters the edge before its area's: meso stops a car as soon as it reaches
// its stop's segment, and a reached stop can no longer be replaced (SUMO's rerouter decides on the area's
// edge itself). On the area's edge it queues at the entrance (ParkingSearch::queue) and is parked when
// its turn comes. Finding the area full at the edge before, it searches from then on and drives on to
// the next area at once: holding it behind the entrance queue first, as the lane would, sent no searcher
// of city's day 0 on in time where micro sent 39 (docs/sumo-plants.md, "Meso that parts less"). With
// no area free it stops at its full area uncounted (as a micro searcher with nowhere to go holds the road,
// or cruises the CBD), searching in ergopark's books until it gives up or the day ends; SUMO 1.15's meso
// cannot remove a stopped car (an assertion in MESegment::Queue::remove).
void SumoPlant::search_step(Commuter& c, const std::string& road, double now) {
  const bool at_area = road == area_edge_.at(c.target_area);
  if (at_area && !c.claimed && !search_->claim(c.target_area)) {
    // inserted on its full area's edge, already stopping there: it can neither go on nor leave
    if (c.reached_target_s < 0.0) c.reached_target_s = now;
    c.off_road = true;
    return;
  }
  if (at_area) {  // a route of one edge claims here
    c.claimed = true;
    if (c.reached_target_s < 0.0) c.reached_target_s = now;
    const double deadline_s = settings_.search_limit_s ? c.reached_target_s + *settings_.search_limit_s
                                                       : std::numeric_limits<double>::infinity();
    c.enter_s = search_->queue(c.target_area, now, deadline_s).value_or(std::numeric_limits<double>::infinity());
    return;
  }
  if (c.claimed || road != c.approach_edge) return;
  if (search_->claim(c.target_area)) {
    c.claimed = true;
    return;
  }
  if (c.reached_target_s < 0.0) c.reached_target_s = now;
  drive_on(c);
}

// On to the next area as a fresh vehicle from the edge after its full area's approach edge, if one has
// room. The car it was is left to stop, uncounted, at the full area: in SUMO 1.15's meso, changing a
// driving car's stop or route (replaceStop) and removing a car both trip assertions in MESegment
// (docs/sumo-plants.md, "Mesoscopic SUMO").
void SumoPlant::drive_on(Commuter& c) {
  const auto next = search_->next_area(c.target_area);
  if (!next) {  // every area full: searching off the road
    c.off_road = true;
    return;
  }
  const std::string& road = c.approach_edge;
  std::vector<std::string> edges = traffic_->route(road, area_edge_.at(*next));
  if (edges.size() > 1) edges.erase(edges.begin());
  c.vehicle = fmt::format("commuter{}_{}", c.driver, *next);
  traffic_->add_route(c.vehicle, edges);
  c.driving = &(route_edges_[c.vehicle] = std::move(edges));
  traffic_->add_parking_vehicle(c.vehicle, c.vehicle,
                                settings_.vehicle_types.at(classes_[population_->class_of_driver(c.driver)].name), *next,
                                settings_.parking_duration_s);
  vehicle_index_[c.vehicle] = static_cast<std::size_t>(&c - commuters_.data());
  c.target_area = *next;
  c.approach_edge = approach_edge(*c.driving, c.driving->front(), area_edge_.at(*next));
}

// Asked before each poll of a meso commuter's road (one libsumo call per commuter and step, a third of a
// meso city day): a car crosses an edge no faster than its length over the speed limit times its speed
// factor, so it cannot enter its approach edge before it has crossed every edge between at that pace.
// Its road is not asked before then, which changes nothing it is seen to do: in meso its route changes
// only by ergopark's search (SUMO's rerouters are not loaded). Claimed, it is watched every step.
double SumoPlant::earliest_at_approach(const Commuter& c, const std::string& road, double now) {
  const auto& edges = *c.driving;
  const auto at = std::find(edges.begin(), edges.end(), road);
  const auto approach = c.approach_edge.empty() ? edges.end() : std::find(at, edges.end(), c.approach_edge);
  if (c.claimed || approach == edges.end()) return now;
  double least_s = 0.0;
  for (auto e = at + 1; e < approach; ++e) {
    auto [time, fresh] = free_flow_s_.try_emplace(*e);
    if (fresh) time->second = traffic_->free_flow_s(*e);
    least_s += time->second;
  }
  return least_s > 0.0 ? now + least_s / traffic_->speed_factor(c.vehicle) - 1e-6 : now;  // no rounding past it
}

void SumoPlant::advance_until(double end_s, std::size_t k, std::span<const double> offer, random::Rng& rng,
                              StepTotals& totals) {
  const double dt = settings_.step_length_s;
  while (traffic_->time_s() < end_s - 1e-9) {
    loop::throw_if_stop_requested();  // a SUMO day can take minutes: stop within a second
    check_day_wall_time();
    const double now = traffic_->time_s();
    for (; next_departure_ < commuters_.size() && commuters_[next_departure_].depart_s <= now; ++next_departure_) {
      depart(commuters_[next_departure_], k, offer, rng, totals);
      vehicle_index_[commuters_[next_departure_].vehicle] = next_departure_;
      en_route_.push_back(next_departure_);
    }
    traffic_->step();
    observe(dt, totals);
    // A day ends early once every commuter has parked (or given up) and reached its destination:
    // nothing left to measure.
    if (settings_.time_scale == TimeScale::day_to_day && next_departure_ == commuters_.size() && en_route_.empty() &&
        !onward_.travelling())
      break;
  }
}

void SumoPlant::check_day_wall_time() const {
  if (!settings_.max_day_wall_s) return;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - day_wall_start_).count();
  if (wall_s <= *settings_.max_day_wall_s) return;
  throw SumoError(fmt::format("SUMO day {} of run {} took longer than --max-day-wall-s {} s of wall time (it had "
                              "simulated {:.0f} of {:.0f} s); that run is failed",
                              day_, run_, *settings_.max_day_wall_s, traffic_->time_s(), settings_.day_end_s));
}

void SumoPlant::finish_step(std::span<const double> offer, StepTotals& totals, const loop::PlantOutput& out,
                            bool day_over) {
  const double now = traffic_->time_s();
  if (day_over) {
    // Commuters still searching (or never inserted) at the end of the day failed to park.
    for (std::size_t i = 0; i < commuters_.size(); ++i) {
      Commuter& c = commuters_[i];
      if (c.parked) continue;
      if (c.en_route) {
        totals.time_loss_s += c.inserted && !c.off_road ? traffic_->time_loss_s(c.vehicle) : 0.0;
        if (!c.inserted) {  // waited all day at its home edge
          totals.depart_delay_s += insertion_wait_s(c, now);
          ++totals.insertions;
        }
        if (c.reached_target_s >= 0.0) totals.search_s += now - c.reached_target_s;
        count_failed(c, now, totals);
      } else if (i >= next_departure_) {
        ++totals.failed;
      }
    }
  }
  if (day_over && outputs_) {
    write_demand(day_);
    closing_outputs_ = day_directory(day_);
  }
  charging_.finish_step(totals);
  if (day_over) {
    onward_.finish_day(now, totals);
    std::vector<double> trip_min = totals.trip_s_by_choice;
    for (double& t : trip_min) t /= 60.0;
    learning_->end_day(choice::Measure::travel_time_min, trip_min, totals.trips_by_choice);
    std::vector<double> charged_kwh = totals.charged_wh_by_choice;
    for (double& e : charged_kwh) e /= 1000.0;
    learning_->end_day(choice::Measure::charge_kwh, charged_kwh, totals.electric_by_choice);
  }
  for (const auto& [area, location] : area_location_)
    out.occupancy[location] += search_ ? search_->parked(area) : traffic_->parked(area);
  std::copy(totals.choices.begin(), totals.choices.end(), out.choices.begin());
  // Incentives are paid at the suburbs; the City's fee (offer[M]) is charged, not paid.
  for (std::size_t j = 0; j + 1 < out.occupancy.size(); ++j) totals.incentive_paid += offer[j] * totals.paid_for[j];
  totals.duration_s = std::max(now - totals.start_s, settings_.step_length_s);
  totals.cbd_parked = out.occupancy.back();
  const auto metrics = step_metrics(totals, metric_shape_);
  assert(metrics.size() == out.metrics.size());
  for (std::size_t i = 0; i < metrics.size(); ++i) out.metrics[i] = metrics[i].second;
}

void SumoPlant::measure(const loop::PlantOutput& out, std::span<double> measured) const {
  if (settings_.feedback == Feedback::occupancy || next_departure_ == 0) {
    loop::Plant::measure(out, measured);  // nobody has committed yet: the (empty) occupancy is all there is
    // The City is counted as the commuters who chose it (a cordon count): at capacity its parked cars
    // stop rising and would hide the excess that a policy regulating the City must shed.
    const std::size_t city = measured.size() - 1;
    measured[city] = 0.0;
    for (std::size_t c = 0; c < classes_.size(); ++c) measured[city] += out.choices[c * measured.size() + city];
    return;
  }
  std::fill(measured.begin(), measured.end(), 0.0);
  for (std::size_t i = 0; i < next_departure_; ++i)
    if (commuters_[i].chosen_location < measured.size()) measured[commuters_[i].chosen_location] += 1.0;
  const double scale = static_cast<double>(commuters_.size()) / static_cast<double>(next_departure_);
  for (double& m : measured) m *= scale;
}

void SumoPlant::step(std::size_t k, std::span<const double> offer, random::Rng& rng, const loop::PlantOutput& out) {
  StepTotals totals(classes_.size(), locations_.size(), settings_.network.bus_lines.size());
  bool day_over = true;
  if (settings_.time_scale == TimeScale::day_to_day) {
    begin_day(k, rng);
    totals.start_s = traffic_->time_s();
    advance_until(settings_.day_end_s, k, offer, rng, totals);
  } else {
    if (k > 0) change_classes(k);  // within a day: commuters departing from this period on choose anew
    totals.start_s = traffic_->time_s();
    const double end_s = std::min(settings_.day_end_s, settings_.peak_start_s + static_cast<double>(k + 1) * settings_.control_period_s);
    advance_until(end_s, k, offer, rng, totals);
    day_over = k + 1 >= periods_per_day(settings_);
  }
  finish_step(offer, totals, out, day_over);
}

}  // namespace ergopark::sumo

// The entry point plant_factory.cpp looks up after loading this library.
extern "C" ergopark::loop::Plant* ergopark_make_sumo_plant(const ergopark::sumo::PlantRequest* request) {
  return new ergopark::sumo::SumoPlant(request->settings, request->suburbs, request->city, request->classes,
                                       request->outputs, request->class_changes, request->capacity_changes);
}
