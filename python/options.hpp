#pragma once
// The keyword options of the sizing functions: fvp-size's flags with '-' -> '_'
// (min_views=4, no_refine=True, disparity="max"), defaults those of the library.

#include <pybind11/pybind11.h>

#include <fvp/sizing/pipeline.hpp>
#include <string>
#include <vector>

namespace fvp::python {

/// The options of `kwargs` (a **kwargs dict); TypeError naming `function` for a keyword not in
/// `accepted`, ValueError for a bad value.
SizingOptions sizingOptions(const pybind11::dict& kwargs, const std::vector<std::string>& accepted,
                            const char* function);

/// "  name=default, ..." for the docstrings, wrapped at 80 columns.
std::string describeDefaults(const std::vector<std::string>& accepted);

/// The registration keywords (bound, scale, refine_scale, no_refine,
/// fixed_frame, max_iterations), the association ones (tau, min_views),
/// the centroid ones (no_attention, surface_centroids) and the ellipse and
/// final-size ones (disparity, final, min_pixels, edge_px, min_fill, min_aspect).
extern const std::vector<std::string> kRegistrationKeywords;
extern const std::vector<std::string> kAssociationKeywords;
extern const std::vector<std::string> kCentroidKeywords;
extern const std::vector<std::string> kSizeKeywords;
/// size_folder's: all of the above. fit_ellipse's: statistic (its name for
/// disparity, the image there), min_pixels, edge_px.
extern const std::vector<std::string> kSizeFolderKeywords;
extern const std::vector<std::string> kEllipseKeywords;

}  // namespace fvp::python
