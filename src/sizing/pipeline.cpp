#include <cmath>
#include <cstdio>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/sizing/pipeline.hpp>
#include <fvp/sizing/size_plot.hpp>
#include <map>
#include <utility>

namespace fvp {

namespace fs = std::filesystem;

namespace {

using DetectionKey = std::pair<int, int>;  // (frame, detection)

std::map<int, Eigen::Matrix3d> frameRotations(const CaptureFolder& capture,
                                              const std::vector<CentroidRow>& centroids) {
  std::map<int, Eigen::Matrix3d> rotations;
  for (const CentroidRow& c : centroids)
    if (!rotations.count(c.frame)) rotations[c.frame] = capture.pose(c.frame).linear();
  return rotations;
}

std::map<DetectionKey, Eigen::Vector3d> registeredByDetection(const SizingWorkspace& ws,
                                                              const SizingOptions& options) {
  const std::vector<CentroidRow> centroids = ensureCentroids(ws, options);
  const std::vector<RegistrationRow> registration = ensureRegistration(ws, options);
  const std::vector<Eigen::Vector3d> positions = withFile(ws.input("registration.csv"), [&] {
    return registeredPositions(ws.capture(), centroids, registration);
  });
  std::map<DetectionKey, Eigen::Vector3d> by_detection;
  for (std::size_t i = 0; i < centroids.size(); ++i)
    by_detection[{centroids[i].frame, centroids[i].detection}] = positions[i];
  return by_detection;
}

std::vector<EllipseRow> fitAssociatedEllipses(const CaptureFolder& capture,
                                              const std::vector<AssociationRow>& associations,
                                              const EllipseOptions& options) {
  std::map<int, std::vector<int>> detections_of_frame;
  for (const AssociationRow& a : associations)
    if (a.fruitlet >= 0) detections_of_frame[a.frame].push_back(a.detection);
  const double baseline = capture.camera().baseline();
  std::vector<EllipseRow> ellipses;
  for (const auto& [frame, detections] : detections_of_frame) {
    const cv::Mat labels = capture.mask(frame);
    const cv::Mat disparity = capture.disparity(frame);
    for (int detection : detections) {
      std::optional<EllipseRow> row =
          fitDetectionEllipse(labels, disparity, detection, baseline, options);
      if (!row) continue;
      row->frame = frame;
      ellipses.push_back(*row);
    }
  }
  return ellipses;
}

// The ellipses of the associated masks. A folder whose masks were dropped (a
// finished fvp-experiment trial) is sized again from its ellipses.csv.
std::vector<EllipseRow> associatedEllipses(const SizingWorkspace& ws,
                                           const std::vector<AssociationRow>& associations,
                                           const EllipseOptions& options) {
  if (ws.capture().frames(Stream::Mask).empty() && ws.hasInput("ellipses.csv"))
    return readEllipses(ws.input("ellipses.csv"));
  return fitAssociatedEllipses(ws.capture(), associations, options);
}

}  // namespace

SizingWorkspace::SizingWorkspace(const fs::path& capture, const std::optional<fs::path>& out)
    : capture_(CaptureFolder::open(capture)), out_(out ? *out : capture) {}

bool SizingWorkspace::hasInput(const std::string& name) const {
  return fs::exists(output(name)) || fs::exists(capture_.file(name));
}

fs::path SizingWorkspace::input(const std::string& name) const {
  if (fs::exists(output(name))) return output(name);
  if (fs::exists(capture_.file(name))) return capture_.file(name);
  throw Error(capture_.file(name), "no such table");
}

std::optional<fs::path> outputFolderFor(const fs::path& capture, const std::optional<fs::path>& out,
                                        bool several_captures) {
  if (!out) return std::nullopt;
  if (!several_captures) return *out;
  fs::path name = capture.filename();
  if (name.empty()) name = capture.parent_path().filename();  // "captures/a/"
  return *out / name;
}

std::string describeMetrics(const Metrics& m) {
  const auto number = [](double value, int decimals) {
    if (!std::isfinite(value)) return std::string("n/a");
    char text[32];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return std::string(text);
  };
  return "MP " + number(m.mp, 1) + "%  MAE " + number(m.mae_mm, 3) + " mm  MAPE " +
         number(m.mape, 2) + "%  R2 " + number(m.r2, 3) + "  (ground truth " +
         std::to_string(m.gt) + ", matched " + std::to_string(m.matched) + ", spurious " +
         std::to_string(m.spurious) + ")";
}

std::vector<RegistrationFrame> registrationFrames(const CaptureFolder& capture,
                                                  const std::vector<CentroidRow>& centroids) {
  std::map<int, RegistrationFrame> frames;
  for (const auto& [frame, rotation] : frameRotations(capture, centroids))
    frames[frame] = {frame, rotation, {}};
  for (const CentroidRow& c : centroids) frames[c.frame].centroids.push_back(c.position);
  std::vector<RegistrationFrame> ordered;
  for (auto& entry : frames) ordered.push_back(std::move(entry.second));
  return ordered;
}

std::vector<Eigen::Vector3d> registeredPositions(const CaptureFolder& capture,
                                                 const std::vector<CentroidRow>& centroids,
                                                 const std::vector<RegistrationRow>& registration) {
  std::map<int, Eigen::Vector3d> offset_of;
  for (const RegistrationRow& r : registration) offset_of[r.frame] = r.offset;
  const std::map<int, Eigen::Matrix3d> rotations = frameRotations(capture, centroids);
  std::vector<Eigen::Vector3d> positions;
  positions.reserve(centroids.size());
  for (const CentroidRow& c : centroids) {
    const auto it = offset_of.find(c.frame);
    if (it == offset_of.end())
      throw Error("no offset for frame " + std::to_string(c.frame) + ", which has centroids");
    const Eigen::Vector3d offset = it->second;
    positions.push_back(c.position + rotations.at(c.frame) * offset);
  }
  return positions;
}

std::vector<CentroidRow> writeCentroidsStep(const SizingWorkspace& ws,
                                            const SizingOptions& options) {
  options.validate();
  std::vector<CentroidRow> rows = captureCentroids(ws.capture(), options.centroids);
  writeCentroids(ws.output("centroids.csv"), rows);
  return rows;
}

RegistrationResult writeRegistrationStep(const SizingWorkspace& ws, const SizingOptions& options) {
  options.validate();
  const std::vector<RegistrationFrame> frames =
      registrationFrames(ws.capture(), ensureCentroids(ws, options));
  RegistrationResult result = registerFrames(frames, options.registration);
  std::vector<RegistrationRow> rows;
  for (std::size_t i = 0; i < frames.size(); ++i)
    rows.push_back({frames[i].frame, result.offsets[i]});
  writeRegistration(ws.output("registration.csv"), rows);
  return result;
}

std::vector<AssociationRow> writeAssociationStep(const SizingWorkspace& ws,
                                                 const SizingOptions& options) {
  options.validate();
  const std::vector<CentroidRow> centroids = ensureCentroids(ws, options);
  const std::vector<RegistrationRow> registration = ensureRegistration(ws, options);
  const std::vector<Eigen::Vector3d> positions = withFile(ws.input("registration.csv"), [&] {
    return registeredPositions(ws.capture(), centroids, registration);
  });
  std::vector<AssociationNode> nodes;
  for (std::size_t i = 0; i < centroids.size(); ++i)
    nodes.push_back({centroids[i].frame, centroids[i].detection, positions[i]});
  std::vector<AssociationRow> rows = associate(nodes, options.association);
  writeAssociations(ws.output("associations.csv"), rows);
  return rows;
}

std::vector<SizeRow> writeSizingStep(const SizingWorkspace& ws, const SizingOptions& options) {
  options.validate();
  const std::vector<AssociationRow> associations = ensureAssociations(ws, options);
  const std::map<DetectionKey, Eigen::Vector3d> registered = registeredByDetection(ws, options);
  std::vector<Eigen::Vector3d> positions;
  for (const AssociationRow& a : associations) {
    const auto it = registered.find({a.frame, a.detection});
    if (it == registered.end())
      throw Error(ws.input("associations.csv"), "frame " + std::to_string(a.frame) + " detection " +
                                                    std::to_string(a.detection) +
                                                    " has no centroid");
    positions.push_back(it->second);
  }
  const std::vector<EllipseRow> ellipses = associatedEllipses(ws, associations, options.ellipse);
  std::vector<SizeRow> sizes = finalSizes(associations, positions, ellipses, options.final_size);
  writeEllipses(ws.output("ellipses.csv"), ellipses);
  writeSizes(ws.output("sizes.csv"), sizes);
  return sizes;
}

std::vector<CentroidRow> ensureCentroids(const SizingWorkspace& ws, const SizingOptions& options) {
  options.validate();
  if (ws.hasInput("centroids.csv")) return readCentroids(ws.input("centroids.csv"));
  return writeCentroidsStep(ws, options);
}

std::vector<RegistrationRow> ensureRegistration(const SizingWorkspace& ws,
                                                const SizingOptions& options) {
  options.validate();
  if (!ws.hasInput("registration.csv")) writeRegistrationStep(ws, options);
  return readRegistration(ws.input("registration.csv"));
}

std::vector<AssociationRow> ensureAssociations(const SizingWorkspace& ws,
                                               const SizingOptions& options) {
  options.validate();
  if (ws.hasInput("associations.csv")) return readAssociations(ws.input("associations.csv"));
  return writeAssociationStep(ws, options);
}

std::vector<SizeRow> ensureSizes(const SizingWorkspace& ws, const SizingOptions& options) {
  options.validate();
  if (ws.hasInput("sizes.csv")) return readSizes(ws.input("sizes.csv"));
  return writeSizingStep(ws, options);
}

Evaluation writeEvaluationStep(const SizingWorkspace& ws, const GroundTruth& truth,
                               const MatchOptions& options) {
  const Evaluation evaluation = evaluateSizes(readSizes(ws.input("sizes.csv")), truth, options);
  writeMetrics(ws.output("metrics.json"), metricsOf(evaluation));
  writeTextAtomic(ws.output("sizes.svg"),
                  sizePlotSvg(evaluation.matches, ws.capture().root().filename().string()));
  return evaluation;
}

}  // namespace fvp
