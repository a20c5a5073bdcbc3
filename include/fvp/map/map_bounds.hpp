#pragma once
// The limits a map must respect before any octree is built: OctoMap keys are
// 16-bit, so a tree of resolution r spans only +-32768 r per axis, and the ROI
// keys of the Attention Region are enumerated voxel by voxel. A region outside
// that span, or with more voxels than memory allows, is refused here instead
// of overflowing a key or exhausting memory later (docs/input-limits.md).

#include <cmath>
#include <fvp/core/attention_region.hpp>
#include <fvp/core/checked_number.hpp>
#include <fvp/core/error.hpp>
#include <string>

namespace fvp {

/// Voxel edges a map accepts, metres.
inline Range mapResolutionRange() { return Range::closed(1e-4, 1.0); }
/// The most fine voxels an Attention Region's bounding cube may hold (2^24,
/// about a 0.75 m radius at 3 mm; a fruitlet cluster needs ~0.06 m).
constexpr double kMaxAttentionVoxels = 16777216.0;

/// Throws fvp::Error (no file; the caller adds it) when `region` cannot be
/// mapped at `resolution`: non-finite, outside the key span, or too many voxels.
inline void checkAttentionFits(const AttentionRegion& region, double resolution) {
  if (!region.center.allFinite() || !std::isfinite(region.radius) || !(region.radius > 0))
    throw Error("the Attention Region needs a finite centre and a finite positive radius");
  const double span = 32767.0 * resolution;  // OctoMap's coordToKeyChecked bound
  const double reach = region.center.cwiseAbs().maxCoeff() + region.radius;
  if (!(reach < span))
    throw Error("the Attention Region (centre " + numberText(region.center.cwiseAbs().maxCoeff()) +
                " m from the origin, radius " + numberText(region.radius) +
                " m) lies outside the +-" + numberText(span) + " m a map of " +
                numberText(resolution) + " m voxels can address");
  const double voxels = std::pow(2.0 * region.radius / resolution, 3.0);
  if (!(voxels <= kMaxAttentionVoxels))
    throw Error("the Attention Region (radius " + numberText(region.radius) + " m) holds " +
                numberText(voxels) + " voxels of " + numberText(resolution) + " m, more than " +
                numberText(kMaxAttentionVoxels));
}

}  // namespace fvp
