#include "sumo/step_totals.hpp"

#include <array>
#include <string_view>

namespace ergopark::sumo {
namespace {

// SUMO 1.15's HBEFA fuel consumption is in mg; petrol weighs about 745 g per litre.
constexpr double kPetrolDensityMgPerLitre = 745e3;

struct StepMetric {
  std::string_view name;
  double (*value)(const StepTotals&);
};

// A mean over a count, 0 when there is nothing to average.
double per(double total, std::size_t count) { return count ? total / static_cast<double>(count) : 0.0; }

constexpr std::array<StepMetric, 26> kMetrics{{
    {"vehicle_hours", [](const StepTotals& t) { return t.vehicle_s / 3600.0; }},
    {"time_loss_h", [](const StepTotals& t) { return t.time_loss_s / 3600.0; }},
    {"mean_trip_min", [](const StepTotals& t) { return per(t.trip_s, t.trips) / 60.0; }},
    {"cbd_vehicle_km", [](const StepTotals& t) { return t.cbd_vehicle_m / 1000.0; }},
    {"cbd_mean_speed_kmh", [](const StepTotals& t) { return t.cbd_vehicle_s > 0.0 ? t.cbd_vehicle_m / t.cbd_vehicle_s * 3.6 : 0.0; }},
    {"cbd_halting", [](const StepTotals& t) { return t.cbd_halting_s / t.duration_s; }},
    {"cbd_parked", [](const StepTotals& t) { return t.cbd_parked; }},
    {"search_time_h", [](const StepTotals& t) { return t.search_s / 3600.0; }},
    {"overflows", [](const StepTotals& t) { return static_cast<double>(t.overflows); }},
    {"failed_parkings", [](const StepTotals& t) { return static_cast<double>(t.failed); }},
    {"teleports", [](const StepTotals& t) { return static_cast<double>(t.teleports); }},
    {"co2_kg", [](const StepTotals& t) { return t.co2_mg / 1e6; }},
    {"fuel_l", [](const StepTotals& t) { return t.fuel_mg / kPetrolDensityMgPerLitre; }},
    {"incentive_paid", [](const StepTotals& t) { return t.incentive_paid; }},
    {"depart_delay_min", [](const StepTotals& t) { return per(t.depart_delay_s, t.insertions) / 60.0; }},
    // Door to door: in the car (vehicle_hours) and, with persons, on foot and by bus after it parked.
    {"person_hours", [](const StepTotals& t) { return (t.vehicle_s + t.walk_s + t.wait_s + t.ride_s) / 3600.0; }},
    {"door_to_door_city_min", [](const StepTotals& t) { return per(t.door_to_door_s[0], t.door_to_door_trips[0]) / 60.0; }},
    {"door_to_door_suburbs_min", [](const StepTotals& t) { return per(t.door_to_door_s[1], t.door_to_door_trips[1]) / 60.0; }},
    {"walk_min", [](const StepTotals& t) { return per(t.walk_s, t.persons_set_off) / 60.0; }},
    {"wait_min", [](const StepTotals& t) { return per(t.wait_s, t.persons_set_off) / 60.0; }},
    {"bus_ride_min", [](const StepTotals& t) { return per(t.ride_s, t.persons_set_off) / 60.0; }},
    {"bus_load_max", [](const StepTotals& t) { return t.bus_load_max; }},
    {"bus_load_mean", [](const StepTotals& t) { return t.bus_s > 0.0 ? t.bus_person_s / t.bus_s : 0.0; }},
    {"denied_boardings", [](const StepTotals& t) { return static_cast<double>(t.denied_boardings); }},
    {"persons_not_arrived", [](const StepTotals& t) { return static_cast<double>(t.persons_not_arrived); }},
    {"energy_charged_kwh", [](const StepTotals& t) { return t.energy_charged_wh / 1000.0; }},
}};

}  // namespace

MetricShape metric_shape(const SumoSettings& settings, std::vector<std::string> locations) {
  return MetricShape{std::move(locations), settings.network.bus_lines, settings.persons, !settings.chargers.empty()};
}

std::vector<std::pair<std::string, double>> step_metrics(const StepTotals& t, const MetricShape& shape) {
  std::vector<std::pair<std::string, double>> metrics;
  for (const StepMetric& m : kMetrics) metrics.emplace_back(m.name, m.value(t));
  if (shape.chargers) {
    // Means over the step's simulated span: the share of charge points in use, the cars waiting for one.
    metrics.emplace_back("charger_occupancy", t.chargers > 0.0 ? t.charger_s / (t.chargers * t.duration_s) : 0.0);
    metrics.emplace_back("ev_queue", t.ev_queue_s / t.duration_s);
  }
  if (!shape.persons) return metrics;
  for (std::size_t l = 0; l < shape.locations.size(); ++l) {
    const double trips = t.trips_by_choice[l] + t.unfinished_by_choice[l];
    metrics.emplace_back("mean_door_to_door_min." + shape.locations[l],
                         trips > 0.0 ? (t.trip_s_by_choice[l] + t.unfinished_s_by_choice[l]) / trips / 60.0 : 0.0);
  }
  for (std::size_t b = 0; b < shape.bus_lines.size(); ++b) {
    metrics.emplace_back("bus_load_max." + shape.bus_lines[b], t.bus_load_max_by_line[b]);
    metrics.emplace_back("bus_load_mean." + shape.bus_lines[b],
                         t.bus_s_by_line[b] > 0.0 ? t.bus_person_s_by_line[b] / t.bus_s_by_line[b] : 0.0);
  }
  return metrics;
}

std::vector<std::string> metric_names(const MetricShape& shape) {
  std::vector<std::string> names;
  const StepTotals none(0, shape.locations.size(), shape.bus_lines.size());
  for (auto& [name, value] : step_metrics(none, shape)) names.push_back(std::move(name));
  return names;
}

}  // namespace ergopark::sumo
