// Properties every generated world must have: determinism, the spec's counts and distributions,
// poles on sidewalks and clear of buildings and each other, reachable destinations.
#include "worlds/world_generator.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "worlds/mjcf_writer.h"
#include "worlds/route_network.h"
#include "worlds/world_files.h"

namespace sws::worlds {
namespace {

std::string WorldPath(const std::string& name) { return std::string(SWS_SOURCE_DIR) + "/worlds/" + name + ".yaml"; }

World Generate(const std::string& name, uint64_t seed = 1) { return GenerateWorld(LoadWorldSpec(WorldPath(name)), seed); }

// Every output file of a world, as text.
std::string AllOutputs(const World& w) {
  return WorldToMjcf(w) + LandmarksGeoJson(w).dump() + RouteGeoJson(w).dump() + WorldSummary(w).dump();
}

const PoleTypeSpec& TypeSpec(const PolesSpec& s, PoleType t) {
  switch (t) {
    case PoleType::kTree: return s.tree;
    case PoleType::kParkingMeter: return s.parking_meter;
    case PoleType::kLampPost: return s.lamp_post;
    case PoleType::kStreetSign: return s.street_sign;
    case PoleType::kFireHydrant: return s.fire_hydrant;
  }
  return s.tree;
}

double CircleBoxGap(const Eigen::Vector2d& c, double r, const AlignedBox2d& box) {
  return std::sqrt(box.squaredExteriorDistance(c)) - r;
}

}  // namespace

TEST(WorldGenerator, EveryShippedWorldLoadsAndGenerates) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SWS_SOURCE_DIR) + "/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const WorldSpec spec = LoadWorldSpec(entry.path());
    const World w = GenerateWorld(spec, spec.seed);
    EXPECT_FALSE(w.poles.empty());
    EXPECT_FALSE(w.route.nodes.empty());
    EXPECT_EQ(w.route.destinations.size(), spec.destinations.size());
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(WorldGenerator, SameSeedSameBytesOtherSeedOtherWorld) {
  const std::string a = AllOutputs(Generate("lehigh_loop", 7));
  const std::string b = AllOutputs(Generate("lehigh_loop", 7));
  const std::string c = AllOutputs(Generate("lehigh_loop", 8));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(WorldGenerator, LehighLoopMatchesThePapersTestArea) {
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const World w = Generate("lehigh_loop", seed);
    EXPECT_NEAR(w.loop_length_m, 944.0, 944.0 * 0.01);  // paper: about 944 m
    EXPECT_EQ(w.crossings.size(), 6u);                   // six street crossings with stops
    EXPECT_EQ(w.route.destinations.size(), 10u);         // ten named destinations
    EXPECT_NEAR(static_cast<double>(w.poles.size()), 187.0, 187.0 * 0.06);  // about 187 poles
    EXPECT_NEAR(w.MaxGrade(), 0.085, 1e-9);
    std::set<PoleType> types;
    for (const Pole& p : w.poles) types.insert(p.type);
    EXPECT_EQ(types.size(), kPoleTypes.size()) << "every pole type is present";
  }
}

TEST(WorldGenerator, OtherShippedWorldsMatchTheirTargets) {
  const World second = Generate("second_block");
  EXPECT_NEAR(second.loop_length_m, 585.0, 585.0 * 0.01);
  EXPECT_NEAR(static_cast<double>(second.poles.size()), 129.0, 129.0 * 0.1);
  int supports = 0, fence_posts = 0;
  for (const Distractor& d : second.distractors) {
    supports += d.type == DistractorType::kWindowSupport || d.type == DistractorType::kDoorSupport;
    fence_posts += d.type == DistractorType::kFencePost;
  }
  EXPECT_GT(supports, 0);
  EXPECT_GT(fence_posts, 0);
  EXPECT_NEAR(Generate("gps_triangle").loop_length_m, 80.0, 0.8);
  const World city = Generate("city");
  EXPECT_GE(city.blocks.size(), 20u);
}

TEST(WorldGenerator, PoleSizesFollowTheirTypeDistributions) {
  const World w = Generate("lehigh_loop");
  for (PoleType t : kPoleTypes) {
    const PoleTypeSpec& s = TypeSpec(w.spec.poles, t);
    double sum = 0;
    int n = 0;
    for (const Pole& p : w.poles) {
      if (p.type != t) continue;
      EXPECT_GE(p.radius_m, s.radius_min_m);
      EXPECT_LE(p.radius_m, s.radius_max_m);
      EXPECT_GE(p.height_m, s.height_min_m);
      EXPECT_LE(p.height_m, s.height_max_m);
      sum += p.radius_m;
      ++n;
    }
    ASSERT_GT(n, 5) << PoleTypeName(t);
    // Uniform radii: the mean is the midpoint within 4 standard errors.
    const double width = s.radius_max_m - s.radius_min_m;
    EXPECT_NEAR(sum / n, (s.radius_min_m + s.radius_max_m) / 2, 4 * width / std::sqrt(12.0 * n) + 1e-12) << PoleTypeName(t);
  }
}

TEST(WorldGenerator, PolesStandOnSidewalksClearOfBuildingsStreetsAndEachOther) {
  for (const char* name : {"lehigh_loop", "second_block", "tiny", "city"}) {
    SCOPED_TRACE(name);
    const World w = Generate(name);
    for (const Pole& p : w.poles) {
      const auto block = w.BlockAt(p.position);
      ASSERT_TRUE(block.has_value()) << "pole " << p.id << " stands in a street";
      const Block& b = w.blocks[*block];
      // The whole base circle is on the block, and on its sidewalk band (not in the lot).
      const Eigen::Vector2d to_curb = (p.position - b.curb_box.min()).cwiseMin(b.curb_box.max() - p.position);
      EXPECT_GE(to_curb.minCoeff(), p.radius_m) << "pole " << p.id << " overhangs the curb";
      EXPECT_FALSE(b.lot_box.contains(p.position)) << "pole " << p.id << " is inside the lot";
      for (const Building& bld : w.buildings) {
        EXPECT_GT(CircleBoxGap(p.position, p.radius_m, bld.footprint), 0.0) << "pole " << p.id << " is inside a building";
      }
    }
    for (size_t i = 0; i < w.poles.size(); ++i) {
      for (size_t j = i + 1; j < w.poles.size(); ++j) {
        const double gap = (w.poles[i].position - w.poles[j].position).norm() - w.poles[i].radius_m - w.poles[j].radius_m;
        EXPECT_GE(gap, w.spec.poles.min_gap_m - 1e-9) << "poles " << i << " and " << j << " overlap";
      }
    }
  }
}

// A standing person stands at least 0.6 m off the loop's drive line, where the route driver's
// dodge gets past: on the line itself, two of them with a pole beside them blocked city world
// 1006's lap for good.
TEST(WorldGenerator, StandingPedestriansLeaveTheLoopsDriveLineFree) {
  for (const char* name : {"lehigh_loop", "second_block", "tiny", "city"}) {
    // 6 and 28: a person placed beside lehigh_loop's path just before a corner stood 0.3 m from
    // the path after it.
    for (uint64_t seed : {1, 6, 28, 1006, 1007}) {
      SCOPED_TRACE(std::string(name) + " seed " + std::to_string(seed));
      const World w = Generate(name, seed);
      ASSERT_FALSE(w.loop.empty());
      for (const Pedestrian& p : w.pedestrians) {
        if (p.walking) continue;
        EXPECT_GE(w.NearestOnLoop(p.path[0]).second, 0.6 - 1e-9) << "pedestrian " << p.id;
      }
    }
  }
}

TEST(WorldGenerator, PedestriansWalkAtTheirSpeedsAsAFunctionOfTime) {
  const World w = Generate("lehigh_loop");
  int walking = 0;
  for (const Pedestrian& p : w.pedestrians) {
    if (!p.walking) {
      EXPECT_EQ(p.PositionAt(0.0), p.PositionAt(100.0));
      continue;
    }
    ++walking;
    EXPECT_GE(std::abs(p.speed_mps), w.spec.pedestrians.speed_min_mps);
    EXPECT_LE(std::abs(p.speed_mps), w.spec.pedestrians.speed_max_mps);
    // Over 0.5 s the straight-line displacement is at most, and away from corners equal to,
    // speed x time.
    const double d = (p.PositionAt(10.5) - p.PositionAt(10.0)).norm();
    EXPECT_LE(d, std::abs(p.speed_mps) * 0.5 + 1e-9);
  }
  EXPECT_EQ(walking, w.spec.pedestrians.walking);
}

TEST(WorldGenerator, EveryDestinationReachesEveryOther) {
  for (const char* name : {"lehigh_loop", "second_block", "gps_triangle", "tiny", "city"}) {
    SCOPED_TRACE(name);
    const World w = Generate(name);
    for (const Destination& a : w.route.destinations) {
      for (const Destination& b : w.route.destinations) {
        EXPECT_TRUE(ShortestPath(w.route, a.node, b.node).has_value()) << a.name << " -> " << b.name;
      }
    }
  }
}

TEST(WorldGenerator, RouteEdgesCarryLengthSpeedStopAndWeight) {
  const World w = Generate("lehigh_loop");
  int stops = 0, closed = 0;
  for (const RouteEdge& e : w.route.edges) {
    const RouteNode& a = w.route.nodes[e.from];
    const RouteNode& b = w.route.nodes[e.to];
    EXPECT_NEAR(e.length_m, std::hypot((a.position - b.position).norm(), a.elevation_m - b.elevation_m), 1e-9);
    const double wait = e.stop ? w.spec.route.stop_wait_s : 0.0;
    EXPECT_NEAR(e.weight_s, e.length_m / e.speed_limit_mps + wait, 1e-9);
    stops += e.stop;
    closed += e.closed;
  }
  EXPECT_EQ(stops, 12) << "six crossings, both directions";
  EXPECT_GT(closed, 0) << "the Vine Street closure between destinations 1 and 10";
  // The closure forces 1 -> 10 the long way round.
  const auto path = ShortestPath(w.route, w.route.destinations[0].node, w.route.destinations[9].node);
  ASSERT_TRUE(path.has_value());
  double length = 0;
  for (size_t k = 0; k + 1 < path->size(); ++k) length += (w.route.nodes[(*path)[k]].position - w.route.nodes[(*path)[k + 1]].position).norm();
  EXPECT_GT(length, w.loop_length_m / 2);
}

}  // namespace sws::worlds
