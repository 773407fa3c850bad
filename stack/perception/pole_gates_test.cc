#include "stack/perception/pole_gates.h"

#include <gtest/gtest.h>

#include "stack/common/random.h"
#include "stack/perception/synthetic_clouds.h"

namespace sws::perception {
namespace {

TEST(PoleGates, AcceptCylindersOfManyRadiiWithTheirRadiusAsSignature) {
  RandomStream random(11, "poles");
  for (double radius : {0.025, 0.035, 0.045, 0.08, 0.12, 0.16, 0.24}) {
    for (double height : {0.7, 1.4, 3.0}) {
      Points3 points;
      AddHalfSeenCylinder(points, random, 0.0, 3.0, radius, 0.06, height);
      const ClusterShape shape = DescribeCluster(points, All(points), {0, 0});
      EXPECT_EQ(CheckPoleGates(shape, {}), GateVerdict::kPole) << "r " << radius << " h " << height;
      EXPECT_NEAR(shape.signature_m, radius, 0.2 * radius + 0.01) << "r " << radius;
      EXPECT_NEAR(shape.centroid.x(), 0.0, 0.01);
    }
  }
}

TEST(PoleGates, RejectPlanesBoxesAndTiltedThings) {
  RandomStream random(12, "planes");
  PoleGateConfig config;
  Points3 strip;  // a facade strip 0.4 m wide and 3 m tall, as at the leading edge of a window
  for (double x = 0; x <= 0.4; x += 0.015)
    for (double z = 0.06; z <= 3.0; z += 0.03) strip.emplace_back(x, 4.0 + random.Normal(0, 0.01), z);
  EXPECT_EQ(CheckPoleGates(DescribeCluster(strip, All(strip), {0, 0}), config), GateVerdict::kNotRound);

  Points3 box;  // a 0.6 m wide utility box face, 1.2 m tall
  for (double x = 0; x <= 0.6; x += 0.015)
    for (double z = 0.06; z <= 1.2; z += 0.03) box.emplace_back(x, 3.0 + random.Normal(0, 0.01), z);
  EXPECT_NE(CheckPoleGates(DescribeCluster(box, All(box), {0, 0}), config), GateVerdict::kPole);

  Points3 bench;  // long and low
  for (double x = 0; x <= 1.8; x += 0.015)
    for (double z = 0.4; z <= 0.9; z += 0.03) bench.emplace_back(x, 2.5 + random.Normal(0, 0.01), z);
  EXPECT_EQ(CheckPoleGates(DescribeCluster(bench, All(bench), {0, 0}), config), GateVerdict::kNotVertical);

  Points3 leaning;  // a pole leaning 30 degrees
  for (double z = 0.06; z <= 2.0; z += 0.01) leaning.emplace_back(0.58 * z + random.Normal(0, 0.01), 3.0, z);
  EXPECT_EQ(CheckPoleGates(DescribeCluster(leaning, All(leaning), {0, 0}), config), GateVerdict::kNotVertical);
}

TEST(PoleGates, RejectPeopleShapedClusters) {
  RandomStream random(13, "people");
  for (double torso : {0.17, 0.2, 0.24}) {
    for (double height : {1.55, 1.75, 1.9}) {
      Points3 person;  // legs, torso and head, as the world's pedestrians are built
      AddHalfSeenCylinder(person, random, 0.0, 2.5, 0.11, 0.06, 0.9);
      AddHalfSeenCylinder(person, random, 0.0, 2.5, torso, 0.9, height - 0.22);
      AddHalfSeenCylinder(person, random, 0.0, 2.5, 0.11, height - 0.22, height);
      const ClusterShape shape = DescribeCluster(person, All(person), {0, 0});
      EXPECT_EQ(CheckPoleGates(shape, {}), GateVerdict::kPersonShaped) << torso << " " << height;
      PoleGateConfig off;
      off.reject_person_shaped = false;
      EXPECT_EQ(CheckPoleGates(shape, off), GateVerdict::kPole) << "only the person gate rejects it";
    }
  }
  // A parking meter (post with a wider head on top) is not a person.
  Points3 meter;
  AddHalfSeenCylinder(meter, random, 0.0, 2.0, 0.045, 0.06, 1.0);
  AddHalfSeenCylinder(meter, random, 0.0, 2.0, 0.11, 1.0, 1.35);
  EXPECT_EQ(CheckPoleGates(DescribeCluster(meter, All(meter), {0, 0}), {}), GateVerdict::kPole);
  // Nor is a double-headed one: a head as wide as a torso (0.37 m) that ends 1.3 m up, where a
  // person goes on to shoulders and a head.
  Points3 double_meter;
  AddHalfSeenCylinder(double_meter, random, 0.0, 2.0, 0.045, 0.06, 1.0);
  AddHalfSeenCylinder(double_meter, random, 0.0, 2.0, 0.185, 1.0, 1.3);
  const ClusterShape double_shape = DescribeCluster(double_meter, All(double_meter), {0, 0});
  ASSERT_GE(double_shape.torso_band_width_m, 0.30) << "as wide as a torso";
  EXPECT_EQ(CheckPoleGates(double_shape, {}), GateVerdict::kPole);
}

TEST(PoleGates, TooFewPointsAndTooShort) {
  Points3 few = {{0, 3, 0.1f}, {0, 3, 0.5f}, {0, 3, 1.0f}};
  EXPECT_EQ(CheckPoleGates(DescribeCluster(few, All(few), {0, 0}), {}), GateVerdict::kTooFewPoints);
  RandomStream random(14, "stub");
  Points3 stub;
  AddHalfSeenCylinder(stub, random, 0.0, 3.0, 0.05, 0.06, 0.3);
  EXPECT_EQ(CheckPoleGates(DescribeCluster(stub, All(stub), {0, 0}), {}), GateVerdict::kTooShort);
}

}  // namespace
}  // namespace sws::perception
