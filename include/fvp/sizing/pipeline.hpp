#pragma once
// The sizing stage on a capture folder (docs/design.md#stages-and-data-flow, stage 2):
// centroids -> registration -> association -> ellipses and sizes -> metrics.
// Each step reads the tables of the step before from the workspace and writes
// its own; the `ensure*` functions run a missing earlier step first.

#include <Eigen/Core>
#include <filesystem>
#include <fvp/core/option_check.hpp>
#include <fvp/io/capture_folder.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/perception/centroids.hpp>
#include <fvp/sizing/association.hpp>
#include <fvp/sizing/ellipse.hpp>
#include <fvp/sizing/final_sizes.hpp>
#include <fvp/sizing/metrics.hpp>
#include <fvp/sizing/registration.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fvp {

struct SizingOptions {
  CentroidOptions centroids;
  RegistrationOptions registration;
  AssociationOptions association;
  EllipseOptions ellipse;
  FinalSizeOptions final_size;

  /// Throws fvp::Error naming the first field out of its range.
  void validate() const;
};

inline void SizingOptions::validate() const {
  centroids.validate();
  registration.validate();
  association.validate();
  ellipse.validate();
  final_size.validate();
}

/// A capture folder and where its sizing tables go: outputs are written to
/// `out` (default: the capture folder); an input table is read from `out` when
/// it exists there, else from the capture folder.
class SizingWorkspace {
 public:
  explicit SizingWorkspace(const std::filesystem::path& capture,
                           const std::optional<std::filesystem::path>& out = std::nullopt);

  const CaptureFolder& capture() const { return capture_; }
  const std::filesystem::path& outputFolder() const { return out_; }
  std::filesystem::path output(const std::string& name) const { return out_ / name; }
  bool hasInput(const std::string& name) const;
  /// The existing table `name` (see above); fvp::Error when in neither place.
  std::filesystem::path input(const std::string& name) const;

 private:
  CaptureFolder capture_;
  std::filesystem::path out_;
};

/// Where a tool writes the tables of `capture` given its --out option: the
/// capture itself without --out, `out` for a single capture, and
/// out/<capture folder name> when several captures share one --out.
std::optional<std::filesystem::path> outputFolderFor(
    const std::filesystem::path& capture, const std::optional<std::filesystem::path>& out,
    bool several_captures);

/// One line summarising metrics: "MP 95.8%  MAE 0.613 mm  MAPE 6.17%  R2 0.907 (...)".
std::string describeMetrics(const Metrics& metrics);

/// The registration problem of a set of centroids: one frame per pose-bearing
/// frame of the capture that has a centroid, ascending.
std::vector<RegistrationFrame> registrationFrames(const CaptureFolder& capture,
                                                  const std::vector<CentroidRow>& centroids);

/// Registered positions c + R_i t_i, one per centroid row (frames missing
/// from `registration` keep a zero offset).
std::vector<Eigen::Vector3d> registeredPositions(const CaptureFolder& capture,
                                                 const std::vector<CentroidRow>& centroids,
                                                 const std::vector<RegistrationRow>& registration);

/// Each step: computes its table, writes it to the workspace and returns it.
std::vector<CentroidRow> writeCentroidsStep(const SizingWorkspace& ws,
                                            const SizingOptions& options);
RegistrationResult writeRegistrationStep(const SizingWorkspace& ws, const SizingOptions& options);
std::vector<AssociationRow> writeAssociationStep(const SizingWorkspace& ws,
                                                 const SizingOptions& options);
/// Writes ellipses.csv (fitted to the masks; read when the folder has no
/// masks) and sizes.csv; returns the sizes.
std::vector<SizeRow> writeSizingStep(const SizingWorkspace& ws, const SizingOptions& options);

/// Each table: read from the workspace, or computed (with the steps it needs)
/// and written when missing.
std::vector<CentroidRow> ensureCentroids(const SizingWorkspace& ws, const SizingOptions& options);
std::vector<RegistrationRow> ensureRegistration(const SizingWorkspace& ws,
                                                const SizingOptions& options);
std::vector<AssociationRow> ensureAssociations(const SizingWorkspace& ws,
                                               const SizingOptions& options);
std::vector<SizeRow> ensureSizes(const SizingWorkspace& ws, const SizingOptions& options);

/// Evaluates the workspace's sizes.csv against `truth` and writes
/// metrics.json and sizes.svg to the workspace.
Evaluation writeEvaluationStep(const SizingWorkspace& ws, const GroundTruth& truth,
                               const MatchOptions& options = {});

}  // namespace fvp
