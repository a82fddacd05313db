#pragma once
// A scenario's bus service (plant.bus_lines) written into the network's route files.
#include "sumo/settings.hpp"

#include <map>
#include <string>

namespace ergopark::sumo {

// The route files' text with the scenario's bus service: each listed line's <flow>s depart every period_s,
// and its buses get a copy of their vType (from vehicle_types_xml, id "<type>_<line>") with that
// personCapacity, written into the route file ahead of the flows. Plain text, tested without SUMO.
// Throws std::runtime_error naming the line when no flow has it, or its vType is not in vehicle_types_xml.
std::string with_bus_service(const std::string& routes_xml, const std::string& vehicle_types_xml,
                             const std::map<std::string, BusService>& lines);

}  // namespace ergopark::sumo
