#include <gtest/gtest.h>

#include <cmath>
#include <fvp/core/atomic_write.hpp>
#include <fvp/core/error.hpp>
#include <fvp/io/csv.hpp>
#include <fvp/io/tables.hpp>

#include "io_test_support.hpp"

namespace fvp {
namespace {

using test::scratchDir;

TEST(Tables, EveryTableRoundTripsExactly) {
  const auto dir = scratchDir("tables");
  const std::vector<CentroidRow> centroids = {{0, 1, {0.1, -0.2, 1.0 / 3.0}, 250},
                                              {3, 2, {1e-9, 2, 3}, 1}};
  writeCentroids(dir / "centroids.csv", centroids);
  const auto c = readCentroids(dir / "centroids.csv");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].position, centroids[0].position);
  EXPECT_EQ(c[1].frame, 3);
  EXPECT_EQ(c[0].points, 250);

  writeRegistration(dir / "registration.csv", {{5, {0.001, -0.002, 0.0035}}});
  EXPECT_EQ(readRegistration(dir / "registration.csv")[0].offset,
            Eigen::Vector3d(0.001, -0.002, 0.0035));

  writeAssociations(dir / "associations.csv", {{0, 1, 4}, {1, 2, -1}});
  const auto a = readAssociations(dir / "associations.csv");
  EXPECT_EQ(a[1].fruitlet, -1);
  EXPECT_EQ(a[0].fruitlet, 4);

  const EllipseRow e{2, 3, 700.5, 500.25, 60.1, 50.2, 33.3, 345.6, 8.7125};
  writeEllipses(dir / "ellipses.csv", {e});
  const auto eb = readEllipses(dir / "ellipses.csv")[0];
  EXPECT_EQ(eb.minor_px, e.minor_px);
  EXPECT_EQ(eb.size_mm, e.size_mm);
  EXPECT_EQ(eb.angle_deg, e.angle_deg);

  const SizeRow s{1, 11.25, 4, 7, 2, {0.5, 0.25, 1.125}};
  writeSizes(dir / "sizes.csv", {s});
  const auto sb = readSizes(dir / "sizes.csv")[0];
  EXPECT_EQ(sb.size_mm, 11.25);
  EXPECT_EQ(sb.views, 4);
  EXPECT_EQ(sb.position, s.position);
  EXPECT_EQ(readText(dir / "sizes.csv").substr(0, 42),
            "fruitlet,size_mm,views,frame,detection,x,y");
}

TEST(Tables, MetricsJsonRoundTripsAndWritesNullForUndefined) {
  const auto dir = scratchDir("metrics");
  const Metrics m{95.8, 0.613, 6.17, 0.907, 24, 23, 1};
  writeMetrics(dir / "m.json", m);
  const Metrics b = readMetrics(dir / "m.json");
  EXPECT_EQ(b.mp, 95.8);
  EXPECT_EQ(b.mae_mm, 0.613);
  EXPECT_EQ(b.r2, 0.907);
  EXPECT_EQ(b.matched, 23);
  Metrics none;
  none.r2 = std::nan("");
  writeMetrics(dir / "none.json", none);
  EXPECT_NE(readText(dir / "none.json").find("\"r2\": null"), std::string::npos);
  EXPECT_TRUE(std::isnan(readMetrics(dir / "none.json").r2));
}

TEST(Tables, BadCellsAndMissingColumnsAreNamed) {
  const auto dir = scratchDir("tables_bad");
  writeTextAtomic(dir / "a.csv", "frame,detection,fruitlet\n0,1,x\n");
  try {
    readAssociations(dir / "a.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  writeTextAtomic(dir / "b.csv", "frame,detection\n0,1\n");
  EXPECT_THROW(readAssociations(dir / "b.csv"), Error);
  writeTextAtomic(dir / "c.csv", "frame,detection,fruitlet\n0,1\n");
  EXPECT_THROW(readAssociations(dir / "c.csv"), Error);
}

TEST(Csv, FormatNumberIsShortAndExact) {
  EXPECT_EQ(formatNumber(0.5), "0.5");
  EXPECT_EQ(formatNumber(12), "12");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(formatNumber(third)), third);
}

}  // namespace
}  // namespace fvp
