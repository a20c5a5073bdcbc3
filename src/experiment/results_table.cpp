#include <cmath>
#include <cstdio>
#include <fvp/core/atomic_write.hpp>
#include <fvp/experiment/results_table.hpp>
#include <fvp/io/csv.hpp>
#include <sstream>

namespace fvp::experiment {
namespace {

struct Row {
  const char* name;
  const char* unit;
  int decimals;
  double (*ours)(const MethodColumn&);
  std::optional<double> (*paper)(const std::string& method);
};

template <double Metrics::*field>
double pooled(const MethodColumn& column) {
  return column.metrics.*field;
}

template <double Metrics::*field>
std::optional<double> paperMetric(const std::string& method) {
  if (const auto paper = paperFigures(method)) return (*paper).*field;
  return std::nullopt;
}

const Row kRows[] = {
    {"MP", "%", 1, pooled<&Metrics::mp>, paperMetric<&Metrics::mp>},
    {"MAE", "mm", 3, pooled<&Metrics::mae_mm>, paperMetric<&Metrics::mae_mm>},
    {"MAPE", "%", 2, pooled<&Metrics::mape>, paperMetric<&Metrics::mape>},
    {"R2", "", 3, pooled<&Metrics::r2>, paperMetric<&Metrics::r2>},
    {"MNI", "", 2, [](const MethodColumn& c) { return c.mni; }, paperMni},
};

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "–";
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

}  // namespace

std::optional<Metrics> paperFigures(const std::string& method) {
  // Freeman and Kantor, Table I, simulated columns: MP, MAE, MAPE, R^2.
  static const std::map<std::string, Metrics> table = {
      {"fvp", {95.8, 0.613, 6.17, 0.907, 0, 0, 0}},
      {"nag-fvp", {87.5, 0.983, 9.92, 0.746, 0, 0, 0}},
      {"sm-fvp-lr", {90.7, 0.834, 8.33, 0.824, 0, 0, 0}},
      {"sm-fvp-hr", {88.0, 1.43, 12.9, 0.534, 0, 0, 0}},
      {"rvp-lr", {95.4, 0.841, 8.36, 0.767, 0, 0, 0}},
      {"rvp-hr", {80.0, 1.44, 13.1, 0.575, 0, 0, 0}},
      {"rs", {88.4, 1.40, 13.2, 0.519, 0, 0, 0}},
      {"eds", {85.8, 1.44, 13.1, 0.524, 0, 0, 0}},
  };
  const auto it = table.find(method);
  if (it == table.end()) return std::nullopt;
  return it->second;
}

std::optional<double> paperMni(const std::string& method) {
  // The commented-out draft of Table I in the paper's source; the other
  // variants' cells there read TBD.
  static const std::map<std::string, double> mni = {{"fvp", 7.07}, {"rs", 7.65}, {"eds", 6.0}};
  const auto it = mni.find(method);
  if (it == mni.end()) return std::nullopt;
  return it->second;
}

void writeTableCsv(const std::filesystem::path& file, const std::vector<MethodColumn>& columns) {
  std::vector<std::string> header = {"metric"};
  for (const auto& column : columns) header.push_back(column.method);
  CsvTable table(header);
  for (const Row& row : kRows) {
    std::vector<std::string> cells = {row.name};
    for (const auto& column : columns) {
      const double value = row.ours(column);
      cells.push_back(std::isfinite(value) ? formatNumber(value) : "nan");
    }
    table.addRow(cells);
  }
  table.write(file);
}

std::string tableMarkdown(const std::vector<MethodColumn>& columns) {
  std::ostringstream out;
  out << "| metric |";
  for (const auto& column : columns) out << " " << column.method << " |";
  out << "\n|---|";
  for (std::size_t i = 0; i < columns.size(); ++i) out << "---|";
  out << "\n";
  for (const Row& row : kRows) {
    out << "| " << row.name << (*row.unit ? std::string(" (") + row.unit + ")" : "") << " |";
    for (const auto& column : columns) {
      out << " " << fixed(row.ours(column), row.decimals);
      if (const auto paper = row.paper(column.method))
        out << " (paper " << fixed(*paper, row.decimals) << ")";
      out << " |";
    }
    out << "\n";
  }
  out << "| trials |";
  for (const auto& column : columns) out << " " << column.trials << " |";
  out << "\n| fruitlets matched / true |";
  for (const auto& column : columns)
    out << " " << column.metrics.matched << " / " << column.metrics.gt << " |";
  out << "\n";
  return out.str();
}

}  // namespace fvp::experiment
