#include "stack/mapping/route_generation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>

#include "stack/common/error.h"
#include "stack/mapping/route_evaluation.h"
#include "stack/mapping/route_files.h"

namespace sws::mapping {
namespace {

constexpr double kWheelbaseM = 1.15;  // the trike's (robot/trike.yaml)

// Elevation of the surface under the drive at path length s (m).
using Surface = std::function<double(double s_m)>;

// A drive along the polyline `path` at 1 m/s, stopping `short_m` before its end, sampled every
// 5 cm. Its elevation is what the pose EKF tracks for base_link on the rear axle: the pitch is
// the mean slope under the wheelbase, so z(s) is the surface's mean over [s, s + wheelbase].
PoseTrack Drive(const std::vector<Eigen::Vector2d>& path, const Surface& surface, double short_m = 0.0) {
  double total = 0.0;
  for (size_t i = 0; i + 1 < path.size(); ++i) total += (path[i + 1] - path[i]).norm();
  std::vector<PoseSample> samples;
  size_t seg = 0;
  double seg_start = 0.0;
  for (double s = 0.0; s <= total - short_m; s += 0.05) {
    while (seg + 2 < path.size() && s > seg_start + (path[seg + 1] - path[seg]).norm()) {
      seg_start += (path[seg + 1] - path[seg]).norm();
      ++seg;
    }
    const Eigen::Vector2d d = (path[seg + 1] - path[seg]).normalized();
    const Eigen::Vector2d xy = path[seg] + d * (s - seg_start);
    double z = 0.0;
    for (int k = 0; k < 24; ++k) z += surface(s + kWheelbaseM * (k + 0.5) / 24) / 24;
    PoseSample p;
    p.stamp = Time::FromSeconds(s);
    p.state << xy.x(), xy.y(), z, std::atan2(d.y(), d.x()), 0.0;
    p.covariance = TrikePoseEkf::Covariance::Identity() * 1e-4;
    samples.push_back(p);
  }
  return PoseTrack(std::move(samples));
}

// A street crossing from curb s0 to curb s1: 0.15 m curb, 1.8 m ramps in the street (worlds/).
double Dip(double s, double s0, double s1) {
  constexpr double kCurbM = 0.15, kRampM = 1.8;
  if (s <= s0 || s >= s1) return 0.0;
  return -kCurbM * std::min({1.0, (s - s0) / kRampM, (s1 - s) / kRampM});
}

// Piecewise-linear elevation through (s, z) points, constant beyond them.
double Piecewise(double s, const std::vector<std::pair<double, double>>& points) {
  if (s <= points.front().first) return points.front().second;
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const auto [s0, z0] = points[i];
    const auto [s1, z1] = points[i + 1];
    if (s <= s1) return z0 + (z1 - z0) * (s - s0) / (s1 - s0);
  }
  return points.back().second;
}

const std::vector<Eigen::Vector2d> kRectangle = {{0, 0}, {60, 0}, {60, 40}, {0, 40}, {0, 0}};  // 200 m

bool HasEdge(const RouteNetwork& r, int from, int to) {
  for (const RouteEdge& e : r.edges)
    if (e.from == from && e.to == to) return true;
  return false;
}

double DistanceToRoute(const RouteNetwork& r, const Eigen::Vector2d& p) {
  double best = 1e9;
  for (const RouteEdge& e : r.edges) {
    const Eigen::Vector2d a = r.nodes[e.from].position_m, b = r.nodes[e.to].position_m;
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-12), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - p).norm());
  }
  return best;
}

TEST(RouteGeneration, ALoopDriveGivesAStronglyConnectedLoopWithEveryStretchBothWays) {
  const RouteGenerationConfig config;
  const PoseTrack track = Drive(kRectangle, [](double) { return 0.0; }, 0.6);  // ends 0.6 m short
  const RouteNetwork route = GenerateRoute(track, config);
  ASSERT_TRUE(route.closed_loop);
  EXPECT_TRUE(IsStronglyConnected(route));
  // A loop of n waypoints has n stretches, each once each way.
  EXPECT_EQ(route.edges.size(), 2 * route.nodes.size());
  for (const RouteEdge& e : route.edges) {
    EXPECT_TRUE(HasEdge(route, e.to, e.from)) << e.from << " -> " << e.to;
    EXPECT_LE(e.length_m, config.waypoint_spacing_m + 1e-9);
    EXPECT_FALSE(e.stop);  // a level drive has no crossings
  }
  // 200 m at most 5 m apart: at least 40 waypoints; corners get their own, so the drive stays
  // within max_deviation_m (plus the 0.1 m profile resolution) of the edges.
  EXPECT_GE(route.nodes.size(), 40u);
  for (const PoseSample& p : track.samples())
    EXPECT_LE(DistanceToRoute(route, p.state.head<2>()), config.max_deviation_m + 0.1) << p.state.head<2>().transpose();
  for (const Eigen::Vector2d& corner : kRectangle) EXPECT_LE(DistanceToRoute(route, corner), 0.25);

  // Out and back on the same sidewalk ends at the start too, but does not go round.
  const RouteNetwork back = GenerateRoute(Drive({{0, 0}, {50, 0}, {50, 0.5}, {0, 0.5}}, [](double) { return 0.0; }), config);
  EXPECT_FALSE(back.closed_loop);
  EXPECT_TRUE(IsStronglyConnected(back));
  EXPECT_EQ(back.edges.size(), 2 * (back.nodes.size() - 1));
}

TEST(RouteGeneration, TheRoutePassesOverTheRidersSwervesAndRestoresTheCornersHeRounded) {
  // The rectangle ridden as a trike does: corners rounded with a 3.5 m radius, a 1.2 m swerve
  // around a pedestrian for 6 m of the first side, then back on the line.
  std::vector<Eigen::Vector2d> ridden;
  const double r = 3.5;
  const Eigen::Vector2d corners[4] = {{60, 0}, {60, 40}, {0, 40}, {0, 0}};
  const Eigen::Vector2d dirs[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  ridden.push_back({r, 0});
  for (double x = r; x < 60 - r; x += 0.25) {
    const double bump = std::clamp(std::min(x - 20.0, 27.0 - x) / 0.6, 0.0, 1.0);  // 20-27 m, 0.6 m ramps
    ridden.push_back({x, 1.2 * bump});
  }
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d in = dirs[k], out = dirs[(k + 1) % 4];
    const Eigen::Vector2d centre = corners[k] - in * r + out * r;
    for (double a = 0; a <= M_PI / 2 + 1e-9; a += M_PI / 40)
      ridden.push_back(centre - out * r * std::cos(a) + in * r * std::sin(a));
    if (k < 3) ridden.push_back(corners[(k + 1) % 4] - out * r);
  }
  const RouteGenerationConfig config;
  const RouteNetwork route = GenerateRoute(Drive(ridden, [](double) { return 0.0; }, 0.3), config);
  ASSERT_TRUE(route.closed_loop);
  // Every point of the sidewalk's own line is near the route, and every waypoint near that line.
  const auto to_rectangle = [&](const Eigen::Vector2d& p) {
    double best = 1e9;
    for (size_t i = 0; i + 1 < kRectangle.size(); ++i) {
      const Eigen::Vector2d a = kRectangle[i], b = kRectangle[i + 1];
      const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + t * (b - a) - p).norm());
    }
    return best;
  };
  for (size_t i = 0; i + 1 < kRectangle.size(); ++i)
    for (double f = 0; f <= 1.0; f += 0.02) {
      const Eigen::Vector2d p = kRectangle[i] + f * (kRectangle[i + 1] - kRectangle[i]);
      EXPECT_LE(DistanceToRoute(route, p), 0.25) << p.transpose();
    }
  for (const RouteNode& n : route.nodes) EXPECT_LE(to_rectangle(n.position_m), 0.25) << n.position_m.transpose();
  // The ridden drive itself is 1.2 m off at the swerve and 1.45 m off at each corner.
  RouteGenerationConfig as_ridden = config;
  as_ridden.swerve_window_m = 0.0;
  as_ridden.corner_arc_m = 0.0;
  const RouteNetwork raw = GenerateRoute(Drive(ridden, [](double) { return 0.0; }, 0.3), as_ridden);
  EXPECT_GT(DistanceToRoute(raw, {60, 0}), 1.3);
  double worst = 0.0;
  for (const RouteNode& n : raw.nodes) worst = std::max(worst, to_rectangle(n.position_m));
  EXPECT_GT(worst, 1.1);
}

TEST(RouteGeneration, WeightIsLengthOverSpeedLimitPlusTheStopWait) {
  RouteGenerationConfig config;
  config.sidewalk_speed_mps = 1.1;
  config.crossing_speed_mps = 0.9;
  config.stop_wait_s = 30.0;
  // A climb (the 3D length counts it) and one crossing at 100-112 m.
  const Surface surface = [](double s) { return Piecewise(s, {{20, 0}, {80, 5.1}}) + Dip(s, 100, 112); };
  const RouteNetwork route = GenerateRoute(Drive({{0, 0}, {150, 0}}, surface), config);
  ASSERT_FALSE(route.edges.empty());
  int stops = 0;
  for (const RouteEdge& e : route.edges) {
    const RouteNode& a = route.nodes[e.from];
    const RouteNode& b = route.nodes[e.to];
    EXPECT_NEAR(e.length_m, std::hypot((b.position_m - a.position_m).norm(), b.elevation_m - a.elevation_m), 1e-9);
    EXPECT_DOUBLE_EQ(e.speed_limit_mps, e.stop ? 0.9 : 1.1);
    EXPECT_NEAR(e.weight_s, e.length_m / e.speed_limit_mps + (e.stop ? 30.0 : 0.0), 1e-9);
    stops += e.stop ? 1 : 0;
  }
  EXPECT_EQ(stops, 2);  // the crossing, once each way
  EXPECT_GT(route.drive_length_m, 149.0);
}

// 300 m along y = 0: a 8.5 % descent levelling off 3 m before crossing 1 (curbs at 100 and
// 112 m, the street level) and going on down 3 m after it; crossing 2 (200-210 m) on the flat;
// and things that are not crossings: a 3 cm pothole at 150 m, a speed hump at 180 m, the kinks
// where the grades level off, and a 60 m wide valley 0.6 m deep (230-290 m).
const std::vector<Eigen::Vector2d> kStraight = {{0, 0}, {300, 0}};
double HillyStreet(double s) {
  const double grades = Piecewise(s, {{0, 0}, {20, 0}, {97, -6.545}, {115, -6.545}, {170, -11.22}, {230, -11.22}, {260, -11.82}, {290, -11.22}});
  const double pothole = (s > 150 && s < 151) ? -0.03 : 0.0;
  const double hump = std::max(0.0, 0.1 - std::abs(s - 180) * 0.1 / 1.5);
  return grades + Dip(s, 100, 112) + Dip(s, 200, 210) + pothole + hump;
}

TEST(RouteGeneration, TwoRampDipsGiveExactlyTwoCrossingsAtTheirCurbs) {
  const RouteGenerationConfig config;
  const RouteNetwork route = GenerateRoute(Drive(kStraight, HillyStreet), config);
  EXPECT_FALSE(route.closed_loop);
  ASSERT_EQ(route.suggested_crossings, 2);
  ASSERT_EQ(route.crossings.size(), 2u);
  // Within 0.3 m of the curbs: the half-depth points of a straight ramp seen through the
  // wheelbase are exact up to the 0.1 m profile spacing; 0.3 m leaves room for the sampling.
  const Eigen::Vector2d curbs[2][2] = {{{100, 0}, {112, 0}}, {{200, 0}, {210, 0}}};
  for (int k = 0; k < 2; ++k) {
    const RouteCrossing& x = route.crossings[k];
    EXPECT_EQ(x.source, "suggested");
    EXPECT_LE((x.start_m - curbs[k][0]).norm(), 0.3) << "crossing " << k << " starts at " << x.start_m.transpose();
    EXPECT_LE((x.end_m - curbs[k][1]).norm(), 0.3) << "crossing " << k << " ends at " << x.end_m.transpose();
    EXPECT_NEAR(x.depth_m, 0.15, 0.02);
  }
  // Each is one stop edge each way, curb to curb, at the crossing speed limit.
  std::set<std::pair<int, int>> stretches;
  for (const RouteEdge& e : route.edges) {
    if (!e.stop) continue;
    stretches.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
    EXPECT_DOUBLE_EQ(e.speed_limit_mps, config.crossing_speed_mps);
  }
  ASSERT_EQ(stretches.size(), 2u);
  for (const auto& [a, b] : stretches) {
    const double x0 = route.nodes[a].position_m.x(), x1 = route.nodes[b].position_m.x();
    EXPECT_TRUE(std::abs(x0 - 100) < 0.3 || std::abs(x0 - 200) < 0.3) << x0;
    EXPECT_TRUE(std::abs(x1 - 112) < 0.3 || std::abs(x1 - 210) < 0.3) << x1;
  }
  EXPECT_TRUE(IsStronglyConnected(route));

  RouteGenerationConfig off = config;
  off.suggest_crossings = false;
  EXPECT_TRUE(GenerateRoute(Drive(kStraight, HillyStreet), off).crossings.empty());
}

const MapFrame kFrame(GeoOrigin{40.607, -75.378, 110.0});

TEST(RouteGeneration, AnnotationsRemoveAddAndRedefineCrossingsAndSetStretches) {
  const RouteGenerationConfig config;
  const RouteAnnotations annotations = ParseRouteAnnotations(R"(
remove_crossings:
  - {name: not a street, at: {x_m: 106, y_m: 0.5}}
crossings:
  - {name: mid-block, from: {x_m: 140, y_m: 0.3}, to: {x_m: 150, y_m: -0.3}, speed_limit_mps: 0.8, street: Test Street}
  - {name: no stop here, from: {x_m: 199.5, y_m: 0}, to: {x_m: 210.5, y_m: 0}, stop: false}
stretches:
  - {name: slow zone, points: [{x_m: 250, y_m: 0}, {x_m: 270, y_m: 0}], radius_m: 1.0, speed_limit_mps: 0.5}
  - {name: closed bit, points: [{x_m: 40, y_m: 0}], radius_m: 3.0, closed: true}
)", "test.yaml", kFrame);
  const RouteNetwork route = GenerateRoute(Drive(kStraight, HillyStreet), config, annotations);
  EXPECT_EQ(route.suggested_crossings, 2);
  EXPECT_EQ(route.removed_crossings, 2);  // one removed, one redefined
  EXPECT_EQ(route.annotated_crossings, 2);
  ASSERT_EQ(route.crossings.size(), 2u);
  const RouteCrossing& mid = route.crossings[0];
  EXPECT_EQ(mid.name, "mid-block");
  EXPECT_LE((mid.start_m - Eigen::Vector2d(140, 0)).norm(), 0.1);
  EXPECT_LE((mid.end_m - Eigen::Vector2d(150, 0)).norm(), 0.1);
  EXPECT_FALSE(route.crossings[1].stop);

  int stops = 0, slow = 0, closed = 0;
  for (const RouteEdge& e : route.edges) {
    const Eigen::Vector2d m = (route.nodes[e.from].position_m + route.nodes[e.to].position_m) / 2;
    if (e.stop) {
      ++stops;
      EXPECT_DOUBLE_EQ(e.speed_limit_mps, 0.8);
      EXPECT_EQ(e.street, "Test Street");
      EXPECT_NEAR(m.x(), 145, 0.2);
    }
    if (m.x() > 249 && m.x() < 271) {
      ++slow;
      EXPECT_DOUBLE_EQ(e.speed_limit_mps, 0.5);
      EXPECT_NEAR(e.weight_s, e.length_m / 0.5, 1e-9);
    }
    if (e.closed) {
      ++closed;
      EXPECT_LE((m - Eigen::Vector2d(40, 0)).norm(), 3.0);
    }
    if (std::abs(m.x() - 205) < 1) {
      EXPECT_FALSE(e.stop);  // crossing 2 redefined without a stop
    }
  }
  EXPECT_EQ(stops, 2);
  EXPECT_GE(slow, 8);  // 20 m of 5 m edges, each way
  EXPECT_GE(closed, 2);
  EXPECT_EQ(route.annotated_edges, slow + closed);
}

void ExpectAnnotationError(const std::string& yaml, const std::vector<std::string>& fragments) {
  const RouteAnnotations annotations = ParseRouteAnnotations(yaml, "bad.yaml", kFrame);
  try {
    GenerateRoute(Drive(kStraight, HillyStreet), RouteGenerationConfig{}, annotations);
    ADD_FAILURE() << "no error for " << yaml;
  } catch (const InputError& e) {
    for (const std::string& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

TEST(RouteGeneration, AnAnnotationThatDoesNotFitTheDriveIsAnInputErrorNamingIt) {
  ExpectAnnotationError("crossings: [{name: far away, from: {x_m: 140, y_m: 50}, to: {x_m: 150, y_m: 0}}]",
                        {"bad.yaml", "crossings[0] 'far away'", "from", "50.0 m from the drive"});
  ExpectAnnotationError("remove_crossings: [{at: {x_m: 150, y_m: 0}, radius_m: 2}]",
                        {"bad.yaml: remove_crossings[0]", "no suggested crossing within radius_m = 2 m"});
  ExpectAnnotationError("stretches: [{name: nowhere, points: [{x_m: 150, y_m: 30}], radius_m: 1, stop: true}]",
                        {"stretches[0] 'nowhere'", "touches no edge"});
  ExpectAnnotationError(R"(
crossings:
  - {name: a, from: {x_m: 140, y_m: 0}, to: {x_m: 150, y_m: 0}}
  - {name: b, from: {x_m: 145, y_m: 0}, to: {x_m: 155, y_m: 0}}
)",
                        {"crossings[1] 'b'", "overlaps the annotated crossing 'a'"});
}

std::filesystem::path TempFile(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("sws_route_generation_test_" + name);
}

TEST(RouteFiles, RouteGeoJsonRoundTripsAndScoresAsItsOwnTruth) {
  const RouteNetwork route = GenerateRoute(Drive(kStraight, HillyStreet), RouteGenerationConfig{});
  const std::filesystem::path file = TempFile("route.geojson");
  std::ofstream(file) << RouteGeoJson(kFrame, route).dump(1);
  const RouteNetworkFile back = ReadRouteGeoJson(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back.kind, "route_network");
  EXPECT_NEAR(back.origin.latitude_deg, 40.607, 1e-12);
  ASSERT_EQ(back.route.nodes.size(), route.nodes.size());
  ASSERT_EQ(back.route.edges.size(), route.edges.size());
  for (size_t i = 0; i < route.nodes.size(); ++i) {
    EXPECT_NEAR((back.route.nodes[i].position_m - route.nodes[i].position_m).norm(), 0.0, 1e-4);
    EXPECT_NEAR(back.route.nodes[i].elevation_m, route.nodes[i].elevation_m, 1e-4);
  }
  for (size_t i = 0; i < route.edges.size(); ++i) {
    const RouteEdge &a = route.edges[i], &b = back.route.edges[i];
    EXPECT_EQ(std::tie(a.from, a.to, a.stop, a.closed, a.street), std::tie(b.from, b.to, b.stop, b.closed, b.street));
    EXPECT_NEAR(a.length_m, b.length_m, 1e-4);
    EXPECT_NEAR(a.weight_s, b.weight_s, 1e-4);
    EXPECT_DOUBLE_EQ(a.speed_limit_mps, b.speed_limit_mps);
  }

  const RouteScore self = ScoreRoute(back.route, back.route);
  EXPECT_TRUE(self.matches_truth) << ToJson(self).dump();
  EXPECT_EQ(self.crossings_found, 2);
  EXPECT_NEAR(self.hausdorff_m, 0.0, 1e-9);
  EXPECT_NEAR(self.stop_wait_s, 20.0, 1e-3);

  // 2 m off to the side: the geometry and both crossings fail the 1 m tolerance.
  RouteNetwork shifted = back.route;
  for (RouteNode& n : shifted.nodes) n.position_m.y() += 2.0;
  const RouteScore off = ScoreRoute(shifted, back.route);
  EXPECT_FALSE(off.matches_truth);
  EXPECT_NEAR(off.hausdorff_m, 2.0, 1e-6);
  EXPECT_EQ(off.crossings_missed, 2);
  // A crossing without its stop: missed, and its two edges differ from the truth's.
  RouteNetwork no_stop = back.route;
  for (RouteEdge& e : no_stop.edges)
    if (e.stop && route.nodes[e.from].position_m.x() < 150) {
      e.stop = false;
      e.speed_limit_mps = 1.2;
      e.weight_s = e.length_m / 1.2;
    }
  const RouteScore missing = ScoreRoute(no_stop, back.route);
  EXPECT_FALSE(missing.matches_truth);
  EXPECT_EQ(missing.crossings_missed, 1);
  EXPECT_EQ(missing.semantic_mismatches, 2);
  EXPECT_TRUE(missing.weights_consistent);
}

TEST(RouteFiles, AnEdgeToAMissingNodeIsAnInputErrorNamingTheFeature) {
  RouteNetwork route;
  route.nodes = {{0, Eigen::Vector2d(0, 0), 0.0}, {1, Eigen::Vector2d(5, 0), 0.0}};
  route.edges = {{0, 1, 5.0, 1.2, false, 5.0 / 1.2, false, ""}};
  io::Json j = RouteGeoJson(kFrame, route);  // features 0, 1: nodes; 2: the edge
  j["features"].push_back(io::GeoJsonLineString(kFrame, {Eigen::Vector2d(5, 0), Eigen::Vector2d(9, 0)},
                                                {{"feature", "edge"}, {"from", 1}, {"to", 7}, {"length_m", 4.0},
                                                 {"speed_limit_mps", 1.2}, {"stop", false}, {"weight_s", 3.3}}));
  const std::filesystem::path file = TempFile("bad_route.geojson");
  std::ofstream(file) << j.dump();
  try {
    ReadRouteGeoJson(file);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("features[3]: edge 1 -> 7"), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
  EXPECT_THROW(ReadRouteGeoJson(TempFile("no_such_route.geojson")), InputError);
}

}  // namespace
}  // namespace sws::mapping
