#include "options.hpp"

#include <pybind11/stl.h>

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
const std::vector<std::string> kSizeFolderKeywords = [] {
  std::vector<std::string> all;
  for (const auto* group :
       {&kSizeKeywords, &kAssociationKeywords, &kRegistrationKeywords, &kCentroidKeywords})
    all.insert(all.end(), group->begin(), group->end());
  return all;
}();
const std::vector<std::string> kEllipseKeywords = {"statistic", "min_pixels", "edge_px"};

namespace {

// How a keyword sets its option, and reads it back (for the defaults in docstrings).
struct Keyword {
  std::function<void(SizingOptions&, py::handle)> set;
  std::function<py::object(SizingOptions)> get;  // from a copy
};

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

const char* statisticName(DisparityStatistic s) {
  return s == DisparityStatistic::Median ? "median" : "max";
}

const char* aggregateName(SizeAggregate a) {
  return a == SizeAggregate::Largest ? "largest" : "median";
}

// A keyword for a plain option field (number or flag) and for a negated flag.
template <typename T>
Keyword field(T& (*of)(SizingOptions&)) {
  return {[of](SizingOptions& o, py::handle v) { of(o) = v.cast<T>(); },
          [of](SizingOptions o) { return py::cast(of(o)); }};
}
Keyword negated(bool& (*of)(SizingOptions&)) {
  return {[of](SizingOptions& o, py::handle v) { of(o) = !v.cast<bool>(); },
          [of](SizingOptions o) { return py::cast(!of(o)); }};
}

const std::map<std::string, Keyword>& keywords() {
  const Keyword statistic = {
      [](SizingOptions& o, py::handle v) {
        o.ellipse.disparity = parseStatistic(v.cast<std::string>());
      },
      [](SizingOptions o) { return py::cast(statisticName(o.ellipse.disparity)); }};
  static const std::map<std::string, Keyword> table = {
      {"bound", field<double>([](SizingOptions& o) -> double& { return o.registration.bound; })},
      {"scale", field<double>([](SizingOptions& o) -> double& { return o.registration.scale; })},
      {"refine_scale",
       {[](SizingOptions& o, py::handle v) {
          if (v.is_none() || (py::isinstance<py::str>(v) && v.cast<std::string>() == "auto"))
            o.registration.refine_scale.reset();
          else
            o.registration.refine_scale = v.cast<double>();
        },
        [](SizingOptions o) { return py::cast(o.registration.refine_scale); }}},
      {"no_refine", negated([](SizingOptions& o) -> bool& { return o.registration.refine; })},
      {"fixed_frame", negated([](SizingOptions& o) -> bool& { return o.registration.mean_frame; })},
      {"max_iterations",
       field<int>([](SizingOptions& o) -> int& { return o.registration.max_iterations; })},
      {"tau", field<double>([](SizingOptions& o) -> double& { return o.association.tau; })},
      {"min_views", field<int>([](SizingOptions& o) -> int& { return o.association.min_cluster; })},
      {"no_attention",
       negated([](SizingOptions& o) -> bool& { return o.centroids.use_attention; })},
      {"surface_centroids",
       negated([](SizingOptions& o) -> bool& { return o.centroids.surface_to_centre; })},
      {"disparity", statistic},
      {"statistic", statistic},  // fit_ellipse's name: `disparity` is the image there
      {"final",
       {[](SizingOptions& o, py::handle v) {
          o.final_size.aggregate = parseAggregate(v.cast<std::string>());
        },
        [](SizingOptions o) { return py::cast(aggregateName(o.final_size.aggregate)); }}},
      {"min_pixels", field<int>([](SizingOptions& o) -> int& { return o.ellipse.min_pixels; })},
      {"edge_px", field<double>([](SizingOptions& o) -> double& { return o.ellipse.edge_px; })},
      {"min_fill",
       field<double>([](SizingOptions& o) -> double& { return o.final_size.min_fill; })},
      {"min_aspect",
       field<double>([](SizingOptions& o) -> double& { return o.final_size.min_aspect; })},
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
      keywords().at(name).set(options, value);
    } catch (const py::cast_error&) {
      throw py::type_error(std::string(function) + "(): " + name + "=" +
                           py::repr(value).cast<std::string>() + " has the wrong type");
    }
  }
  return options;
}

std::string describeDefaults(const std::vector<std::string>& accepted) {
  const SizingOptions defaults;
  std::string text, line;
  for (const std::string& name : accepted) {
    const std::string item =
        name + "=" + py::repr(keywords().at(name).get(defaults)).cast<std::string>();
    if (!line.empty() && line.size() + item.size() + 2 > 76) {
      text += line + ",\n";
      line.clear();
    }
    line += (line.empty() ? "  " : ", ") + item;
  }
  return text + line;
}

}  // namespace fvp::python
