// The route annotations file (`sws map build --annotations`, docs/map-files.md): what the paper's
// operator adds by hand to the generated route network (section 4.4): street crossings the
// elevation profile did not show, suggested crossings that are not crossings, and speed limits,
// stop conditions and closures on stretches of the route. Positions are map-frame metres (x_m,
// y_m) or WGS84 degrees (latitude_deg, longitude_deg).
//
//   crossings:            # add a crossing, or redefine the suggested one it overlaps
//     - name: Vine Street south
//       from: {x_m: -58.0, y_m: -87.5}   # curb to curb; each end snaps to the nearest point
//       to: {x_m: -46.0, y_m: -87.5}     # of the drive
//       stop: true                       # optional, default true
//       speed_limit_mps: 1.0             # optional, default route.crossing_speed_mps
//       street: Vine Street              # optional, the edges' street name
//   remove_crossings:     # drop the suggested crossing nearest `at`, within radius_m
//     - {name: driveway dip, at: {x_m: 12.0, y_m: -87.5}, radius_m: 5.0}
//   stretches:            # every edge whose midpoint is within radius_m of the polyline
//     - name: school zone
//       points: [{x_m: 10.0, y_m: -87.5}, {x_m: 40.0, y_m: -87.5}]   # one point: a disc
//       radius_m: 2.0
//       speed_limit_mps: 0.6             # optional
//       stop: true                       # optional: true puts a stop condition on them
//       closed: true                     # optional: true closes them to planning
//       street: Packard Avenue           # optional
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "stack/common/map_frame.h"

namespace sws::mapping {

inline constexpr double kUnsetSpeed = std::numeric_limits<double>::quiet_NaN();

// A crossing from curb to curb: one stop edge each way (as the world's route network has it).
struct CrossingAnnotation {
  std::string name;
  std::string where;  // "FILE: crossings[i] 'name'", for messages
  Eigen::Vector2d from_m = Eigen::Vector2d::Zero(), to_m = Eigen::Vector2d::Zero();  // map frame
  bool stop = true;
  double speed_limit_mps = kUnsetSpeed;  // NaN: RouteGenerationConfig::crossing_speed_mps
  std::string street;
};

// Removes the suggested crossing nearest at_m, which must lie within radius_m of it.
struct CrossingRemoval {
  std::string name;
  std::string where;
  Eigen::Vector2d at_m = Eigen::Vector2d::Zero();
  double radius_m = 5.0;
};

// Sets semantics on every edge whose midpoint lies within radius_m of the polyline points_m.
struct StretchAnnotation {
  std::string name;
  std::string where;
  std::vector<Eigen::Vector2d> points_m;  // one point or more
  double radius_m = 2.0;
  double speed_limit_mps = kUnsetSpeed;   // NaN: keep the generated one
  bool stop = false;                      // true: add a stop condition; false: leave as generated
  bool closed = false;                    // true: closed to planning
  std::string street;                     // "": leave as generated
};

struct RouteAnnotations {
  std::string source;  // the file, for messages
  std::vector<CrossingAnnotation> crossings;
  std::vector<CrossingRemoval> removals;
  std::vector<StretchAnnotation> stretches;

  bool empty() const { return crossings.empty() && removals.empty() && stretches.empty(); }
};

// Throws InputError naming the file and the entry for a missing or unreadable file, bad YAML,
// an unknown key, a wrong type, a speed or radius out of range (speeds 0.05-5 m/s), a position
// without exactly one of (x_m, y_m) and (latitude_deg, longitude_deg), a stretch without points
// or that sets nothing. Whether an entry applies to the drive is checked by GenerateRoute.
RouteAnnotations LoadRouteAnnotations(const std::filesystem::path& file, const MapFrame& frame);
// The same from YAML text; `source` names it in messages.
RouteAnnotations ParseRouteAnnotations(std::string_view yaml, const std::string& source, const MapFrame& frame);

}  // namespace sws::mapping
