// A free camera given in world units (metres, degrees), as MuJoCo's mjCAMERA_FREE sees it:
// the camera sits `distance_m` from `lookat`, looking along
//   forward = (cos(el) cos(az), cos(el) sin(az), sin(el)),
// so elevation -90 looks straight down; with azimuth 90 a top-down image then has world +x to
// the right and world +y up (north up in the ENU map frame).
#pragma once

#include <Eigen/Core>
#include <optional>

namespace sws::sim {

struct CameraView {
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();  // world point at the image centre [m]
  double distance_m = 10.0;                          // camera to lookat [m], > 0
  double azimuth_deg = 90.0;
  double elevation_deg = -45.0;  // -90: straight down
  double fovy_deg = 45.0;        // vertical field of view, in (0, 180)
  // Clip distances along the view axis [m], 0 < znear_m < zfar_m. Used as given (not scaled
  // by the model extent as MuJoCo's vis.map.znear / zfar are); depth precision follows
  // zfar_m / znear_m, so keep that ratio modest (below about 1e4).
  double znear_m = 0.05;
  double zfar_m = 500.0;
};

// Throws sws::InputError naming the field when a value is out of range (see CameraView).
void ValidateCameraView(const CameraView& view);

// A near-orthographic top-down view (elevation -90, azimuth 90: +x right, +y up) centred on
// `center`, whose image spans `view_height_m` vertically at the height of `center`: the camera
// sits far away with a small `fovy_deg`. Clip planes keep everything within `depth_range_m`
// above or below `center` (so ground and poles alike), with good depth precision.
CameraView TopDownView(const Eigen::Vector3d& center, double view_height_m,
                       double depth_range_m = 50.0, double fovy_deg = 5.0);

// Where `point_world` lands in a width x height image rendered with `view`, in pixels: x from
// the left edge, y down from the top edge, pixel (col, row) covering [col, col+1) x [row, row+1).
// Matches MuJoCo's mono projection (frustum sized from fovy, aspect from the image). Empty
// when the point is at or behind the camera plane. Points outside the image are returned too.
std::optional<Eigen::Vector2d> ProjectToPixel(const CameraView& view, int width, int height,
                                              const Eigen::Vector3d& point_world);

// The camera frame of `view`: its position and unit forward, up and right axes (world frame).
struct CameraFrame {
  Eigen::Vector3d position;
  Eigen::Vector3d forward;
  Eigen::Vector3d up;
  Eigen::Vector3d right;
};
CameraFrame CameraFrameOf(const CameraView& view);

}  // namespace sws::sim
