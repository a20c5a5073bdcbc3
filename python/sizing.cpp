// The sizing stage: fvp-size's pipeline on a folder, and its stages one by
// one on NumPy arrays for people who bring their own detector.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <fvp/core/error.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/io/tables.hpp>
#include <fvp/sizing/pipeline.hpp>
#include <map>
#include <optional>
#include <random>

#include "arrays.hpp"
#include "bindings.hpp"
#include "options.hpp"

namespace fvp::python {

namespace fs = std::filesystem;

namespace {

py::dict sizeRowDict(const SizeRow& row) {
  py::dict d;
  d["fruitlet"] = row.fruitlet;
  d["size_mm"] = row.size_mm;
  d["views"] = row.views;
  d["frame"] = row.frame;
  d["detection"] = row.detection;
  d["x"] = row.position.x();
  d["y"] = row.position.y();
  d["z"] = row.position.z();
  d["partial"] = row.partial ? 1 : 0;
  d["se_mm"] = row.se_mm;
  return d;
}

SizeRow sizeRowFromDict(const py::handle& d) {
  SizeRow row;
  row.fruitlet = d["fruitlet"].cast<int>();
  row.size_mm = d["size_mm"].cast<double>();
  row.views = d.contains("views") ? d["views"].cast<int>() : 1;
  row.frame = d.contains("frame") ? d["frame"].cast<int>() : 0;
  row.detection = d.contains("detection") ? d["detection"].cast<int>() : 0;
  row.position = {d["x"].cast<double>(), d["y"].cast<double>(), d["z"].cast<double>()};
  row.partial = d.contains("partial") && d["partial"].cast<bool>();
  if (d.contains("se_mm")) row.se_mm = d["se_mm"].cast<double>();
  return row;
}

/// A fresh folder under the system's temporary folder, removed with the object.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::random_device random;
    path_ = fs::temp_directory_path() / ("fvp-python-" + std::to_string(random()));
    fs::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// fvp-size on one folder. Without `write` the tables go to a scratch folder
/// that is removed, so the capture folder is only read; the code path is the
/// tool's either way.
std::vector<SizeRow> sizeFolder(const fs::path& folder, const std::optional<fs::path>& out,
                                bool write, bool redo, const SizingOptions& options) {
  std::optional<ScratchFolder> scratch;
  if (!write) scratch.emplace();
  const SizingWorkspace ws(folder, write ? out : scratch->path());
  if (redo) {
    writeCentroidsStep(ws, options);
    writeRegistrationStep(ws, options);
    writeAssociationStep(ws, options);
  }
  return writeSizingStep(ws, options);
}

py::list sizeFolderBinding(const fs::path& folder, const std::optional<fs::path>& out, bool write,
                           bool redo, const py::kwargs& kwargs) {
  if (out && !write) throw py::value_error("size_folder: out= is where write=True writes");
  const SizingOptions options = sizingOptions(kwargs, kSizeFolderKeywords, "size_folder");
  std::vector<SizeRow> sizes;
  {
    py::gil_scoped_release release;
    sizes = sizeFolder(folder, out, write, redo, options);
  }
  py::list rows;
  for (const SizeRow& row : sizes) rows.append(sizeRowDict(row));
  return rows;
}

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ids = py::array_t<int, py::array::c_style | py::array::forcecast>;

std::vector<int> idsFromArray(const Ids& ids, std::size_t n, const char* what) {
  if (ids.ndim() != 1 || static_cast<std::size_t>(ids.shape(0)) != n)
    throw py::value_error(std::string(what) + " must be a 1-D array with one entry per position");
  return std::vector<int>(ids.data(), ids.data() + n);
}

py::dict registerBinding(const Ids& frame_ids, const Points& positions,
                         const std::map<int, Eigen::Matrix4d>& poses, const py::kwargs& kwargs) {
  const RegistrationOptions options =
      sizingOptions(kwargs, kRegistrationKeywords, "register").registration;
  const std::vector<Eigen::Vector3d> points = pointsFromArray(positions, "positions");
  const std::vector<int> frames = idsFromArray(frame_ids, points.size(), "frames");
  // One registration frame per frame id, ascending, as registrationFrames does for a folder.
  std::map<int, RegistrationFrame> by_id;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto pose = poses.find(frames[i]);
    if (pose == poses.end())
      throw py::value_error("register: no pose for frame " + std::to_string(frames[i]));
    RegistrationFrame& frame = by_id[frames[i]];
    frame.frame = frames[i];
    frame.rotation = poseFromMatrix(pose->second).linear();
    frame.centroids.push_back(points[i]);
  }
  std::vector<RegistrationFrame> problem;
  for (auto& [id, frame] : by_id) problem.push_back(std::move(frame));
  RegistrationResult result;
  {
    py::gil_scoped_release release;
    result = registerFrames(problem, options);
  }
  py::dict offsets;
  std::map<int, Eigen::Vector3d> shift;  // world shift R_i t_i of each frame
  for (std::size_t f = 0; f < problem.size(); ++f) {
    offsets[py::int_(problem[f].frame)] = result.offsets[f];
    shift[problem[f].frame] = problem[f].rotation * result.offsets[f];
  }
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> registered(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    registered.row(static_cast<Eigen::Index>(i)) = (points[i] + shift[frames[i]]).transpose();
  py::dict d;
  d["offsets"] = offsets;
  d["registered"] = registered;
  d["fixed_frame"] = result.fixed_frame;
  d["initial_cost"] = result.initial_cost;
  d["final_cost"] = result.final_cost;
  d["iterations"] = result.iterations;
  d["refine_scale"] = result.refine_scale;
  d["converged"] = result.converged;
  return d;
}

py::array_t<int> associateBinding(const Ids& frame_ids, const Points& positions,
                                  const std::optional<Ids>& detection_ids,
                                  const py::kwargs& kwargs) {
  const AssociationOptions options =
      sizingOptions(kwargs, kAssociationKeywords, "associate").association;
  const std::vector<Eigen::Vector3d> points = pointsFromArray(positions, "positions");
  const std::vector<int> frames = idsFromArray(frame_ids, points.size(), "frames");
  std::vector<int> detections(points.size());
  if (detection_ids)
    detections = idsFromArray(*detection_ids, points.size(), "detections");
  else
    for (std::size_t i = 0; i < detections.size(); ++i) detections[i] = static_cast<int>(i);
  std::vector<AssociationNode> nodes;
  for (std::size_t i = 0; i < points.size(); ++i)
    nodes.push_back({frames[i], detections[i], points[i]});
  std::vector<AssociationRow> rows;
  {
    py::gil_scoped_release release;
    rows = associate(nodes, options);
  }
  py::array_t<int> fruitlets(static_cast<py::ssize_t>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i) fruitlets.mutable_at(i) = rows[i].fruitlet;
  return fruitlets;
}

py::object fitEllipseBinding(const Image<std::uint16_t>& mask, const Image<float>& disparity,
                             double baseline, const std::optional<int>& detection,
                             const py::kwargs& kwargs) {
  const EllipseOptions options = sizingOptions(kwargs, kEllipseKeywords, "fit_ellipse").ellipse;
  cv::Mat labels = wrapImage(mask, "mask");
  const cv::Mat disparities = wrapImage(disparity, "disparity");
  int label = detection.value_or(1);
  if (!detection) labels = (labels != 0) / 255;  // a boolean mask: one detection, label 1
  std::optional<EllipseRow> row;
  {
    py::gil_scoped_release release;
    row = fitDetectionEllipse(labels, disparities, label, baseline, options);
  }
  if (!row) return py::none();
  py::dict d;
  d["cx"] = row->cx;
  d["cy"] = row->cy;
  d["major_px"] = row->major_px;
  d["minor_px"] = row->minor_px;
  d["angle_deg"] = row->angle_deg;
  d["disparity_px"] = row->disparity_px;
  d["size_mm"] = row->size_mm;
  d["fill"] = row->fill;
  d["partial_mm"] = row->partial_mm;
  d["partial_se_mm"] = row->partial_se_mm;
  return std::move(d);
}

py::dict evaluateBinding(const py::object& sizes, const fs::path& ground_truth, double gate) {
  std::vector<SizeRow> rows;
  if (py::isinstance<py::str>(sizes) || py::hasattr(sizes, "__fspath__"))
    rows = readSizes(sizes.cast<fs::path>());
  else
    for (const py::handle& d : sizes) rows.push_back(sizeRowFromDict(d));
  const GroundTruth truth = readGroundTruth(ground_truth);
  MatchOptions options;
  options.gate = gate;
  const Evaluation evaluation = evaluateSizes(rows, truth, options);
  const Metrics metrics = metricsOf(evaluation);
  py::dict d;
  d["mp"] = metrics.mp;
  d["mae_mm"] = metrics.mae_mm;
  d["mape"] = metrics.mape;
  d["r2"] = metrics.r2;
  d["gt"] = metrics.gt;
  d["matched"] = metrics.matched;
  d["spurious"] = metrics.spurious;
  py::list matches;
  for (const SizeMatch& m : evaluation.matches) {
    py::dict match;
    match["fruitlet"] = m.fruitlet;
    match["truth_id"] = m.truth_id;
    match["predicted_mm"] = m.predicted_mm;
    match["true_mm"] = m.true_mm;
    match["distance"] = m.distance;
    matches.append(match);
  }
  d["matches"] = matches;
  return d;
}

// A docstring that lives as long as the module (pybind11 keeps the pointer).
const char* keep(std::string text) {
  static std::vector<std::unique_ptr<std::string>> docs;
  docs.push_back(std::make_unique<std::string>(std::move(text)));
  return docs.back()->c_str();
}

}  // namespace

void bindSizing(py::module_& m) {
  m.def("size_folder", &sizeFolderBinding, py::arg("path"), py::kw_only(),
        py::arg("out") = py::none(), py::arg("write") = false, py::arg("redo") = false,
        keep(R"(The fvp-size pipeline on one capture folder: centroids, registration,
association, an ellipse per associated mask and each fruitlet's size.

Returns one dict per fruitlet with the columns of sizes.csv: fruitlet, size_mm,
views, frame, detection (the view that set the size), x, y, z (registered
position, world, metres), partial (1: sized from partial views) and se_mm (its
standard error, NaN when unknown). Tables already in the folder (centroids.csv, ...) are
used as fvp-size uses them; redo=True recomputes them. Nothing is written
unless write=True (then into `out`, default the folder, as fvp-size --out).

Raises fvp.Error naming the file for bad input. Releases the GIL.

Keyword options are fvp-size's flags with '-' -> '_' (disparity 'median' or
'max', final 'largest' or 'median', refine_scale None = auto), same defaults:
)" + describeDefaults(kSizeFolderKeywords)));

  m.def("register", &registerBinding, py::arg("frames"), py::arg("positions"), py::arg("poses"),
        keep(R"(Robust global registration of fruitlet centroids (fvp-register's solver).

frames: (N,) frame id of each centroid; positions: (N, 3) world centroids,
metres; poses: {frame: 4x4 camera-to-world}. Returns a dict: offsets
{frame: (3,) offset in the camera frame}, registered (N, 3) = position +
R_frame @ offset, fixed_frame, initial_cost, final_cost, iterations,
refine_scale, converged. Releases the GIL. Keywords (fvp-register's flags):
)" + describeDefaults(kRegistrationKeywords)));

  m.def("associate", &associateBinding, py::arg("frames"), py::arg("positions"),
        py::arg("detections") = py::none(),
        keep(R"(HCS association of registered centroids across frames (fvp-associate).

frames: (N,) frame ids; positions: (N, 3) registered positions, metres;
detections: (N,) labels carried along (default 0..N-1). Returns an (N,) int
array: the fruitlet of each detection (0, 1, ... numbered by first node), -1
when dropped. Releases the GIL. Keywords (tau: edge distance, metres):
)" + describeDefaults(kAssociationKeywords)));

  m.def("fit_ellipse", &fitEllipseBinding, py::arg("mask"), py::arg("disparity"),
        py::arg("baseline"), py::arg("detection") = py::none(),
        keep(R"(The ellipse and size of one detection (fvp-size's per-view sizing).

mask: H x W labels (any integer or bool dtype; with detection=None every
nonzero pixel is the detection); disparity: H x W float, pixels, <= 0 or NaN
invalid; baseline: metres. Returns a dict with the columns of ellipses.csv
(cx, cy, major_px, minor_px, angle_deg, disparity_px, size_mm, fill, partial_mm,
partial_se_mm), or None
when the mask is too small or has no valid disparity. Keywords (statistic
'median' or 'max' is fvp-size's --disparity):
)" + describeDefaults(kEllipseKeywords)));

  m.def("evaluate", &evaluateBinding, py::arg("sizes"), py::arg("ground_truth"),
        py::arg("gate") = MatchOptions{}.gate,
        R"(Sizing metrics against ground truth (fvp-eval's metrics.json).

sizes: what size_folder returns, or the path of a sizes.csv; ground_truth: the
path of a ground_truth.yaml. Returns a dict with mp (% matched), mae_mm, mape
(%), r2 (NaN when undefined), gt, matched, spurious, and matches: one dict per
match (fruitlet, truth_id, predicted_mm, true_mm, distance in metres).)");
}

}  // namespace fvp::python
