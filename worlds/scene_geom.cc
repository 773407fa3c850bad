#include "worlds/scene_geom.h"

#include <cmath>

namespace sws::worlds {

SceneGeom BoxUnderTopFace(std::string name, const Eigen::Vector3d& top_center, const Eigen::Vector3d& u,
                          const Eigen::Vector3d& v, double thickness_m, GeomGroup group, std::string material) {
  const Eigen::Vector3d ex = u.normalized();
  const Eigen::Vector3d ey = v.normalized();
  Eigen::Vector3d ez = ex.cross(ey);
  if (ez.z() < 0) ez = -ez;
  const Eigen::Vector3d ey_right = ez.cross(ex);  // right-handed with ex, ez
  Eigen::Matrix3d r;
  r << ex, ey_right, ez;
  SceneGeom g;
  g.name = std::move(name);
  g.shape = GeomShape::kBox;
  g.group = group;
  g.material = std::move(material);
  g.orientation = Eigen::Quaterniond(r).normalized();
  // A skewed quad (both grades non-zero) becomes the rectangle nearest it: v's part along ex drops.
  g.size = {u.norm(), std::abs(v.dot(ey_right)), thickness_m / 2};
  g.position = top_center - ez * (thickness_m / 2);
  return g;
}

SceneGeom UprightCylinder(std::string name, const Eigen::Vector3d& base, double radius_m, double height_m,
                          GeomGroup group, std::string material) {
  SceneGeom g;
  g.name = std::move(name);
  g.shape = GeomShape::kCylinder;
  g.group = group;
  g.material = std::move(material);
  g.position = base + Eigen::Vector3d(0, 0, height_m / 2);
  g.size = {radius_m, height_m / 2, 0};
  return g;
}

SceneGeom UprightBox(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& half_size,
                     double yaw_rad, GeomGroup group, std::string material) {
  SceneGeom g;
  g.name = std::move(name);
  g.shape = GeomShape::kBox;
  g.group = group;
  g.material = std::move(material);
  g.position = center;
  g.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
  g.size = half_size;
  return g;
}

}  // namespace sws::worlds
