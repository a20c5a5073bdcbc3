// fvp.sim: procedural orchard scenes and their Embree stereo rendering, with
// exact per-pixel labels (synthetic training data for fruitlet detectors).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fvp/core/rng.hpp>
#include <fvp/io/ground_truth_io.hpp>
#include <fvp/sim/renderer.hpp>
#include <fvp/sim/scene.hpp>

#include "arrays.hpp"
#include "bindings.hpp"

namespace fvp::python {

namespace {

using sim::Renderer;
using sim::Scene;

py::list fruitletDicts(const Scene& scene) {
  py::list list;
  for (const sim::Fruitlet& f : scene.fruitlets) {
    py::dict d;
    d["id"] = f.id;
    d["cluster"] = f.cluster;
    d["color"] = fruitletPalette()[static_cast<std::size_t>(f.color)].name;
    d["center"] = f.center;
    d["radii"] = f.radii;
    d["axes"] = f.axes();
    d["diameter_mm"] = f.diameterMm();
    list.append(d);
  }
  return list;
}

py::dict frameDict(sim::StereoFrame frame) {
  py::dict d;
  d["left"] = toArray(std::move(frame.left), true);
  d["right"] = toArray(std::move(frame.right), true);
  d["depth"] = toArray(std::move(frame.depth));
  d["disparity"] = toArray(std::move(frame.disparity));
  d["instances"] = toArray(std::move(frame.instances));
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> wind(frame.wind.size(), 3);
  for (std::size_t k = 0; k < frame.wind.size(); ++k)
    wind.row(static_cast<Eigen::Index>(k)) = frame.wind[k].transpose();
  d["wind"] = wind;
  return d;
}

sim::RenderOptions renderOptions(bool wind, bool noise, bool antialias) {
  sim::RenderOptions options;
  options.wind = wind;
  options.noise = noise;
  options.antialias = antialias;
  return options;
}

py::dict renderWith(Renderer& renderer, const Eigen::Matrix4d& pose,
                    const std::optional<StereoCamera>& camera, bool wind, bool noise,
                    std::uint64_t seed, bool antialias) {
  const Pose left_to_world = poseFromMatrix(pose);
  sim::StereoFrame frame;
  {
    py::gil_scoped_release release;
    Rng rng(seed);
    frame = renderer.render(camera.value_or(StereoCamera::fieldDefault()), left_to_world,
                            renderOptions(wind, noise, antialias), rng);
  }
  return frameDict(std::move(frame));
}

constexpr const char* kRenderDoc =
    R"(One stereo pair with the left camera at `pose` (4x4 camera-to-world, optical
frame: x right, y down, z forward). camera: a StereoCamera (default the
1440x1080 field camera). wind displaces each cluster rigidly and noise adds
sensor noise, both drawn from `seed` (same seed, same frame).
Returns a dict of arrays: left, right (uint8 H x W x 3 RGB), depth (float32,
z in metres, 0 = nothing hit), disparity (float32, fx*baseline/depth, pixels,
0 = nothing hit), instances (uint16, fruitlet id + 1, 0 = no fruitlet) and
wind (clusters x 3, this frame's cluster offsets, world metres). Depth,
disparity and instances are exact, at pixel centres. Releases the GIL.)";

void bindScene(py::module_& sim) {
  py::class_<Scene>(sim, "Scene",
                    "A procedural apple tree: branches, leaves, fruitlet clusters, an AprilTag\n"
                    "beside the target cluster, and its ground truth. World: metres, z up,\n"
                    "trunk at the origin, robot side y < 0.")
      .def_static(
          "generate",
          [](const std::string& topology, const std::string& foliage, std::uint64_t seed) {
            const sim::Topology t = sim::parseTopology(topology);
            const sim::Foliage f = sim::parseFoliage(foliage);
            py::gil_scoped_release release;
            return sim::generateScene(t, f, seed);
          },
          py::arg("topology") = "spindle", py::arg("foliage") = "medium", py::arg("seed") = 0,
          "A procedural tree (fvp-sim-scene): topology 'spindle', 'central-leader' or\n"
          "'bi-axis'; foliage 'low', 'medium' or 'high'. Same arguments, same scene.")
      .def_static("read", &sim::readScene, py::arg("path"), "Reads a scene YAML (fvp-sim-scene).")
      .def(
          "write",
          [](const Scene& s, const std::filesystem::path& path) { sim::writeScene(path, s); },
          py::arg("path"), "Writes the scene YAML (same scene, byte-identical file).")
      .def(
          "write_ground_truth",
          [](const Scene& s, const std::filesystem::path& path) {
            writeGroundTruth(path, sim::groundTruth(s));
          },
          py::arg("path"), "Writes the target cluster's ground_truth.yaml.")
      .def_property_readonly("topology", [](const Scene& s) { return sim::toString(s.topology); })
      .def_property_readonly("foliage", [](const Scene& s) { return sim::toString(s.foliage); })
      .def_readonly("seed", &Scene::seed)
      .def_readonly("target_cluster", &Scene::target_cluster)
      .def_property_readonly("fruitlets", &fruitletDicts,
                             "One dict per fruitlet: id, cluster, color, center (3,), radii (3,),\n"
                             "axes (3x3, columns along the radii), diameter_mm (caliper).")
      .def_property_readonly(
          "target_fruitlets",
          [](const Scene& s) {
            return s.clusters.at(static_cast<std::size_t>(s.target_cluster)).fruitlets;
          },
          "Ids of the target cluster's fruitlets (those of ground_truth.yaml).")
      .def(
          "frontal_view",
          [](const Scene& s, double distance) { return sim::frontalView(s, distance).matrix(); },
          py::arg("distance") = 0.35,
          "Left-camera pose (4x4) `distance` metres in front of the target cluster, looking\n"
          "along +y, image up = world z.")
      .def("__repr__", [](const Scene& s) {
        return "Scene(topology='" + sim::toString(s.topology) + "', foliage='" +
               sim::toString(s.foliage) + "', seed=" + std::to_string(s.seed) + ", " +
               std::to_string(s.fruitlets.size()) + " fruitlets)";
      });
}

void bindRenderer(py::module_& sim) {
  static const std::string render_function_doc =
      std::string(kRenderDoc) +
      "\nBuilds a Renderer for the one frame; keep a fvp.sim.Renderer to render many.";
  py::class_<Renderer>(sim, "Renderer",
                       "The Embree scene of one Scene: build once, render many frames.")
      .def(py::init([](const Scene& scene) {
             py::gil_scoped_release release;
             return std::make_unique<Renderer>(scene);
           }),
           py::arg("scene"))
      .def("render", &renderWith, py::arg("pose"), py::kw_only(), py::arg("camera") = py::none(),
           py::arg("wind") = true, py::arg("noise") = true, py::arg("seed") = 0,
           py::arg("antialias") = true, kRenderDoc);
  sim.def(
      "render",
      [](const Scene& scene, const Eigen::Matrix4d& pose, const std::optional<StereoCamera>& camera,
         bool wind, bool noise, std::uint64_t seed, bool antialias) {
        std::unique_ptr<Renderer> renderer;
        {
          py::gil_scoped_release release;
          renderer = std::make_unique<Renderer>(scene);
        }
        return renderWith(*renderer, pose, camera, wind, noise, seed, antialias);
      },
      py::arg("scene"), py::arg("pose"), py::kw_only(), py::arg("camera") = py::none(),
      py::arg("wind") = true, py::arg("noise") = true, py::arg("seed") = 0,
      py::arg("antialias") = true, render_function_doc.c_str());
}

}  // namespace

void bindSim(py::module_& m) {
  py::module_ sim =
      m.def_submodule("sim", "The simulator: procedural scenes and stereo rendering.");
  bindScene(sim);
  bindRenderer(sim);
}

}  // namespace fvp::python
