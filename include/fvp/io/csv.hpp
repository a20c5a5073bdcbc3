#pragma once
// Header-first CSV tables (no quoting: fvp's tables hold numbers only).

#include <filesystem>
#include <fvp/core/checked_number.hpp>
#include <string>
#include <vector>

namespace fvp {

class CsvTable {
 public:
  CsvTable() = default;
  explicit CsvTable(std::vector<std::string> header) : header_(std::move(header)) {}

  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<std::string>>& rows() const { return rows_; }
  std::size_t size() const { return rows_.size(); }
  const std::filesystem::path& file() const { return file_; }

  /// Appends a row; it must have one cell per header column.
  void addRow(std::vector<std::string> cells);
  bool has(const std::string& name) const;
  /// Index of a column; fvp::Error naming `file_` when absent.
  std::size_t column(const std::string& name) const;
  /// Cell of row `row` in column `name`, parsed as a finite number; fvp::Error
  /// naming the file, line, column and cell when it is not one (or, given a
  /// range, when it lies outside it).
  double number(std::size_t row, const std::string& name) const;
  double number(std::size_t row, const std::string& name, const Range& range) const;
  /// A finite number, or NaN for the cell "nan": a value that does not apply
  /// (run.csv's gain of the first view). inf and other text stay errors.
  double numberOrNan(std::size_t row, const std::string& name) const;
  /// The same for a whole number that fits an int, optionally in [lo, hi].
  int integer(std::size_t row, const std::string& name) const;
  int integer(std::size_t row, const std::string& name, int lo, int hi) const;

  static CsvTable read(const std::filesystem::path& file,
                       const std::vector<std::string>& required_columns = {});
  void write(const std::filesystem::path& file) const;  // atomic

 private:
  std::filesystem::path file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

/// A number formatted for a table: shortest text that reads back exactly.
std::string formatNumber(double value);

}  // namespace fvp
