#pragma once
// The centroid options of the tools that compute centroids.csv: declared and
// read in one place so the tools cannot drift apart.

#include <fvp/perception/centroids.hpp>

#include "cli.hpp"

namespace fvp::cli {

/// Declares --no-attention and --surface-centroids.
inline Args& declareCentroidOptions(Args& args) {
  return args.flag("no-attention", "keep centroid points outside attention.yaml's region")
      .flag("surface-centroids",
            "centroids on the visible surface (the paper's), not moved back to the fruitlet's "
            "centre");
}

/// Reads what declareCentroidOptions declared into `options`.
inline void readCentroidOptions(const Args& args, CentroidOptions& options) {
  options.use_attention = !args.has("no-attention");
  options.surface_to_centre = !args.has("surface-centroids");
}

}  // namespace fvp::cli
