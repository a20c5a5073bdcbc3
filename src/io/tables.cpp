#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/io/tables.hpp>
#include <regex>
#include <sstream>

namespace fvp {
namespace fs = std::filesystem;

namespace {

std::string cell(double v) { return formatNumber(v); }
std::string cell(int v) { return std::to_string(v); }

Eigen::Vector3d position(const CsvTable& t, std::size_t r) {
  return {t.number(r, "x"), t.number(r, "y"), t.number(r, "z")};
}

}  // namespace

std::vector<CentroidRow> readCentroids(const fs::path& file) {
  const auto t = CsvTable::read(file, {"frame", "detection", "x", "y", "z", "points"});
  std::vector<CentroidRow> rows;
  for (std::size_t r = 0; r < t.size(); ++r)
    rows.push_back(
        {t.integer(r, "frame"), t.integer(r, "detection"), position(t, r), t.integer(r, "points")});
  return rows;
}

void writeCentroids(const fs::path& file, const std::vector<CentroidRow>& rows) {
  CsvTable t({"frame", "detection", "x", "y", "z", "points"});
  for (const auto& c : rows)
    t.addRow({cell(c.frame), cell(c.detection), cell(c.position.x()), cell(c.position.y()),
              cell(c.position.z()), cell(c.points)});
  t.write(file);
}

std::vector<RegistrationRow> readRegistration(const fs::path& file) {
  const auto t = CsvTable::read(file, {"frame", "dx", "dy", "dz"});
  std::vector<RegistrationRow> rows;
  for (std::size_t r = 0; r < t.size(); ++r)
    rows.push_back(
        {t.integer(r, "frame"), {t.number(r, "dx"), t.number(r, "dy"), t.number(r, "dz")}});
  return rows;
}

void writeRegistration(const fs::path& file, const std::vector<RegistrationRow>& rows) {
  CsvTable t({"frame", "dx", "dy", "dz"});
  for (const auto& g : rows)
    t.addRow({cell(g.frame), cell(g.offset.x()), cell(g.offset.y()), cell(g.offset.z())});
  t.write(file);
}

std::vector<AssociationRow> readAssociations(const fs::path& file) {
  const auto t = CsvTable::read(file, {"frame", "detection", "fruitlet"});
  std::vector<AssociationRow> rows;
  for (std::size_t r = 0; r < t.size(); ++r)
    rows.push_back({t.integer(r, "frame"), t.integer(r, "detection"), t.integer(r, "fruitlet")});
  return rows;
}

void writeAssociations(const fs::path& file, const std::vector<AssociationRow>& rows) {
  CsvTable t({"frame", "detection", "fruitlet"});
  for (const auto& a : rows) t.addRow({cell(a.frame), cell(a.detection), cell(a.fruitlet)});
  t.write(file);
}

std::vector<EllipseRow> readEllipses(const fs::path& file) {
  const auto t = CsvTable::read(file, {"frame", "detection", "cx", "cy", "major_px", "minor_px",
                                       "angle_deg", "disparity_px", "size_mm"});
  const bool has_fill = t.has("fill");
  const bool has_partial = t.has("partial_mm") && t.has("partial_se_mm");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<EllipseRow> rows;
  for (std::size_t r = 0; r < t.size(); ++r)
    rows.push_back({t.integer(r, "frame"), t.integer(r, "detection"), t.number(r, "cx"),
                    t.number(r, "cy"), t.number(r, "major_px"), t.number(r, "minor_px"),
                    t.number(r, "angle_deg"), t.number(r, "disparity_px"), t.number(r, "size_mm"),
                    has_fill ? t.number(r, "fill") : 1.0,
                    has_partial ? t.number(r, "partial_mm") : nan,
                    has_partial ? t.number(r, "partial_se_mm") : nan});
  return rows;
}

void writeEllipses(const fs::path& file, const std::vector<EllipseRow>& rows) {
  CsvTable t({"frame", "detection", "cx", "cy", "major_px", "minor_px", "angle_deg", "disparity_px",
              "size_mm", "fill", "partial_mm", "partial_se_mm"});
  for (const auto& e : rows)
    t.addRow({cell(e.frame), cell(e.detection), cell(e.cx), cell(e.cy), cell(e.major_px),
              cell(e.minor_px), cell(e.angle_deg), cell(e.disparity_px), cell(e.size_mm),
              cell(e.fill), cell(e.partial_mm), cell(e.partial_se_mm)});
  t.write(file);
}

std::vector<SizeRow> readSizes(const fs::path& file) {
  const auto t =
      CsvTable::read(file, {"fruitlet", "size_mm", "views", "frame", "detection", "x", "y", "z"});
  const bool has_partial = t.has("partial"), has_se = t.has("se_mm");
  std::vector<SizeRow> rows;
  for (std::size_t r = 0; r < t.size(); ++r)
    rows.push_back({t.integer(r, "fruitlet"), t.number(r, "size_mm"), t.integer(r, "views"),
                    t.integer(r, "frame"), t.integer(r, "detection"), position(t, r),
                    has_partial && t.integer(r, "partial") != 0,
                    has_se ? t.number(r, "se_mm") : std::numeric_limits<double>::quiet_NaN()});
  return rows;
}

void writeSizes(const fs::path& file, const std::vector<SizeRow>& rows) {
  CsvTable t(
      {"fruitlet", "size_mm", "views", "frame", "detection", "x", "y", "z", "partial", "se_mm"});
  for (const auto& s : rows)
    t.addRow({cell(s.fruitlet), cell(s.size_mm), cell(s.views), cell(s.frame), cell(s.detection),
              cell(s.position.x()), cell(s.position.y()), cell(s.position.z()),
              cell(s.partial ? 1 : 0), cell(s.se_mm)});
  t.write(file);
}

Metrics readMetrics(const fs::path& file) {
  const std::string text = readText(file);
  const auto value = [&](const std::string& key) {
    std::smatch m;
    const std::regex pattern("\"" + key + "\"\\s*:\\s*(null|[-+0-9.eE]+)");
    if (!std::regex_search(text, m, pattern)) throw Error(file, "missing key '" + key + "'");
    return m[1] == "null" ? std::nan("") : std::stod(m[1]);
  };
  Metrics metrics;
  metrics.mp = value("mp");
  metrics.mae_mm = value("mae_mm");
  metrics.mape = value("mape");
  metrics.r2 = value("r2");
  metrics.gt = static_cast<int>(value("gt"));
  metrics.matched = static_cast<int>(value("matched"));
  metrics.spurious = static_cast<int>(value("spurious"));
  return metrics;
}

void writeMetrics(const fs::path& file, const Metrics& m) {
  // JSON has no NaN: a metric that is undefined (no match) is written as null.
  const auto number = [](double v) { return std::isfinite(v) ? formatNumber(v) : "null"; };
  std::ostringstream out;
  out << "{\"mp\": " << number(m.mp) << ", \"mae_mm\": " << number(m.mae_mm)
      << ", \"mape\": " << number(m.mape) << ", \"r2\": " << number(m.r2) << ", \"gt\": " << m.gt
      << ", \"matched\": " << m.matched << ", \"spurious\": " << m.spurious << "}\n";
  writeTextAtomic(file, out.str());
}

}  // namespace fvp
