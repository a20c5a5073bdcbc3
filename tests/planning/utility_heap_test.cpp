#include <gtest/gtest.h>

#include <algorithm>
#include <fvp/core/rng.hpp>
#include <fvp/planning/utility_heap.hpp>

namespace {

fvp::Candidate withUtility(double u, int index) {
  fvp::Candidate c;
  c.utility = u;
  c.index = index;
  return c;
}

TEST(UtilityHeap, PopsInDescendingUtilityThenSamplingOrder) {
  fvp::Rng rng(3);
  std::vector<fvp::Candidate> all;
  for (int i = 0; i < 300; ++i)  // few distinct values: many ties
    all.push_back(withUtility(static_cast<double>(rng.integer(0, 9)) / 10.0, i));
  std::vector<fvp::Candidate> expected = all;
  std::stable_sort(expected.begin(), expected.end(),
                   [](const auto& a, const auto& b) { return a.utility > b.utility; });
  fvp::UtilityHeap heap(all);
  for (const auto& e : expected) {
    ASSERT_FALSE(heap.empty());
    const fvp::Candidate c = heap.pop();
    EXPECT_EQ(c.index, e.index);
    EXPECT_EQ(c.utility, e.utility);
  }
  EXPECT_TRUE(heap.empty());
}

TEST(UtilityHeap, PushKeepsTheMaximumOnTop) {
  fvp::UtilityHeap heap;
  const double values[] = {0.2, -1.0, 0.7, 0.7, 0.1};
  for (int i = 0; i < 5; ++i) heap.push(withUtility(values[i], i));
  EXPECT_EQ(heap.size(), 5u);
  EXPECT_EQ(heap.top().index, 2);
  EXPECT_EQ(heap.pop().index, 2);
  EXPECT_EQ(heap.pop().index, 3);
  EXPECT_EQ(heap.pop().index, 0);
}

TEST(UtilityHeap, PopAboveStopsAtTheThreshold) {
  fvp::UtilityHeap heap({withUtility(0.5, 0), withUtility(0.05, 1), withUtility(0.3, 2)});
  EXPECT_EQ(heap.popAbove(0.1)->index, 0);
  EXPECT_EQ(heap.popAbove(0.1)->index, 2);
  EXPECT_FALSE(heap.popAbove(0.1).has_value());
  EXPECT_EQ(heap.size(), 1u);                     // the one below the threshold stays
  EXPECT_FALSE(heap.popAbove(0.05).has_value());  // strictly above
  EXPECT_EQ(heap.popAbove(0.0)->index, 1);
  EXPECT_FALSE(heap.popAbove(-1.0).has_value());
  EXPECT_THROW(heap.pop(), std::exception);
}

TEST(Utility, IsGainMinusWeightedDistance) {
  fvp::Candidate c;
  c.pose.translation() = Eigen::Vector3d(1, 2, 2);
  c.ig = 0.8;
  fvp::setUtility(c, Eigen::Vector3d(1, -1, -2), 0.2);
  EXPECT_DOUBLE_EQ(c.cost, 5.0);
  EXPECT_NEAR(c.utility, 0.8 - 0.2 * 5.0, 1e-12);
}

TEST(Utility, RelaxedOrderIsGainThenTheFartherView) {
  // IG 0.3 far, IG 0.3 near, IG 0.31 near, IG 0 far, IG 0 near, no IG.
  const double igs[] = {0.3, 0.3, 0.31, 0.0, 0.0};
  const double costs[] = {0.9, 0.1, 0.1, 1.2, 0.2};
  fvp::UtilityHeap heap;
  for (int i = 0; i < 5; ++i) {
    fvp::Candidate c = withUtility(-1, i);
    c.ig = igs[i];
    c.cost = costs[i];
    fvp::setRelaxedUtility(c);
    heap.push(c);
  }
  fvp::Candidate naive = withUtility(-5, 5);  // naive samplers have no IG: left alone
  fvp::setRelaxedUtility(naive);
  EXPECT_EQ(naive.utility, -5);
  heap.push(naive);
  std::vector<int> order;
  while (!heap.empty()) order.push_back(heap.pop().index);
  EXPECT_EQ(order, (std::vector<int>{2, 0, 1, 3, 4, 5}));
}

}  // namespace
