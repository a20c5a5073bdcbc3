#pragma once
// The sizing tables (docs/design.md#sizing-tables) as typed rows, and metrics.json.

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <vector>

namespace fvp {

struct CentroidRow {  // centroids.csv: frame,detection,x,y,z,points
  int frame = 0;
  int detection = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres, unregistered
  int points = 0;
};

struct RegistrationRow {  // registration.csv: frame,dx,dy,dz
  int frame = 0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // camera frame, metres
};

struct AssociationRow {  // associations.csv: frame,detection,fruitlet
  int frame = 0;
  int detection = 0;
  int fruitlet = -1;  // -1 = dropped
};

struct EllipseRow {  // ellipses.csv
  int frame = 0;
  int detection = 0;
  double cx = 0, cy = 0;              // pixels
  double major_px = 0, minor_px = 0;  // full axis lengths, pixels
  double angle_deg = 0;
  double disparity_px = 0;
  double size_mm = 0;
  /// Mask pixels / ellipse area: about 1 for a whole fruitlet, lower when the
  /// mask holds more than one (two touching fruitlets of one colour, a stray
  /// fragment). Optional column; 1 when absent.
  double fill = 1;
  /// The size from an ellipse fitted only to the outline that is not an
  /// occlusion edge (fitDetectionEllipse), and its standard error from the
  /// fit residual; NaN when not fitted. Optional columns; NaN when absent.
  double partial_mm = std::numeric_limits<double>::quiet_NaN();
  double partial_se_mm = std::numeric_limits<double>::quiet_NaN();
};

struct SizeRow {  // sizes.csv: fruitlet,size_mm,views,frame,detection,x,y,z,partial,se_mm
  int fruitlet = 0;
  double size_mm = 0;
  int views = 0;
  int frame = 0;  // the view that set the size
  int detection = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres, registered
  /// Sized from partial views (never seen whole). Optional column; 0 when absent.
  bool partial = false;
  /// Standard error of size_mm. Optional column; NaN when absent.
  double se_mm = std::numeric_limits<double>::quiet_NaN();
};

struct Metrics {  // metrics.json
  double mp = 0;  // % of ground-truth fruitlets matched
  double mae_mm = 0;
  double mape = 0;  // %
  double r2 = 0;
  int gt = 0;
  int matched = 0;
  int spurious = 0;
};

std::vector<CentroidRow> readCentroids(const std::filesystem::path& file);
void writeCentroids(const std::filesystem::path& file, const std::vector<CentroidRow>& rows);
std::vector<RegistrationRow> readRegistration(const std::filesystem::path& file);
void writeRegistration(const std::filesystem::path& file, const std::vector<RegistrationRow>& rows);
std::vector<AssociationRow> readAssociations(const std::filesystem::path& file);
void writeAssociations(const std::filesystem::path& file, const std::vector<AssociationRow>& rows);
std::vector<EllipseRow> readEllipses(const std::filesystem::path& file);
void writeEllipses(const std::filesystem::path& file, const std::vector<EllipseRow>& rows);
std::vector<SizeRow> readSizes(const std::filesystem::path& file);
void writeSizes(const std::filesystem::path& file, const std::vector<SizeRow>& rows);

Metrics readMetrics(const std::filesystem::path& file);
void writeMetrics(const std::filesystem::path& file, const Metrics& metrics);

}  // namespace fvp
