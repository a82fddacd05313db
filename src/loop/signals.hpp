#pragma once
// The signals recorded at every step of a run, in one flat row:
//   incentive.<suburb>  (M)   pi[k], the controllers' outputs
//   error.<suburb>      (M)   e[k] = r - yhat[k], the controllers' inputs
//   occupancy.<location>(M+1) y[k], realised occupancy per location (City last)
//   choices.<class>.<location> (classes x (M+1)) drivers of each class choosing each location
//   swing.<suburb>      (M)   |y_j[k] - y_j[k-1]|, the day-to-day swing of each suburb's occupancy (0 at k = 0)
//   fee.<city>          (1, only in a layout that prices the City) f[k], the change of the City's parking fee
//   metric.<name>       plant-specific metrics (e.g. SUMO congestion figures)
#include <span>
#include <string>
#include <vector>

namespace ergopark::loop {

class SignalLayout {
 public:
  SignalLayout(std::vector<std::string> suburbs, std::string city, std::vector<std::string> classes,
               std::vector<std::string> metrics, bool priced_city = false);

  std::size_t size() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t num_suburbs() const { return suburbs_.size(); }
  std::size_t num_locations() const { return suburbs_.size() + 1; }
  std::size_t num_classes() const { return classes_.size(); }
  std::size_t num_metrics() const { return metrics_.size(); }
  bool priced_city() const { return priced_city_; }
  const std::vector<std::string>& suburbs() const { return suburbs_; }
  const std::vector<std::string>& classes() const { return classes_; }
  const std::vector<std::string>& metrics() const { return metrics_; }
  std::vector<std::string> locations() const;

  // Views of a row's blocks.
  std::span<double> incentive(std::span<double> row) const { return row.subspan(0, num_suburbs()); }
  std::span<double> error(std::span<double> row) const { return row.subspan(num_suburbs(), num_suburbs()); }
  std::span<double> occupancy(std::span<double> row) const { return row.subspan(2 * num_suburbs(), num_locations()); }
  std::span<double> choices(std::span<double> row) const {
    return row.subspan(2 * num_suburbs() + num_locations(), num_classes() * num_locations());
  }
  std::span<double> swing(std::span<double> row) const {
    return row.subspan(2 * num_suburbs() + num_locations() * (1 + num_classes()), num_suburbs());
  }
  double& city_fee(std::span<double> row) const { return row[size() - num_metrics() - 1]; }  // priced_city() only
  std::span<double> metrics(std::span<double> row) const { return row.subspan(size() - num_metrics()); }

 private:
  std::vector<std::string> suburbs_;
  std::string city_;
  std::vector<std::string> classes_;
  std::vector<std::string> metrics_;
  bool priced_city_ = false;
  std::vector<std::string> names_;
};

}  // namespace ergopark::loop
