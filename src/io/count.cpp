#include "io/count.hpp"

#include <charconv>
#include <string>

namespace ergopark::io {

std::string range_problem(std::uint64_t value, CountRange range) {
  if (value >= range.min && value <= range.max) return "";
  return "expected " + std::to_string(range.min) + " to " + std::to_string(range.max) + " " + range.units + ", found " +
         std::to_string(value);
}

std::string count_problem(std::string_view text, CountRange range, std::uint64_t& value) {
  const std::string expected = "expected a whole number from " + std::to_string(range.min) + " to " + std::to_string(range.max);
  // from_chars into an unsigned type takes no sign and reports overflow, unlike strtoull.
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error == std::errc::invalid_argument || end != text.data() + text.size())
    return expected + ", found '" + std::string(text) + "'";
  if (error == std::errc::result_out_of_range) return expected + ", found " + std::string(text) + " (too large)";
  return range_problem(value, range);
}

}  // namespace ergopark::io
