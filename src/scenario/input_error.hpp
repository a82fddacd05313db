#pragma once
// The one error type for bad input (scenario files, CLI values, SUMO files): each problem says where
// (file, line, column, key) and what (expected vs found). main prints one line per problem, exits 2.
#include <stdexcept>
#include <string>
#include <vector>

namespace ergopark::scenario {

struct Problem {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based; 0 when unknown
  std::string key;  // dotted path, e.g. suburbs[1].controller.beta
  std::string message;
  std::string to_string() const;  // "file:line:col: key: message"
};

class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Problem> problems);
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

// The whole of an input file, bytes as they are (io::read_input: a regular file within its size limit);
// InputError "path: <unreadable>" if it cannot be opened, "path: <why>" if it is no such file.
std::string read_input_file(const std::string& path, const std::string& unreadable);

}  // namespace ergopark::scenario
