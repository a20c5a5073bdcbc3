// The online fruitlet tracker against known geometry: spheres rendered by
// ray casting into a disparity and a label mask, seen from two poses with a
// pose drift between them; and its association core on bare positions.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <fvp/core/error.hpp>
#include <fvp/planning/fruitlet_tracker.hpp>
#include <opencv2/core.hpp>

namespace fvp {
namespace {

StereoCamera camera() { return StereoCamera(1000, 1000, 319.5, 239.5, 640, 480, 0.06); }

struct Rendered {
  cv::Mat disparity, mask;
};

/// Disparity and labels (sphere i is label i + 1) seen from `pose`; the
/// nearest sphere wins a pixel.
Rendered render(const std::vector<FruitletSphere>& spheres, const Pose& pose) {
  const StereoCamera cam = camera();
  Rendered out{cv::Mat(cam.height(), cam.width(), CV_32FC1, cv::Scalar(0)),
               cv::Mat(cam.height(), cam.width(), CV_16UC1, cv::Scalar(0))};
  const Eigen::Vector3d eye = pose.translation();
  for (int v = 0; v < cam.height(); ++v)
    for (int u = 0; u < cam.width(); ++u) {
      const Eigen::Vector3d ray = pose.linear() * cam.ray(u, v);
      double best = INFINITY;
      for (std::size_t i = 0; i < spheres.size(); ++i) {
        const Eigen::Vector3d oc = eye - spheres[i].centre;
        const double b = oc.dot(ray), c = oc.squaredNorm() - spheres[i].radius * spheres[i].radius;
        if (b * b - c < 0) continue;
        const double t = -b - std::sqrt(b * b - c);
        if (t > 0 && t < best) {
          best = t;
          const double depth = (pose.inverse() * (eye + t * ray)).z();
          out.disparity.at<float>(v, u) = static_cast<float>(cam.fx() * cam.baseline() / depth);
          out.mask.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(i + 1);
        }
      }
    }
  return out;
}

const std::vector<FruitletSphere> kCluster = {
    {{0.00, 0.0, 1.00}, 0.005}, {{0.02, 0.0, 1.00}, 0.006}, {{0.00, 0.0, 1.02}, 0.0045}};

TEST(FruitletTracker, FindsEachFruitletWithItsCentreAndRadius) {
  FruitletTracker tracker;
  const Pose pose = lookAt({0.01, -0.4, 1.01}, {0.01, 0, 1.01});
  const Rendered r = render(kCluster, pose);
  const auto detections = tracker.addFrame(r.disparity, r.mask, pose, camera(), std::nullopt);
  ASSERT_EQ(detections.size(), 3u);
  ASSERT_EQ(tracker.tracks().size(), 3u);
  for (const TrackedDetection& d : detections) {
    const FruitletSphere& truth = kCluster[static_cast<std::size_t>(d.label - 1)];
    const FruitletTrack& t = tracker.tracks()[static_cast<std::size_t>(d.track)];
    EXPECT_LT((t.sphere.centre - truth.centre).norm(), 0.0015) << d.label;
    EXPECT_NEAR(t.sphere.radius, truth.radius, 0.05 * truth.radius) << d.label;
    EXPECT_NEAR(maskCoverage(d.pixels, d.depth, truth.radius, camera()), 1.0, 0.05) << d.label;
  }
}

TEST(FruitletTracker, ASecondViewWithPoseDriftJoinsTheSameTracks) {
  FruitletTracker tracker;
  const Pose first = lookAt({0.01, -0.4, 1.01}, {0.01, 0, 1.01});
  const Rendered a = render(kCluster, first);
  const auto da = tracker.addFrame(a.disparity, a.mask, first, camera(), std::nullopt);
  // The second view from 30 degrees aside; its recorded pose is 6 mm off
  // (the cluster, seen through it, shifts by that much).
  const Pose second = lookAt({0.21, -0.35, 1.05}, {0.01, 0, 1.01});
  const Rendered b = render(kCluster, second);
  Pose drifted = second;
  drifted.translation() += Eigen::Vector3d(0.006, 0, 0);
  const auto db = tracker.addFrame(b.disparity, b.mask, drifted, camera(), std::nullopt);
  ASSERT_EQ(tracker.tracks().size(), 3u);
  ASSERT_EQ(db.size(), 3u);
  for (const TrackedDetection& d : db) {
    const auto same = std::find_if(da.begin(), da.end(),
                                   [&](const TrackedDetection& x) { return x.label == d.label; });
    ASSERT_NE(same, da.end());
    EXPECT_EQ(d.track, same->track) << d.label;
    EXPECT_EQ(tracker.tracks()[static_cast<std::size_t>(d.track)].views, 2);
  }
}

TEST(FruitletTracker, AHalfHiddenMaskCoversHalfItsDisc) {
  const Pose pose = lookAt({0, -0.4, 1}, {0, 0, 1});
  const Rendered r = render({kCluster[0]}, pose);
  cv::Mat half = r.mask.clone();
  half.colRange(320, half.cols).setTo(0);  // the image centre column is 319.5
  const int pixels = cv::countNonZero(half);
  const double depth = 0.4;
  EXPECT_NEAR(maskCoverage(pixels, depth, 0.005, camera()), 0.5, 0.03);
  EXPECT_EQ(maskCoverage(0, depth, 0.005, camera()), 0.0);
}

TEST(FruitletTracker, AViewThatShowedLessThanPredictedIsKeptWithItsShortfall) {
  FruitletTracker tracker;
  tracker.setTracks({{{{0, 0, 1}, 0.005}, 0.4, 2, {}}});
  const Eigen::Vector3d eye(0, -0.4, 1);
  tracker.compare(0, eye, 0.8, 0.2);  // a quarter of the promise seen: 3/4 short
  tracker.compare(0, eye, 0.5, 0.0);  // not detected at all: all of it short
  tracker.compare(0, eye, 0.5, 0.6);  // more than predicted: no miss
  tracker.compare(0, eye, 0.0, 0.0);  // nothing promised: no miss
  const std::vector<MissedView>& missed = tracker.tracks()[0].missed;
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_DOUBLE_EQ(missed[0].shortfall, 0.75);
  EXPECT_DOUBLE_EQ(missed[1].shortfall, 1.0);
  EXPECT_EQ(missed[0].eye, eye);
  EXPECT_THROW(tracker.compare(1, eye, 0.5, 0.0), Error);
}

TEST(FruitletTracker, TracksThatMergeKeepTheMissedViewsOfBoth) {
  // Two tracks 2 mm apart (radii 5 mm) are one fruitlet; the next frame,
  // empty, merges them first.
  FruitletTracker tracker;
  tracker.setTracks({{{{0, 0, 1}, 0.005}, 0.4, 2, {{{0, -0.4, 1}, 0.5}}},
                     {{{0.002, 0, 1}, 0.005}, 0.2, 1, {{{0.3, -0.3, 1}, 1.0}}}});
  const cv::Mat disparity(480, 640, CV_32FC1, cv::Scalar(0)),
      mask(480, 640, CV_16UC1, cv::Scalar(0));
  tracker.addFrame(disparity, mask, lookAt({0, -0.4, 1}, {0, 0, 1}), camera(), std::nullopt);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const std::vector<MissedView>& missed = tracker.tracks()[0].missed;
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_DOUBLE_EQ(missed[0].shortfall, 0.5);
  EXPECT_DOUBLE_EQ(missed[1].shortfall, 1.0);
}

TEST(FruitletTracker, FruitletsCsvReadsBackAndRefusesBadRows) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "fvp_fruitlets_csv";
  std::filesystem::create_directories(dir);
  const std::vector<FruitletTrack> tracks = {{{{0.1, -0.2, 1.3}, 0.0052}, 0.93, 4, {}},
                                             {{{0.0, 0.1, 0.9}, 0.004}, 0.0, 1, {}}};
  writeFruitletsCsv(dir / "fruitlets.csv", tracks);
  const std::vector<FruitletTrack> back = readFruitletsCsv(dir / "fruitlets.csv");
  ASSERT_EQ(back.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].sphere.centre, tracks[i].sphere.centre);
    EXPECT_EQ(back[i].sphere.radius, tracks[i].sphere.radius);
    EXPECT_EQ(back[i].best_visible, tracks[i].best_visible);
    EXPECT_EQ(back[i].views, tracks[i].views);
  }
  for (const char* bad : {"0,0,0,1,0.005,1.5,2", "0,0,0,1,-0.005,0.5,2", "0,nan,0,1,0.005,0.5,2",
                          "0,0,0,1,0.005,0.5,0"}) {
    std::ofstream(dir / "bad.csv") << "fruitlet,x,y,z,radius_m,best_visible,views\n" << bad << "\n";
    try {
      readFruitletsCsv(dir / "bad.csv");
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.csv"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(FruitletAssociation, OffsetIsTheMedianAndIgnoresAnOutlier) {
  const std::vector<Eigen::Vector3d> tracks = {{0, 0, 1}, {0.02, 0, 1}, {0, 0, 1.02}, {0.04, 0, 1}};
  const Eigen::Vector3d shift(0.004, -0.002, 0.003);
  std::vector<Eigen::Vector3d> detections;
  for (const Eigen::Vector3d& t : tracks) detections.push_back(t - shift);
  detections[3] += Eigen::Vector3d(0.009, 0, 0);  // one detection far off
  const Eigen::Vector3d offset = frameOffset(tracks, detections, TrackerOptions{});
  EXPECT_LT((offset - shift).norm(), 1e-12);
}

TEST(FruitletAssociation, OneToOneNearestWithinTheGate) {
  const std::vector<Eigen::Vector3d> tracks = {{0, 0, 0}, {0.01, 0, 0}};
  // Detection 0 is nearest to track 0; detection 1 is also nearest to track
  // 0 but farther, so it takes track 1; detection 2 is beyond every gate.
  const std::vector<Eigen::Vector3d> detections = {{0.001, 0, 0}, {0.004, 0, 0}, {0.1, 0, 0}};
  EXPECT_EQ(associateNearest(tracks, detections, 0.008), (std::vector<int>{0, 1, -1}));
  EXPECT_EQ(associateNearest({}, detections, 0.008), (std::vector<int>{-1, -1, -1}));
}

TEST(FruitletAssociation, OverlappingTracksMergeNearestFirst) {
  // 0 and 1 interpenetrate (4 mm apart, radii 5 mm), 1 and 2 touch (10 mm,
  // radii 5 mm) and are two fruitlets; 3 overlaps 2 less than 0 and 1 do.
  const std::vector<FruitletSphere> spheres = {
      {{0, 0, 0}, 0.005}, {{0.004, 0, 0}, 0.005}, {{0.014, 0, 0}, 0.005}, {{0.020, 0, 0}, 0.005}};
  using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;
  EXPECT_EQ(overlappingTracks(spheres, 0.7), (Pairs{{0, 1}, {2, 3}}));
  EXPECT_EQ(overlappingTracks(spheres, 0.5), (Pairs{{0, 1}}));
}

}  // namespace
}  // namespace fvp
