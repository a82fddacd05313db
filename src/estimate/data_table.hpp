#pragma once
// A table of survey data in Biogeme's "wide" layout: a header row of column names, then one row per
// choice, every cell a number. Separated by commas (CSV) or by tabs / spaces (Biogeme's swissmetro.dat);
// the header decides: a comma in it makes the file CSV. Columns are stored contiguously, so a compiled
// expression evaluates over a whole column at once (model.hpp).
#include <cstddef>
#include <string>
#include <vector>

namespace ergopark::estimate {

struct DataTable {
  std::string file;                           // for messages
  std::vector<std::string> names;             // column names, in the file's order
  std::vector<std::vector<double>> columns;   // columns[c][r]
  std::vector<int> lines;                     // the file's line (1-based) of row r
  std::vector<std::vector<int>> cell_columns; // 1-based character column of cell (r, c), for messages

  std::size_t rows() const { return lines.size(); }
  // The index of the column `name`, or -1.
  int find(const std::string& name) const;
};

// Reads `path`. Throws scenario::InputError naming file, line and column for an unreadable file, an
// empty or duplicate column name, a row with another number of cells than the header, or a cell that is
// not a finite number.
DataTable read_table(const std::string& path);

// The same from text already read (`file` names it in messages).
DataTable parse_table(const std::string& text, const std::string& file);

}  // namespace ergopark::estimate
