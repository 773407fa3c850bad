// Geometry the world hands to MuJoCo: plain records the MJCF writer turns into <geom> elements.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace sws::worlds {

// MuJoCo geom groups, so sensors and renders can filter what they see.
enum GeomGroup : int {
  kGroupGround = 0,       // streets, sidewalks, ramps: what wheels stand on
  kGroupLandmark = 1,     // the poles of the landmark map
  kGroupStructure = 2,    // buildings, mullions, fences, benches, bikes, bags
  kGroupPedestrian = 3,   // people, standing or walking
  kGroupVegetation = 4,   // tree canopies (matter for GPS multipath, not for pole segmentation)
  kGroupMarking = 5,      // paint and tree pits: visual only, no collision
};

enum class GeomShape { kBox, kCylinder, kCapsule, kSphere, kEllipsoid };

// One MuJoCo geom. `size` follows MuJoCo: box half-sizes (3), cylinder/capsule (radius, half
// length), sphere (radius), ellipsoid (3 radii). Position and orientation in the map frame (m).
struct SceneGeom {
  std::string name;
  GeomShape shape = GeomShape::kBox;
  GeomGroup group = kGroupStructure;
  std::string material;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  bool collides = false;  // in MuJoCo contact detection (only the ground needs to be)
};

// A box whose top face is the planar quadrilateral spanned from `top_center` by the half
// extents `u` and `v` (orthogonal, in the top plane); the box extends `thickness_m` below it.
SceneGeom BoxUnderTopFace(std::string name, const Eigen::Vector3d& top_center, const Eigen::Vector3d& u,
                          const Eigen::Vector3d& v, double thickness_m, GeomGroup group, std::string material);

// An upright cylinder standing on `base` (m), of radius and full height.
SceneGeom UprightCylinder(std::string name, const Eigen::Vector3d& base, double radius_m, double height_m,
                          GeomGroup group, std::string material);

// An axis-aligned box from its centre and half sizes, rotated by yaw about z.
SceneGeom UprightBox(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& half_size,
                     double yaw_rad, GeomGroup group, std::string material);

}  // namespace sws::worlds
