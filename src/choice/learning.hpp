#pragma once
// Day-to-day learning (as in SUMO's iterative assignment): attributes of a class whose values come from
// what the plant measured the previous day instead of staying the scenario's fixed numbers. For a measured
// attribute a of class c at location l,
//   X_a,l[0] = the scenario's value,   X_a,l[k] = (1 - w_a) X_a,l[k-1] + w_a m_a,l[k-1]
// where m_a,l[k-1] is the plant's measurement of day k-1 (a location nobody's measurement reached that day
// keeps its value). Its utility term gamma_a,l X_a,l[k] replaces gamma_a,l X_a,l[0] in the class's
// attribute utility, so the choice adds gamma_a,l (X_a,l[k] - X_a,l[0]). See docs/sumo-plants.md, "Persons".
#include <span>
#include <string>
#include <vector>

namespace ergopark::choice {

// What the plant can measure, per location, of the commuters who chose it.
enum class Measure {
  travel_time_min,  // mean minutes door to door (with persons; else by car to the car park)
  charge_kwh,       // mean kWh charged by the electric cars that parked (SUMO's battery device)
};

struct MeasuredAttribute {
  Measure measure = Measure::travel_time_min;
  double smoothing = 1.0;       // w in (0, 1]
  std::vector<double> weight;   // gamma_a,l per location, City last
  std::vector<double> initial;  // X_a,l[0] per location
};

// The smoothing update of one value.
double smoothed(double previous, double measured, double smoothing);

struct DriverClass;

// The learned values of every class's measured attributes over one run.
class Learning {
 public:
  explicit Learning(std::span<const DriverClass> classes);
  // Classes in force from now on (an event): their attributes keep what was learned of the same measure.
  void adopt(std::span<const DriverClass> classes);

  // Ends a day: measured[l] = the day's sum of the measure over the count[l] commuters who chose l.
  void end_day(Measure measure, std::span<const double> sums, std::span<const double> counts);
  // The utility the learned values add, per location, for class c (zero at the initial values).
  std::span<const double> utility_shift(std::size_t c) const { return shift_[c]; }

 private:
  void update_shifts();

  struct Learned {
    MeasuredAttribute attribute;
    std::vector<double> value;  // X_a,l[k]
  };
  std::vector<std::vector<Learned>> classes_;  // per class
  std::vector<std::vector<double>> shift_;     // per class, per location
};

}  // namespace ergopark::choice
