#pragma once
// Synthetic registration problems for the sizing tests: a fruitlet cluster
// seen from several cameras, each frame's centroids shifted by a known offset
// in its camera frame, with missed and spurious detections and centroid noise.

#include <Eigen/Core>
#include <cmath>
#include <fvp/core/pose.hpp>
#include <fvp/core/rng.hpp>
#include <fvp/sizing/registration.hpp>
#include <vector>

namespace fvp::test {

struct SyntheticCapture {
  std::vector<Eigen::Vector3d> fruitlets;  // true centres, world
  std::vector<RegistrationFrame> frames;
  std::vector<Eigen::Vector3d> true_shift;  // e_i: observed = true + R_i e_i (camera frame)
  std::vector<std::vector<int>> truth_of;   // per frame, per centroid: fruitlet index or -1
  int fixed_index = -1;                     // frame with most centroids; its e_i is zero
};

struct SyntheticOptions {
  int fruitlets = 5;
  int frames = 12;
  double min_separation = 0.02;   // between fruitlet centres, metres
  double cluster_radius = 0.04;   // fruitlet centres within this of the cluster centre
  double max_offset = 0.01;       // |e_i| <= this, metres
  double missed = 0.3;            // probability a fruitlet is not detected in a frame
  double spurious = 0.2;          // fraction of a frame's detections that are spurious
  double noise = 0.0001;          // centroid noise per axis, metres
  double spurious_radius = 0.06;  // spurious centroids uniform in this ball around the cluster,
  double spurious_clearance = 0;  // at least this far from every fruitlet centre
};

inline SyntheticCapture makeSyntheticCapture(std::uint64_t seed, const SyntheticOptions& o = {}) {
  Rng rng(seed);
  SyntheticCapture s;
  const Eigen::Vector3d centre(0.6, 0.1, 1.2);
  while (static_cast<int>(s.fruitlets.size()) < o.fruitlets) {
    const Eigen::Vector3d p =
        centre + rng.unitVector() * o.cluster_radius * std::cbrt(rng.uniform());
    bool far = true;
    for (const auto& q : s.fruitlets) far = far && (p - q).norm() >= o.min_separation;
    if (far) s.fruitlets.push_back(p);
  }
  std::size_t most = 0;
  for (int i = 0; i < o.frames; ++i) {
    // Cameras on the front half-sphere (x < 0 side) around the cluster at 0.35 m.
    Eigen::Vector3d dir = rng.unitVector();
    if (dir.x() > 0) dir.x() = -dir.x();
    const Pose pose = lookAt(centre + 0.35 * dir, centre);
    RegistrationFrame frame;
    frame.frame = i;
    frame.rotation = pose.linear();
    const Eigen::Vector3d e = rng.unitVector() * o.max_offset * rng.uniform();
    std::vector<int> truth;
    const auto noise = [&] {
      return Eigen::Vector3d(rng.normal(0, o.noise), rng.normal(0, o.noise),
                             rng.normal(0, o.noise));
    };
    for (int k = 0; k < o.fruitlets; ++k) {
      if (rng.uniform() < o.missed) continue;
      frame.centroids.push_back(s.fruitlets[k] + frame.rotation * e + noise());
      truth.push_back(k);
    }
    // spurious / (true + spurious) = o.spurious on average.
    const double expected = o.spurious / (1 - o.spurious) * static_cast<double>(truth.size());
    const int spurious = static_cast<int>(std::floor(expected + rng.uniform()));
    for (int k = 0; k < spurious;) {
      const Eigen::Vector3d p =
          centre + rng.unitVector() * o.spurious_radius * std::cbrt(rng.uniform());
      bool clear = true;
      for (const auto& f : s.fruitlets) clear = clear && (p - f).norm() >= o.spurious_clearance;
      if (!clear) continue;
      frame.centroids.push_back(p);
      truth.push_back(-1);
      ++k;
    }
    if (frame.centroids.size() > most) {
      most = frame.centroids.size();
      s.fixed_index = i;
    }
    s.frames.push_back(frame);
    s.true_shift.push_back(e);
    s.truth_of.push_back(truth);
  }
  // The fixed frame is the reference: give it no shift (re-deriving its
  // centroids keeps the noise and the spurious detections as they were).
  const Eigen::Vector3d e_fixed = s.true_shift[s.fixed_index];
  RegistrationFrame& fixed = s.frames[s.fixed_index];
  for (std::size_t c = 0; c < fixed.centroids.size(); ++c)
    if (s.truth_of[s.fixed_index][c] >= 0) fixed.centroids[c] -= fixed.rotation * e_fixed;
  s.true_shift[s.fixed_index].setZero();
  return s;
}

}  // namespace fvp::test
