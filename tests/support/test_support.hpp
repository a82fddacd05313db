#pragma once
// Helpers shared by ergopark's tests: the paper's driver classes, its lag controller by hand, and
// paths into the source tree.
#include "choice/population.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ergopark::test_support {

// ERGOPARK_SOURCE_DIR is set by tests/CMakeLists.txt to the project's source directory.
inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(ERGOPARK_SOURCE_DIR) / relative;
}

#ifdef ERGOPARK_SCRATCH_DIR
// Where a test writes its files: a folder of the build tree (its CMakeLists.txt sets
// ERGOPARK_SCRATCH_DIR), not /tmp, where the tests of another clone or build would use the same names.
inline std::filesystem::path scratch_path(const std::string& name) {
  std::filesystem::create_directories(ERGOPARK_SCRATCH_DIR);
  return std::filesystem::path(ERGOPARK_SCRATCH_DIR) / name;
}
#endif

// The paper's Section IV drivers: 20 electric and 80 combustion cars, gamma_j0 = 10, bias 35.
inline std::vector<choice::DriverClass> paper_classes() {
  return {
      choice::DriverClass{"electric", 20, {10.0, 10.0}, {-62.28, -66.0, -53.12}, 35.0, {}, {}, {}},
      choice::DriverClass{"combustion", 80, {10.0, 10.0}, {-51.5, -61.0, -35.0}, 35.0, {}, {}, {}},
  };
}

// The paper's lag controller as a difference equation: pi[k] = beta pi[k-1] + kappa (e[k] - alpha e[k-1]),
// with pi[-1] = e[-1] = 0.
inline std::vector<double> lag_by_hand(double alpha, double beta, double kappa, const std::vector<double>& e) {
  std::vector<double> pi;
  double pi_previous = 0.0, e_previous = 0.0;
  for (double ek : e) {
    const double pik = beta * pi_previous + kappa * (ek - alpha * e_previous);
    pi.push_back(pik);
    pi_previous = pik;
    e_previous = ek;
  }
  return pi;
}

}  // namespace ergopark::test_support
