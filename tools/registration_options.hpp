#pragma once
// The registration options of fvp-register and fvp-size: declared and read in
// one place so the two tools cannot drift apart.

#include <fvp/sizing/registration.hpp>
#include <string>

#include "cli.hpp"

namespace fvp::cli {

/// Declares --bound, --scale, --refine-scale, --no-refine and --fixed-frame; `topic`
/// prefixes their help ("registration: " where a tool has other stages).
inline Args& declareRegistrationOptions(Args& args, const std::string& topic = "") {
  const RegistrationOptions defaults;
  return args
      .option("bound", defaultText(defaults.bound), topic + "largest offset component, metres")
      .option("scale", defaultText(defaults.scale),
              topic + "arctan loss scale on the distance, metres")
      .option("refine-scale", "auto",
              topic +
                  "scale of the second, narrower stage, metres (auto: 3x the median "
                  "distance of matched centroids, at least 0.002)")
      .flag("no-refine", topic + "the single stage at --scale (the paper's)")
      .flag("fixed-frame", topic +
                               "offsets with the fixed frame at zero, not from the "
                               "mean frame");
}

/// Reads what declareRegistrationOptions declared into `options`.
inline void readRegistrationOptions(const Args& args, RegistrationOptions& options) {
  options.bound = args.number("bound", Range::positive(10));
  options.scale = args.number("scale", Range::positive(10));
  options.refine = !args.has("no-refine");
  if (args.get("refine-scale") != "auto")
    options.refine_scale = args.number("refine-scale", Range::positive(10));
  options.mean_frame = !args.has("fixed-frame");
}

}  // namespace fvp::cli
