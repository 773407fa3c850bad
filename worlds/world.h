// World: the ground truth of one generated sidewalk world. Everything a sensor can see and every
// figure a test or metric compares against comes from here; the MJCF is only a rendering of it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stack/common/map_frame.h"
#include "worlds/scene_geom.h"
#include "worlds/terrain.h"
#include "worlds/world_spec.h"

namespace sws::worlds {

using AlignedBox2d = Eigen::AlignedBox2d;

// A city block: the raised slab inside its curbs (sidewalks around a lot).
struct Block {
  int column = 0;
  int row = 0;
  AlignedBox2d curb_box;  // outer edge: the curb line
  AlignedBox2d lot_box;   // inner edge: the property line
  bool park = false;
};

// One side of a block: the curb segment with its street, used for pole and building placement.
struct CurbSide {
  int block = 0;                      // index into World::blocks
  int side = 0;                       // 0 south, 1 east, 2 north, 3 west
  Eigen::Vector2d start, end;         // along the curb, the block on the left
  Eigen::Vector2d inward;             // unit normal from the curb into the block
  std::string street;
  bool on_loop = false;               // the loop runs along this side
  double Length() const { return (end - start).norm(); }
  Eigen::Vector2d Direction() const { return (end - start).normalized(); }
};

enum class PoleType { kTree, kParkingMeter, kLampPost, kStreetSign, kFireHydrant };
inline constexpr std::array<PoleType, 5> kPoleTypes = {PoleType::kTree, PoleType::kParkingMeter,
                                                       PoleType::kLampPost, PoleType::kStreetSign,
                                                       PoleType::kFireHydrant};
const char* PoleTypeName(PoleType type);

// A pole landmark. radius_m is the paper's signature: the radius of the pole's main shaft.
struct Pole {
  int id = 0;
  PoleType type = PoleType::kTree;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // map frame (m)
  double base_elevation_m = 0.0;                        // ground surface under it
  double radius_m = 0.0;
  double height_m = 0.0;
  std::string surface;  // surface class (bark, painted_metal, dark_metal, ...), see materials.h
  int curb_side = -1;   // index into World::curb_sides, -1 on a custom path
  bool bagged = false;  // a parking meter covered by a bag
  bool bike_chained = false;
  double crown_radius_m = 0.0;       // trees: horizontal radius of the crown (GPS multipath)
  double crown_half_height_m = 0.0;  // trees: vertical half-axis of the crown
};

enum class DistractorType {
  kFacadeCorner,
  kWindowSupport,
  kDoorSupport,
  kFencePost,
  kStandingPedestrian,
  kWalkingPedestrian,
  kBench,
  kBike,
  kBaggedMeter,
};
inline constexpr std::array<DistractorType, 9> kDistractorTypes = {
    DistractorType::kFacadeCorner,  DistractorType::kWindowSupport,     DistractorType::kDoorSupport,
    DistractorType::kFencePost,     DistractorType::kStandingPedestrian, DistractorType::kWalkingPedestrian,
    DistractorType::kBench,         DistractorType::kBike,              DistractorType::kBaggedMeter};
const char* DistractorTypeName(DistractorType type);

// Something that is not a pole landmark but may look like one to a segmenter.
struct Distractor {
  DistractorType type = DistractorType::kFacadeCorner;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  int pole_id = -1;  // the pole a bike is chained to or a bag covers
  double yaw_rad = 0.0;     // benches and bikes: direction of their long axis
  double length_m = 0.0;    // benches and bikes: footprint along yaw (0: a point)
  double width_m = 0.0;     // ... and across it
};

// Circles covering the ground footprint of what stands on a sidewalk and can be run into: poles,
// benches, bikes (static; pedestrians move and are added at a time by the caller).
struct FootprintCircle {
  Eigen::Vector2d center;
  double radius_m;
  std::string name;
};


struct Building {
  AlignedBox2d footprint;
  double base_z = 0.0;
  double top_z = 0.0;
  int front_side = 0;  // the curb side index it faces
  bool glass_front = false;
};

// A person on a sidewalk. A walking one moves along a closed path at constant speed; position at
// time t is a pure function of t (seeded at generation).
struct Pedestrian {
  int id = 0;
  bool walking = false;
  std::vector<Eigen::Vector2d> path;  // closed polyline (walking) or one point (standing)
  double path_length_m = 0.0;
  double start_s_m = 0.0;
  double speed_mps = 0.0;
  double radius_m = 0.22;
  double height_m = 1.7;
  Eigen::Vector2d PositionAt(double t_s) const;
  double HeadingAt(double t_s) const;
};

// A street crossing on the loop or the route network: a crosswalk from curb to curb.
struct Crossing {
  Eigen::Vector2d from_curb, to_curb;
  std::string street;
};

// A curb cut ramp in the street at the foot of a crosswalk.
struct Ramp {
  Eigen::Vector2d curb_center;  // on the curb line
  Eigen::Vector2d outward;      // unit, from the curb into the street
  double half_width_m = 1.2;
  double length_m = 1.8;
};

struct RouteNode {
  int id = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double elevation_m = 0.0;
};

struct RouteEdge {
  int from = 0;
  int to = 0;
  double length_m = 0.0;
  double speed_limit_mps = 0.0;
  bool stop = false;  // the user must decide when to go (street crossings)
  double weight_s = 0.0;  // expected travel time, the global planner's cost
  bool closed = false;
  std::string street;
};

struct Destination {
  int number = 0;  // 1-based, as in the paper's list
  std::string name;
  int node = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

struct RouteNetwork {
  std::vector<RouteNode> nodes;
  std::vector<RouteEdge> edges;
  std::vector<Destination> destinations;
};

// A MuJoCo body that moves (pedestrians): a mocap body with its geoms in body coordinates.
struct SceneBody {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  std::vector<SceneGeom> geoms;
};

struct World {
  WorldSpec spec;
  uint64_t seed = 0;
  MapFrame frame{GeoOrigin{}};
  Terrain terrain;
  AlignedBox2d bounds;  // the whole ground
  std::vector<Block> blocks;
  std::vector<CurbSide> curb_sides;
  std::vector<Eigen::Vector2d> loop;  // closed polyline, counter-clockwise, first point not repeated
  double loop_length_m = 0.0;
  std::vector<Crossing> crossings;  // on the loop
  std::vector<Ramp> ramps;
  std::vector<Pole> poles;
  std::vector<Building> buildings;
  std::vector<Distractor> distractors;
  std::vector<Pedestrian> pedestrians;
  RouteNetwork route;
  std::vector<SceneGeom> geoms;   // static scenery
  std::vector<SceneBody> bodies;  // moving scenery

  // Elevation of the surface a wheel stands on: terrain, plus the curb height on blocks, plus
  // ramps (m).
  double SurfaceElevation(const Eigen::Vector2d& xy) const;
  // Index of the block whose curb box contains xy, if any.
  std::optional<int> BlockAt(const Eigen::Vector2d& xy) const;
  // Point on the loop at arc length s (wrapped), and the loop's unit tangent there.
  Eigen::Vector2d LoopPoint(double s_m) const;
  Eigen::Vector2d LoopTangent(double s_m) const;
  // Arc length of the loop point nearest xy, and the distance to it (m).
  std::pair<double, double> NearestOnLoop(const Eigen::Vector2d& xy) const;
  // Largest terrain grade (rise over run) anywhere in the world.
  double MaxGrade() const;
};

std::vector<FootprintCircle> SidewalkObstacles(const World& world);

}  // namespace sws::worlds
