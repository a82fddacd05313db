#pragma once
// The one reader of counts, capacities and seeds, wherever they come from (the command line, a scenario,
// a layout.json, a checkpoint): decimal digits only, so no sign, fraction or exponent slips through, and
// a range per kind, so nothing wraps when it is narrowed to an int or a size.
#include <cstdint>
#include <string>
#include <string_view>

namespace ergopark::io {

// The values a count may take, and what it counts (for messages: "runs", "steps", ...).
struct CountRange {
  std::uint64_t min;
  std::uint64_t max;
  const char* units;
};

// The largest values are what one machine can hold: stats.csv keeps every step of every signal, and a
// process or thread count beyond these only thrashes.
inline constexpr CountRange kRuns{1, 1'000'000'000, "runs"};
inline constexpr CountRange kSteps{1, 100'000, "steps"};
inline constexpr CountRange kDays{kSteps.min, kSteps.max, "days"};
inline constexpr CountRange kThreads{1, 1024, "threads"};
inline constexpr CountRange kWorkers{1, 1024, "workers"};
inline constexpr CountRange kPoints{2, 1001, "points"};
inline constexpr CountRange kSeed{0, UINT64_MAX, "seeds"};
// One parking area's spaces (layout.json): the largest car parks hold a few tens of thousands.
inline constexpr CountRange kAreaSpaces{1, 1'000'000, "spaces"};

// "" when `text` is a whole number within range (stored in value), else what was expected and found.
std::string count_problem(std::string_view text, CountRange range, std::uint64_t& value);
// "" when value is within range, else what was expected and found.
std::string range_problem(std::uint64_t value, CountRange range);

}  // namespace ergopark::io
