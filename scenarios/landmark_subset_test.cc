// The dropout subset: its size, nesting across fractions, and stability when the map is built again.
#include "scenarios/landmark_subset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "stack/common/random.h"

namespace sws::scenarios {
namespace {

std::vector<Eigen::Vector2d> Poles(int count, uint64_t seed) {
  RandomStream r(seed, "poles");
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < count; ++i) p.push_back({r.Uniform(-100, 100), r.Uniform(-100, 100)});
  return p;
}

std::set<size_t> AsSet(const std::vector<size_t>& v) { return {v.begin(), v.end()}; }

TEST(LandmarkSubset, KeepsTheRoundedFractionNestedAcrossFractions) {
  const std::vector<Eigen::Vector2d> poles = Poles(191, 1);
  EXPECT_EQ(LandmarkSubset(poles, poles, 1.0, 3).size(), 191u);
  EXPECT_TRUE(LandmarkSubset(poles, poles, 0.0, 3).empty());
  const std::set<size_t> half = AsSet(LandmarkSubset(poles, poles, 0.5, 3));
  const std::set<size_t> quarter = AsSet(LandmarkSubset(poles, poles, 0.25, 3));
  EXPECT_EQ(half.size(), 96u);  // round(95.5)
  EXPECT_EQ(quarter.size(), 48u);
  EXPECT_TRUE(std::includes(half.begin(), half.end(), quarter.begin(), quarter.end()));
  // Another seed is another subset.
  const std::set<size_t> other = AsSet(LandmarkSubset(poles, poles, 0.5, 4));
  std::vector<size_t> common;
  std::set_intersection(half.begin(), half.end(), other.begin(), other.end(), std::back_inserter(common));
  EXPECT_LT(common.size(), 70u);  // about half of 96 expected
  EXPECT_GT(common.size(), 25u);
}

TEST(LandmarkSubset, AMapBuiltAgainKeepsTheSamePoles) {
  const std::vector<Eigen::Vector2d> truth = Poles(150, 2);
  // Map 1: every pole 5 cm off. Map 2: other errors, a pole missed, a false positive added,
  // in another order.
  RandomStream r(7, "errors");
  std::vector<Eigen::Vector2d> map1, map2;
  std::vector<size_t> pole_of2;
  for (const Eigen::Vector2d& p : truth) map1.push_back(p + Eigen::Vector2d(r.Normal(0, 0.05), r.Normal(0, 0.05)));
  for (size_t k = truth.size(); k-- > 0;) {
    if (k == 17) continue;
    map2.push_back(truth[k] + Eigen::Vector2d(r.Normal(0, 0.05), r.Normal(0, 0.05)));
    pole_of2.push_back(k);
  }
  map2.push_back({150.0, 150.0});
  pole_of2.push_back(999);
  std::set<size_t> kept1, kept2;  // as true pole indices
  for (size_t i : LandmarkSubset(map1, truth, 0.5, 1)) kept1.insert(i);
  for (size_t i : LandmarkSubset(map2, truth, 0.5, 1)) kept2.insert(pole_of2[i]);
  std::vector<size_t> differ;
  std::set_symmetric_difference(kept1.begin(), kept1.end(), kept2.begin(), kept2.end(), std::back_inserter(differ));
  // At most: the missed pole, the false positive, and a pole on either side of the cut each.
  EXPECT_LE(differ.size(), 4u);
  // Without the world, the positions name the landmarks: the same map keeps the same subset.
  EXPECT_EQ(LandmarkSubset(map1, {}, 0.5, 1), LandmarkSubset(map1, {}, 0.5, 1));
  EXPECT_EQ(LandmarkSubset(map1, {}, 0.5, 1).size(), 75u);
}

}  // namespace
}  // namespace sws::scenarios
