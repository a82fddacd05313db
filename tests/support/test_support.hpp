#pragma once
// Helpers shared by ergopark's tests: the paper's driver classes and paths into the source tree.
#include "choice/population.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ergopark::test_support {

// ERGOPARK_SOURCE_DIR is set by tests/CMakeLists.txt to the project's source directory.
inline std::filesystem::path source_path(const std::string& relative) {
  return std::filesystem::path(ERGOPARK_SOURCE_DIR) / relative;
}

// The paper's Section IV drivers: 20 electric and 80 combustion cars, gamma_j0 = 10, bias 35.
inline std::vector<choice::DriverClass> paper_classes() {
  return {
      choice::DriverClass{"electric", 20, {10.0, 10.0}, {-62.28, -66.0, -53.12}, 35.0, {}},
      choice::DriverClass{"combustion", 80, {10.0, 10.0}, {-51.5, -61.0, -35.0}, 35.0, {}},
  };
}

}  // namespace ergopark::test_support
