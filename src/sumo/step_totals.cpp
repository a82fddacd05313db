#include "sumo/step_totals.hpp"

#include <array>

namespace ergopark::sumo {
namespace {

// SUMO 1.15's HBEFA fuel consumption is in mg; petrol weighs about 745 g per litre.
constexpr double kPetrolDensityMgPerLitre = 745e3;

constexpr std::array<StepMetric, 15> kMetrics{{
    {"vehicle_hours", [](const StepTotals& t) { return t.vehicle_s / 3600.0; }},
    {"time_loss_h", [](const StepTotals& t) { return t.time_loss_s / 3600.0; }},
    {"mean_trip_min", [](const StepTotals& t) { return t.trips ? t.trip_s / static_cast<double>(t.trips) / 60.0 : 0.0; }},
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
    {"depart_delay_min",
     [](const StepTotals& t) { return t.insertions ? t.depart_delay_s / static_cast<double>(t.insertions) / 60.0 : 0.0; }},
}};

}  // namespace

std::span<const StepMetric> step_metrics() { return kMetrics; }

std::vector<std::string> metric_names() {
  std::vector<std::string> names;
  for (const StepMetric& m : kMetrics) names.emplace_back(m.name);
  return names;
}

}  // namespace ergopark::sumo
