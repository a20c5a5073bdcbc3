#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <limits>
#include <sstream>

namespace fvp {
namespace {

std::vector<std::string> splitLine(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

void CsvTable::addRow(std::vector<std::string> cells) {
  if (cells.size() != header_.size())
    throw Error(file_, "row of " + std::to_string(cells.size()) + " cells in a table of " +
                           std::to_string(header_.size()) + " columns");
  rows_.push_back(std::move(cells));
}

bool CsvTable::has(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) throw Error(file_, "missing column '" + name + "'");
  return static_cast<std::size_t>(it - header_.begin());
}

double CsvTable::number(std::size_t row, const std::string& name) const {
  const std::string& cell = rows_.at(row)[column(name)];
  const auto value = parseFinite(cell);
  if (!value)
    throw Error(file_, "line " + std::to_string(row + 2) + ", column '" + name +
                           "': not a finite number: '" + cell + "'");
  return *value;
}

double CsvTable::number(std::size_t row, const std::string& name, const Range& range) const {
  const double value = number(row, name);
  const std::string problem = rangeProblem(value, range);
  if (!problem.empty())
    throw Error(file_, "line " + std::to_string(row + 2) + ", column '" + name + "': " + problem);
  return value;
}

double CsvTable::numberOrNan(std::size_t row, const std::string& name) const {
  if (rows_.at(row)[column(name)] == "nan") return std::numeric_limits<double>::quiet_NaN();
  return number(row, name);
}

int CsvTable::integer(std::size_t row, const std::string& name) const {
  const double value = number(row, name);
  if (!fitsInt(value))
    throw Error(file_, "line " + std::to_string(row + 2) + ", column '" + name +
                           "': not an integer: '" + rows_[row][column(name)] + "'");
  return static_cast<int>(value);
}

int CsvTable::integer(std::size_t row, const std::string& name, int lo, int hi) const {
  const int value = integer(row, name);
  if (value < lo || value > hi)
    throw Error(file_, "line " + std::to_string(row + 2) + ", column '" + name +
                           "': " + rangeProblem(value, Range::closed(lo, hi)));
  return value;
}

CsvTable CsvTable::read(const std::filesystem::path& file,
                        const std::vector<std::string>& required_columns) {
  std::stringstream text(readText(file));
  std::string line;
  if (!std::getline(text, line)) throw Error(file, "empty table (no header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  CsvTable table(splitLine(line));
  table.file_ = file;
  for (const auto& name : required_columns) table.column(name);
  while (std::getline(text, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = splitLine(line);
    if (cells.size() != table.header_.size())
      throw Error(file, "line " + std::to_string(table.rows_.size() + 2) + " has " +
                            std::to_string(cells.size()) + " cells, header has " +
                            std::to_string(table.header_.size()));
    table.rows_.push_back(std::move(cells));
  }
  return table;
}

void CsvTable::write(const std::filesystem::path& file) const {
  std::ostringstream out;
  const auto writeLine = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << "\n";
  };
  writeLine(header_);
  for (const auto& row : rows_) writeLine(row);
  writeTextAtomic(file, out.str());
}

std::string formatNumber(double value) {
  char buffer[32];
  // %.17g round-trips every double; try shorter first for readable tables.
  for (int precision = 6; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace fvp
