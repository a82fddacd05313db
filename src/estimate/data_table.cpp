#include "estimate/data_table.hpp"

#include "scenario/input_error.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <set>
#include <string_view>

namespace ergopark::estimate {
namespace {

using scenario::InputError;
using scenario::Problem;

struct Cell {
  std::string_view text;
  int column;  // 1-based character column
};

// The cells of one line: split at every comma (CSV), or at runs of tabs and spaces.
std::vector<Cell> split(std::string_view line, bool csv) {
  std::vector<Cell> cells;
  std::size_t i = 0;
  if (csv) {
    for (;;) {
      const std::size_t end = std::min(line.find(',', i), line.size());
      std::string_view t = line.substr(i, end - i);
      std::size_t lead = 0;
      while (lead < t.size() && (t[lead] == ' ' || t[lead] == '\t')) ++lead;
      t.remove_prefix(lead);
      while (!t.empty() && (t.back() == ' ' || t.back() == '\t')) t.remove_suffix(1);
      cells.push_back({t, static_cast<int>(i + lead) + 1});
      if (end == line.size()) break;
      i = end + 1;
    }
    return cells;
  }
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i == line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    cells.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return cells;
}

std::string_view unquoted(std::string_view t) {
  if (t.size() >= 2 && t.front() == '"' && t.back() == '"') return t.substr(1, t.size() - 2);
  return t;
}

}  // namespace

int DataTable::find(const std::string& name) const {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

DataTable parse_table(const std::string& text, const std::string& file) {
  DataTable t;
  t.file = file;
  std::vector<Problem> problems;
  const auto problem = [&](int line, int column, std::string message) {
    // A file with a systematic fault (a wrong separator) would give one line per row: the first few say it.
    if (problems.size() < 5) problems.push_back(Problem{file, line, column, "", std::move(message)});
  };
  std::size_t start = 0;
  int line_number = 0;
  bool csv = false, header = true;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    start = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
    if (header) {
      header = false;
      csv = line.find(',') != std::string_view::npos;
      std::set<std::string> seen;
      for (const Cell& c : split(line, csv)) {
        const std::string name(unquoted(c.text));
        if (name.empty()) problem(line_number, c.column, "expected a column name, found an empty header cell");
        else if (!seen.insert(name).second) problem(line_number, c.column, fmt::format("column '{}' named twice", name));
        t.names.push_back(name);
      }
      t.columns.resize(t.names.size());
      continue;
    }
    const std::vector<Cell> cells = split(line, csv);
    if (cells.size() != t.names.size()) {
      problem(line_number, 1, fmt::format("expected {} cells (as the header names), found {}", t.names.size(), cells.size()));
      continue;
    }
    std::vector<int> where(cells.size());
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string_view cell = unquoted(cells[c].text);
      double value = 0.0;
      const auto [end_ptr, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
      if (error != std::errc() || end_ptr != cell.data() + cell.size() || cell.empty() || !std::isfinite(value))
        problem(line_number, cells[c].column,
                fmt::format("column {}: expected a number, found '{}'", t.names[c], std::string(cell.substr(0, 40))));
      t.columns[c].push_back(value);
      where[c] = cells[c].column;
    }
    t.lines.push_back(line_number);
    t.cell_columns.push_back(std::move(where));
  }
  if (t.names.empty()) problem(0, 0, "expected a header row of column names, found an empty file");
  else if (t.lines.empty() && problems.empty()) problem(0, 0, "expected rows of data after the header, found none");
  if (!problems.empty()) throw InputError(problems);
  return t;
}

DataTable read_table(const std::string& path) {
  return parse_table(scenario::read_input_file(path, "cannot read the data file"), path);
}

}  // namespace ergopark::estimate
