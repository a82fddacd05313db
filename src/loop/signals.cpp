#include "loop/signals.hpp"

namespace ergopark::loop {

SignalLayout::SignalLayout(std::vector<std::string> suburbs, std::string city, std::vector<std::string> classes,
                           std::vector<std::string> metrics, bool priced_city)
    : suburbs_(std::move(suburbs)),
      city_(std::move(city)),
      classes_(std::move(classes)),
      metrics_(std::move(metrics)),
      priced_city_(priced_city) {
  for (const auto& s : suburbs_) names_.push_back("incentive." + s);
  for (const auto& s : suburbs_) names_.push_back("error." + s);
  const std::vector<std::string> all = locations();
  for (const auto& l : all) names_.push_back("occupancy." + l);
  for (const auto& c : classes_)
    for (const auto& l : all) names_.push_back("choices." + c + "." + l);
  for (const auto& s : suburbs_) names_.push_back("swing." + s);
  if (priced_city_) names_.push_back("fee." + city_);
  for (const auto& m : metrics_) names_.push_back("metric." + m);
}

std::vector<std::string> SignalLayout::locations() const {
  std::vector<std::string> all = suburbs_;
  all.push_back(city_);
  return all;
}

}  // namespace ergopark::loop
