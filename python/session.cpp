// run_session: one closed-loop planning session in simulation (fvp-run):
// fvp::runSession(scene, SessionConfig, sim::SessionOptions).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fvp/planning/planner_config.hpp>
#include <fvp/sim/scene.hpp>
#include <fvp/sim/sim_session.hpp>

#include "bindings.hpp"

namespace fvp::python {

namespace py = pybind11;

namespace {

py::dict runSessionBinding(const std::filesystem::path& scene_path, const std::string& planner,
                           double budget, const std::filesystem::path& out, std::uint64_t seed,
                           double scale, const std::string& compute_time, bool wind, bool noise,
                           std::uint64_t workspace_samples, unsigned threads) {
  if (!(budget >= 0)) throw py::value_error("run_session: budget must be >= 0");
  if (!(scale > 0.05 && scale <= 4))
    throw py::value_error("run_session: scale must be in (0.05, 4]");
  SessionConfig config;
  config.planner = loadPlannerConfig(findPlannerConfig(planner));
  config.output = out;
  config.budget_s = budget;
  config.compute_time = parseComputeTime(compute_time);
  config.seed = seed;
  config.camera = StereoCamera::fieldDefault().scaled(scale);
  sim::SessionOptions options;
  options.render.wind = wind;
  options.render.noise = noise;
  config.workspace_samples = workspace_samples;
  config.threads = threads;
  RunResult r;
  {
    py::gil_scoped_release release;
    r = runSession(sim::readScene(scene_path), config, options);
  }
  py::dict d;
  d["planner"] = config.planner.name;
  d["views"] = r.views;
  d["candidates"] = r.candidates;
  d["attempts"] = r.attempts;
  d["budget_s"] = r.budget_s;
  d["budget_used_s"] = r.budget_used_s;
  d["wall_s"] = r.wall_s;
  d["stop_reason"] = toString(r.stop_reason);
  d["initial_unknown_m3"] = r.initial_unknown_m3;
  d["final_unknown_m3"] = r.final_unknown_m3;
  d["output"] = r.output;
  return d;
}

}  // namespace

void bindSession(py::module_& m) {
  const SessionConfig defaults;
  const sim::SessionOptions sim_defaults;
  m.def("run_session", &runSessionBinding, py::arg("scene_path"), py::kw_only(),
        py::arg("planner") = "fvp", py::arg("budget") = defaults.budget_s, py::arg("out"),
        py::arg("seed") = defaults.seed, py::arg("scale") = 1.0,
        py::arg("compute_time") = "measured", py::arg("wind") = sim_defaults.render.wind,
        py::arg("noise") = sim_defaults.render.noise,
        py::arg("workspace_samples") = defaults.workspace_samples,
        py::arg("threads") = defaults.threads,
        R"(One time-budgeted next-best-view session in simulation (fvp-run).

scene_path: a scene YAML (fvp.sim.Scene.write, fvp-sim-scene); planner: a
Table I variant (fvp, nag-fvp, sm-fvp-lr, sm-fvp-hr, rvp-lr, rvp-hr, rs, eds)
or a planner config file; budget: seconds; out: the capture folder to write
(must not hold frames); scale: image scale of the 1440x1080 camera;
compute_time: 'measured' or 'fixed'. Writes what fvp-run writes (capture
folder, maps, run.csv, session.yaml) and returns the summary: planner, views,
candidates, attempts, budget_s, budget_used_s, wall_s, stop_reason,
initial_unknown_m3, final_unknown_m3, output. Takes minutes at full scale.
Raises fvp.Error naming the file for bad input. Releases the GIL.)");
}

}  // namespace fvp::python
