#pragma once
// A policy: what each suburb's authority offers, given what it measured. The block between the filters
// and the drivers in the paper's Fig. 2, which the paper fills with lag controllers; a city might
// instead use a fixed incentive, an occupancy-band rule in the manner of SFpark, or nothing.
//
// Like every block here, a Policy is an immutable description and its state lives with the caller
// (loop::LoopState), so one description serves every run of an ensemble. At step k the loop gives it
// the references r_j, the filtered measurements yhat_j and the errors e_j = r_j - yhat_j (and the
// City's reference and filtered occupancy), and it writes its offer (the incentives pi_j[k], and the
// change f[k] of the City's parking fee if it prices the City) and its next state.
//
// Adding a policy: its class in src/policy/ (which knows no YAML, so the loop below the scenario reader
// can hold it), its `parse_*` reader and one line of the registry in src/scenario/policies.cpp, and its
// tests.
#include <cstddef>
#include <span>
#include <string>

namespace ergopark::policy {

struct Inputs {
  std::span<const double> reference;  // r_j[k]
  std::span<const double> filtered;   // yhat_j[k]
  std::span<const double> error;      // e_j[k] = r_j[k] - yhat_j[k]
  double city_reference;              // r_C[k]; NaN unless the scenario sets the City's reference
  double city_filtered;               // yhat_C[k], the City's filtered occupancy
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::size_t nstates() const { return 0; }
  // The state a run starts in (zeros unless the policy says otherwise); x has nstates() entries.
  virtual void initial_state(std::span<double> x) const;
  // The offer of step k from the state x: pi_j[k] into offer[j] (j < M), and the City's fee change into
  // offer[M] (it arrives 0; only a policy that prices_city() writes it). Writes the next state into
  // x_next (no overlap).
  virtual void act(std::size_t k, const Inputs& in, std::span<const double> x, std::span<double> x_next,
                   std::span<double> offer) const = 0;
  // Whether it steers the City's occupancy to the City's reference (the loop refuses it if there is none).
  virtual bool regulates_city() const { return false; }
  // Whether its actuator is the City's parking fee (the signals then carry fee.<city>).
  virtual bool prices_city() const { return false; }
  // Whether Theorem 1 covers it: a linear time-invariant system from errors to incentives (limits
  // aside), whose stability `check` can then judge.
  virtual bool linear_time_invariant() const = 0;
  // One line for `check`: what the policy does.
  virtual std::string describe() const = 0;
};

}  // namespace ergopark::policy
