#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/io/tables.hpp>
#include <limits>
#include <set>
#include <sstream>

namespace fvp {
namespace fs = std::filesystem;

namespace {

std::string cell(double v) { return formatNumber(v); }
std::string cell(int v) { return std::to_string(v); }

// The documented ranges of the table columns (docs/input-limits.md).
constexpr int kMaxFrame = 999999;     // frame names have six digits
constexpr int kMaxDetection = 65535;  // 16-bit mask labels
const Range kWorldMetres = Range::closed(-1e4, 1e4);
const Range kOffsetMetres = Range::closed(-10, 10);
const Range kSizeMm = Range::positive(1000);

Eigen::Vector3d position(const CsvTable& t, std::size_t r) {
  return {t.number(r, "x", kWorldMetres), t.number(r, "y", kWorldMetres),
          t.number(r, "z", kWorldMetres)};
}

int frameOf(const CsvTable& t, std::size_t r) { return t.integer(r, "frame", 0, kMaxFrame); }
int detectionOf(const CsvTable& t, std::size_t r) {
  return t.integer(r, "detection", 0, kMaxDetection);
}

// Rows must be unique by `key`: a repeated row would count a view twice.
template <class Key>
void requireUnique(std::set<Key>& seen, const Key& key, const CsvTable& t, std::size_t r,
                   const std::string& what) {
  if (!seen.insert(key).second)
    throw Error(t.file(), "line " + std::to_string(r + 2) + ": a second row for " + what);
}

std::string frameDetection(int frame, int detection) {
  return "frame " + std::to_string(frame) + ", detection " + std::to_string(detection);
}

}  // namespace

std::vector<CentroidRow> readCentroids(const fs::path& file) {
  const auto t = CsvTable::read(file, {"frame", "detection", "x", "y", "z", "points"});
  std::vector<CentroidRow> rows;
  std::set<std::pair<int, int>> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const CentroidRow c{frameOf(t, r), detectionOf(t, r), position(t, r),
                        t.integer(r, "points", 0, std::numeric_limits<int>::max())};
    requireUnique(seen, {c.frame, c.detection}, t, r, frameDetection(c.frame, c.detection));
    rows.push_back(c);
  }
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
  std::set<int> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const RegistrationRow g{frameOf(t, r),
                            {t.number(r, "dx", kOffsetMetres), t.number(r, "dy", kOffsetMetres),
                             t.number(r, "dz", kOffsetMetres)}};
    requireUnique(seen, g.frame, t, r, "frame " + std::to_string(g.frame));
    rows.push_back(g);
  }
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
  std::set<std::pair<int, int>> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const AssociationRow a{frameOf(t, r), detectionOf(t, r),
                           t.integer(r, "fruitlet", -1, std::numeric_limits<int>::max())};
    requireUnique(seen, {a.frame, a.detection}, t, r, frameDetection(a.frame, a.detection));
    rows.push_back(a);
  }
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
  const Range pixels = Range::nonNegative(1e6);
  const bool has_partial = t.has("partial_mm") && t.has("partial_se_mm");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<EllipseRow> rows;
  std::set<std::pair<int, int>> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const EllipseRow e{frameOf(t, r),
                       detectionOf(t, r),
                       t.number(r, "cx", Range::closed(-1e6, 1e6)),
                       t.number(r, "cy", Range::closed(-1e6, 1e6)),
                       t.number(r, "major_px", pixels),
                       t.number(r, "minor_px", pixels),
                       t.number(r, "angle_deg", Range::closed(-360, 360)),
                       t.number(r, "disparity_px", pixels),
                       t.number(r, "size_mm", kSizeMm),
                       has_fill ? t.number(r, "fill", Range::nonNegative(10)) : 1.0,
                       has_partial ? t.numberOrNan(r, "partial_mm") : nan,
                       has_partial ? t.numberOrNan(r, "partial_se_mm") : nan};
    requireUnique(seen, {e.frame, e.detection}, t, r, frameDetection(e.frame, e.detection));
    rows.push_back(e);
  }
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
  std::set<int> seen;
  for (std::size_t r = 0; r < t.size(); ++r) {
    const SizeRow s{t.integer(r, "fruitlet", 0, std::numeric_limits<int>::max()),
                    t.number(r, "size_mm", kSizeMm),
                    t.integer(r, "views", 1, std::numeric_limits<int>::max()),
                    frameOf(t, r),
                    detectionOf(t, r),
                    position(t, r),
                    has_partial && t.integer(r, "partial", 0, 1) != 0,
                    has_se ? t.numberOrNan(r, "se_mm") : std::numeric_limits<double>::quiet_NaN()};
    requireUnique(seen, s.fruitlet, t, r, "fruitlet " + std::to_string(s.fruitlet));
    rows.push_back(s);
  }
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

namespace {

// The value text after "<key>": in the flat JSON object writeMetrics emits.
// A small scanner rather than std::regex: fvp reads only its own output, and
// <regex> trips GCC 12's -Wmaybe-uninitialized in the sanitizer build.
std::string jsonValue(const std::string& text, const std::string& key, const fs::path& file) {
  const std::string quoted = "\"" + key + "\"";
  const auto at = text.find(quoted);
  if (at == std::string::npos) throw Error(file, "missing key '" + key + "'");
  auto begin = text.find_first_not_of(" \t\r\n", at + quoted.size());
  if (begin == std::string::npos || text[begin] != ':')
    throw Error(file, "key '" + key + "' has no value");
  begin = text.find_first_not_of(" \t\r\n", begin + 1);
  const auto end = text.find_first_of(",} \t\r\n", begin);
  return begin == std::string::npos ? "" : text.substr(begin, end - begin);
}

}  // namespace

Metrics readMetrics(const fs::path& file) {
  const std::string text = readText(file);
  const auto value = [&](const std::string& key) {
    const std::string v = jsonValue(text, key, file);
    if (v == "null") return std::nan("");
    char* end = nullptr;
    const double number = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(number))
      throw Error(file, "key '" + key + "': not a number: '" + v + "'");
    return number;
  };
  const auto count = [&](const std::string& key) {
    const double v = value(key);
    if (!(v >= 0 && v <= std::numeric_limits<int>::max()) || v != std::floor(v))
      throw Error(file, "key '" + key + "': not a count: '" + jsonValue(text, key, file) + "'");
    return static_cast<int>(v);
  };
  Metrics metrics;
  metrics.mp = value("mp");
  metrics.mae_mm = value("mae_mm");
  metrics.mape = value("mape");
  metrics.r2 = value("r2");
  metrics.gt = count("gt");
  metrics.matched = count("matched");
  metrics.spurious = count("spurious");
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
