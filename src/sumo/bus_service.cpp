#include "sumo/bus_service.hpp"

#include "sumo/xml_tags.hpp"

#include <fmt/format.h>

#include <set>
#include <stdexcept>

namespace ergopark::sumo {

std::string with_bus_service(const std::string& routes_xml, const std::string& vehicle_types_xml,
                             const std::map<std::string, BusService>& lines) {
  std::set<std::string> served;
  std::map<std::string, std::string> new_types;  // id -> its element
  const std::string rewritten = edit_tags(routes_xml, "flow", [&](std::string tag) {
    const auto service = lines.find(attribute_of(tag, "line"));
    if (service == lines.end()) return tag;
    const auto& [line, bus] = *service;
    served.insert(line);
    if (bus.period_s) tag = with_attribute(tag, "period", fmt::format("{}", *bus.period_s));
    if (!bus.capacity_persons) return tag;
    const std::string type = attribute_of(tag, "type"), copy = type + "_" + line;
    std::string original;
    for (const std::string& t : tags_of(vehicle_types_xml, "vType"))
      if (attribute_of(t, "id") == type) original = t;
    if (original.empty())
      throw std::runtime_error(fmt::format("bus_lines.{}: its buses' vType '{}' is not among the network's vehicle types "
                                           "(expected a <vType id=\"{}\"> there)", line, type, type));
    // The type's attributes (a bus type's <param>s, if it had any, stay with the original).
    if (!original.ends_with("/>")) original = original.substr(0, original.size() - 1) + "/>";
    new_types[copy] = with_attribute(with_attribute(original, "id", copy), "personCapacity", std::to_string(*bus.capacity_persons));
    return with_attribute(tag, "type", copy);
  });
  for (const auto& [line, service] : lines)
    if (!served.count(line))
      throw std::runtime_error(fmt::format("bus_lines.{}: no <flow> of the network's route files runs line '{}'", line, line));
  std::string types;
  for (const auto& [id, element] : new_types) types += "    " + element + "\n";
  std::string result = rewritten;
  const std::size_t routes = result.find('>', result.find("<routes")) + 1;
  return result.insert(routes, "\n" + types);
}

}  // namespace ergopark::sumo
