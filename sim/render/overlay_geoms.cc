#include "sim/render/overlay_geoms.h"

#include "stack/common/error.h"

namespace sws::sim {
namespace {

// Share of a geom's colour emitted regardless of light: keeps overlay colours vivid in shade.
constexpr float kOverlayEmission = 0.4f;

mjvGeom* NewGeom(mjvScene* scene, int type, const mjtNum size[3], const mjtNum pos[3],
                 const Rgba& rgba) {
  SWS_CHECK(scene->ngeom < scene->maxgeom, "overlay geoms exceed mjvScene::maxgeom");
  mjvGeom* geom = scene->geoms + scene->ngeom++;
  *geom = mjvGeom{};
  mjv_initGeom(geom, type, size, pos, /*mat=*/nullptr, rgba.data());
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->segid = -1;
  geom->emission = kOverlayEmission;
  geom->specular = 0.2f;
  geom->shininess = 0.2f;
  geom->reflectance = 0.0f;
  geom->label[0] = '\0';
  return geom;
}

void AppendMarker(const Marker& marker, mjvScene* scene) {
  const mjtNum pos[3] = {marker.position.x(), marker.position.y(), marker.position.z()};
  const double half_height = 0.5 * marker.height_m;
  switch (marker.shape) {
    case Marker::Shape::kSphere: {
      const mjtNum size[3] = {marker.radius_m, 0, 0};
      NewGeom(scene, mjGEOM_SPHERE, size, pos, marker.rgba);
      break;
    }
    case Marker::Shape::kDisc: {
      const mjtNum size[3] = {marker.radius_m, half_height, 0};
      NewGeom(scene, mjGEOM_CYLINDER, size, pos, marker.rgba);
      break;
    }
    case Marker::Shape::kBox: {
      const mjtNum size[3] = {marker.radius_m, marker.radius_m, half_height};
      NewGeom(scene, mjGEOM_BOX, size, pos, marker.rgba);
      break;
    }
  }
}

void AppendPolyline(const Polyline& line, mjvScene* scene) {
  const double radius = 0.5 * line.width_m;
  for (size_t i = 1; i < line.points.size(); ++i) {
    const Eigen::Vector3d& a = line.points[i - 1];
    const Eigen::Vector3d& b = line.points[i];
    const mjtNum pos[3] = {a.x(), a.y(), a.z()};
    if ((b - a).norm() < 1e-9) {  // degenerate segment: a cube, so the geom count still holds
      const mjtNum size[3] = {radius, radius, radius};
      NewGeom(scene, mjGEOM_BOX, size, pos, line.rgba);
      continue;
    }
    // A box of square cross-section, extended by half the width at each end so consecutive
    // segments overlap and corners up to 90 degrees stay filled.
    const Eigen::Vector3d dir = (b - a).normalized();
    const Eigen::Vector3d a_ext = a - radius * dir;
    const Eigen::Vector3d b_ext = b + radius * dir;
    mjvGeom* geom = NewGeom(scene, mjGEOM_BOX, nullptr, pos, line.rgba);
    mjv_makeConnector(geom, mjGEOM_CYLINDER, radius, a_ext.x(), a_ext.y(), a_ext.z(), b_ext.x(),
                      b_ext.y(), b_ext.z());
    geom->type = mjGEOM_BOX;
  }
}

}  // namespace

int OverlayGeomCount(const Overlay& overlay) {
  size_t count = overlay.markers.size();
  for (const Polyline& line : overlay.lines) {
    if (line.points.size() > 1) count += line.points.size() - 1;
  }
  return static_cast<int>(count);
}

void AppendOverlayGeoms(const Overlay& overlay, mjvScene* scene) {
  for (const Marker& marker : overlay.markers) AppendMarker(marker, scene);
  for (const Polyline& line : overlay.lines) AppendPolyline(line, scene);
}

}  // namespace sws::sim
