#pragma once
// Table I: pooled metrics per planner variant beside the paper's figures.

#include <filesystem>
#include <fvp/io/tables.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fvp::experiment {

/// The paper's Table I (simulation) for a method, when it has a column there.
std::optional<Metrics> paperFigures(const std::string& method);

/// The paper's MNI (mean number of images per trial), where its draft Table I
/// gives one: FVP 7.07, RS 7.65, EDS 6.
std::optional<double> paperMni(const std::string& method);

/// One column of the table: a method and its pooled metrics over `trials`.
struct MethodColumn {
  std::string method;
  Metrics metrics;
  int trials = 0;
  double mni = 0;  // mean images per trial, the initial view included
};

/// RESULTS/table.csv: first column `metric` with rows MP, MAE, MAPE, R2, MNI, then
/// one column per method named as its config.
void writeTableCsv(const std::filesystem::path& file, const std::vector<MethodColumn>& columns);

/// RESULTS/table.md: the Table I layout (rows MP, MAE, MAPE, R2, MNI; a column per
/// method) with ours and the paper's figure in each cell.
std::string tableMarkdown(const std::vector<MethodColumn>& columns);

}  // namespace fvp::experiment
