#include "options.hpp"

#include <algorithm>
#include <functional>
#include <map>

namespace fvp::python {

namespace py = pybind11;

const std::vector<std::string> kRegistrationKeywords = {
    "bound", "scale", "refine_scale", "no_refine", "fixed_frame", "max_iterations"};
const std::vector<std::string> kAssociationKeywords = {"tau", "min_views"};
const std::vector<std::string> kCentroidKeywords = {"no_attention", "surface_centroids"};
const std::vector<std::string> kSizeKeywords = {"disparity", "final",    "min_pixels",
                                                "edge_px",   "min_fill", "min_aspect"};

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

namespace {

using Setter = std::function<void(SizingOptions&, py::handle)>;

DisparityStatistic parseStatistic(const std::string& name) {
  if (name == "median") return DisparityStatistic::Median;
  if (name == "max") return DisparityStatistic::Maximum;
  throw py::value_error("disparity wants 'median' or 'max', not '" + name + "'");
}

SizeAggregate parseAggregate(const std::string& name) {
  if (name == "largest") return SizeAggregate::Largest;
  if (name == "median") return SizeAggregate::Median;
  throw py::value_error("final wants 'largest' or 'median', not '" + name + "'");
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = {
      {"bound", [](SizingOptions& o, py::handle v) { o.registration.bound = v.cast<double>(); }},
      {"scale", [](SizingOptions& o, py::handle v) { o.registration.scale = v.cast<double>(); }},
      {"refine_scale",
       [](SizingOptions& o, py::handle v) {
         if (v.is_none() || (py::isinstance<py::str>(v) && v.cast<std::string>() == "auto"))
           o.registration.refine_scale.reset();
         else
           o.registration.refine_scale = v.cast<double>();
       }},
      {"no_refine",
       [](SizingOptions& o, py::handle v) { o.registration.refine = !v.cast<bool>(); }},
      {"fixed_frame",
       [](SizingOptions& o, py::handle v) { o.registration.mean_frame = !v.cast<bool>(); }},
      {"max_iterations",
       [](SizingOptions& o, py::handle v) { o.registration.max_iterations = v.cast<int>(); }},
      {"tau", [](SizingOptions& o, py::handle v) { o.association.tau = v.cast<double>(); }},
      {"min_views",
       [](SizingOptions& o, py::handle v) { o.association.min_cluster = v.cast<int>(); }},
      {"no_attention",
       [](SizingOptions& o, py::handle v) { o.centroids.use_attention = !v.cast<bool>(); }},
      {"surface_centroids",
       [](SizingOptions& o, py::handle v) { o.centroids.surface_to_centre = !v.cast<bool>(); }},
      {"disparity",
       [](SizingOptions& o, py::handle v) {
         o.ellipse.disparity = parseStatistic(v.cast<std::string>());
       }},
      {"final",
       [](SizingOptions& o, py::handle v) {
         o.final_size.aggregate = parseAggregate(v.cast<std::string>());
       }},
      {"min_pixels", [](SizingOptions& o, py::handle v) { o.ellipse.min_pixels = v.cast<int>(); }},
      {"edge_px", [](SizingOptions& o, py::handle v) { o.ellipse.edge_px = v.cast<double>(); }},
      {"min_fill",
       [](SizingOptions& o, py::handle v) { o.final_size.min_fill = v.cast<double>(); }},
      {"min_aspect",
       [](SizingOptions& o, py::handle v) { o.final_size.min_aspect = v.cast<double>(); }},
  };
  return table;
}

}  // namespace

SizingOptions sizingOptions(const py::dict& kwargs, const std::vector<std::string>& accepted,
                            const char* function) {
  SizingOptions options;
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    if (std::find(accepted.begin(), accepted.end(), name) == accepted.end()) {
      std::string list;
      for (const std::string& a : accepted) list += (list.empty() ? "" : ", ") + a;
      throw py::type_error(std::string(function) + "() got an unexpected keyword argument '" +
                           name + "' (accepted: " + list + ")");
    }
    try {
      setters().at(name)(options, value);
    } catch (const py::cast_error&) {
      throw py::type_error(std::string(function) + "(): " + name + "=" +
                           py::repr(value).cast<std::string>() + " has the wrong type");
    }
  }
  return options;
}

}  // namespace fvp::python
