#include "stack/mapping/landmark_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/random.h"
#include "stack/perception/synthetic_clouds.h"

namespace sws::mapping {
namespace {

using perception::AddHalfSeenCylinder;
using perception::All;
using perception::CheckPoleGates;
using perception::DescribeCluster;
using perception::GateVerdict;
using perception::Points3;

// A bike parallel to the curb (y = y0), its tubes and wheels seen from the side: frame points in
// a band 0.1-1.0 m high along 1.7 m of x, centred at x0.
void AddBike(Points3& points, RandomStream& random, double x0, double y0) {
  for (double x = x0 - 0.85; x <= x0 + 0.85; x += 0.015)
    for (double z = 0.1; z <= 1.0; z += 0.06) points.emplace_back(x, y0 + random.Normal(0, 0.01), z);
}

TEST(PoleColumns, FindThePolesABikeJoinsIntoOneCluster) {
  RandomStream random(31, "bike");
  Points3 points;
  // Lamp post at x = 0 and a tree 0.62 m on, both 2.0 m from the lidar; the bike leans on the
  // sidewalk side of the lamp post, touching both (the world's chained bike).
  AddHalfSeenCylinder(points, random, 0.0, 2.0, 0.10, 0.06, 1.9);
  AddHalfSeenCylinder(points, random, 0.62, 2.0, 0.115, 0.06, 1.9);
  AddBike(points, random, 0.1, 1.85);
  const perception::Cluster everything = All(points);
  ASSERT_NE(CheckPoleGates(DescribeCluster(points, everything, {0, 0}), {}), GateVerdict::kPole)
      << "the bike makes the whole cluster fail the gates";

  const LandmarkSegmentationConfig config;
  const perception::GroundPlane ground;  // z = 0
  const std::vector<perception::Cluster> columns = PoleColumns(points, everything, ground, config, {0, 0});
  ASSERT_EQ(columns.size(), 2u);
  std::vector<double> xs;
  for (const perception::Cluster& column : columns) {
    const perception::ClusterShape shape = DescribeCluster(points, column, {0, 0});
    EXPECT_EQ(CheckPoleGates(shape, config.gates), GateVerdict::kPole);
    xs.push_back(shape.centroid.x());
  }
  std::sort(xs.begin(), xs.end());
  // The bike's points inside a column pull its centroid by at most a few centimetres.
  EXPECT_NEAR(xs[0], 0.0, 0.04);
  EXPECT_NEAR(xs[1], 0.62, 0.04);
}

TEST(PoleColumns, FindNoPoleInAWallOrAPersonBesideABench) {
  RandomStream random(32, "clutter");
  const LandmarkSegmentationConfig config;
  const perception::GroundPlane ground;

  Points3 wall;  // a facade with a mullion in front of it, joined at the foot by a sill
  for (double x = -1.5; x <= 1.5; x += 0.015)
    for (double z = 0.06; z <= 1.9; z += 0.03) wall.emplace_back(x, 4.0 + random.Normal(0, 0.01), z);
  AddHalfSeenCylinder(wall, random, 0.0, 3.92, 0.04, 0.06, 1.9);
  EXPECT_TRUE(PoleColumns(wall, All(wall), ground, config, {0, 0}).empty());

  Points3 person;  // a person standing at the end of a bench
  AddHalfSeenCylinder(person, random, 0.0, 2.5, 0.11, 0.06, 0.9);
  AddHalfSeenCylinder(person, random, 0.0, 2.5, 0.22, 0.9, 1.58);
  AddHalfSeenCylinder(person, random, 0.0, 2.5, 0.11, 1.58, 1.8);
  for (double x = 0.2; x <= 2.0; x += 0.015)
    for (double z = 0.4; z <= 0.9; z += 0.03) person.emplace_back(x, 2.4 + random.Normal(0, 0.01), z);
  for (const perception::Cluster& column : PoleColumns(person, All(person), ground, config, {0, 0}))
    EXPECT_NE(CheckPoleGates(DescribeCluster(person, column, {0, 0}), config.gates), GateVerdict::kPole);
}

// A street sign 2 m from the lidar whose plate's bottom edge the scan reaches: the plate, 0.3 m
// along the line of sight at 1.76-1.9 m, makes the cluster fail the roundness gate (tuning world
// 8's sign: 0.044 m wide, 0.28 m deep); its post below post_top_m is a pole, centred on the post.
TEST(PostBelowTop, FindsTheSignPostUnderItsPlate) {
  RandomStream random(33, "sign");
  Points3 points;
  AddHalfSeenCylinder(points, random, 0.0, 2.0, 0.025, 0.06, 1.9, 0.01);
  for (double y = 1.85; y <= 2.15; y += 0.01)
    for (double z = 1.76; z <= 1.9; z += 0.02) points.emplace_back(random.Normal(0, 0.005), y, z);
  const perception::Cluster everything = All(points);
  const perception::ClusterShape whole = DescribeCluster(points, everything, {0, 0});
  ASSERT_EQ(CheckPoleGates(whole, {}), GateVerdict::kNotRound) << "lambda2 / lambda3 " << whole.eigenvalues(1) / whole.eigenvalues(2);

  const LandmarkSegmentationConfig config;
  const perception::GroundPlane ground;  // z = 0
  const perception::Cluster post = PostBelowTop(points, everything, ground, config);
  const perception::ClusterShape shape = DescribeCluster(points, post, {0, 0});
  EXPECT_EQ(CheckPoleGates(shape, config.gates), GateVerdict::kPole);
  EXPECT_NEAR(shape.centroid.x(), 0.0, 0.01);
  EXPECT_NEAR(shape.signature_m, 0.025, 0.01);  // the post's radius
}

// The lower part of a facade is as flat as all of it: no post there.
TEST(PostBelowTop, FindsNoPostInAWall) {
  RandomStream random(34, "wall");
  Points3 wall;
  for (double x = -0.6; x <= 0.6; x += 0.015)
    for (double z = 0.06; z <= 1.9; z += 0.03) wall.emplace_back(x, 4.0 + random.Normal(0, 0.01), z);
  const LandmarkSegmentationConfig config;
  const perception::Cluster post = PostBelowTop(wall, All(wall), perception::GroundPlane(), config);
  EXPECT_NE(CheckPoleGates(DescribeCluster(wall, post, {0, 0}), config.gates), GateVerdict::kPole);
}

// The trike heads along +x: scans 2 cm on are kept, from 5 mm on or from behind (backing up, or
// forward again over ground already scanned) they are not.
TEST(AddsCoverage, KeepsScansAheadOfTheLastKeptOnly) {
  const LandmarkSegmentationConfig config;
  const Eigen::Vector3d last(10.0, 5.0, 0.8);
  EXPECT_TRUE(AddsCoverage(last + Eigen::Vector3d(0.02, 0.0, 0.0), last, 0.0, config));
  EXPECT_TRUE(AddsCoverage(last + Eigen::Vector3d(0.015, 0.015, 0.0), last, 0.0, config)) << "on a curve";
  EXPECT_FALSE(AddsCoverage(last + Eigen::Vector3d(0.005, 0.0, 0.0), last, 0.0, config)) << "standing";
  EXPECT_FALSE(AddsCoverage(last + Eigen::Vector3d(-0.05, 0.0, 0.0), last, 0.0, config)) << "backing up";
  EXPECT_TRUE(AddsCoverage(last + Eigen::Vector3d(-0.05, 0.0, 0.0), last, M_PI, config)) << "heading -x, that move is ahead";
  LandmarkSegmentationConfig any_direction;
  any_direction.skip_scans_behind = false;
  EXPECT_TRUE(AddsCoverage(last + Eigen::Vector3d(-0.05, 0.0, 0.0), last, 0.0, any_direction));
}

}  // namespace
}  // namespace sws::mapping
