// Sweep aggregation for the chair's nodding lidar (paper section 5.1.2): the 2D scans taken while
// the servo moves from one set point to the other (a sweep up or down, about 7.5 scans) are
// registered into a common odometric frame, beam by beam, to undo the chair's motion, and
// reported as one 3D cloud per sweep in the base frame at the sweep's end.
//
// Each beam's tilt is the servo angle interpolated at the beam's time (positive tilts the scan
// plane up: a rotation of the lidar about its y axis by -angle, as the sim mounts it), and its
// pose the odometry interpolated between the scan's first and last beam. A sweep ends where the
// servo's direction reverses (by more than reversal_rad from its extreme).
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/point_cloud.h"
#include "stack/msgs/servo_angle.h"

namespace sws::perception {

struct SweepAggregationConfig {
  double max_range_m = 30.0;     // returns beyond are dropped
  double reversal_rad = 0.005;   // the servo moved back this far from its extreme: a new sweep
  int min_scans = 2;             // fewer scans (a sweep cut short) are not reported
};

class SweepAggregator {
 public:
  // base_from_lidar: the lidar's mount at servo angle 0. odometry(t): odom_from_base at time t.
  SweepAggregator(const Rigid3d& base_from_lidar, std::function<Rigid3d(Time)> odometry,
                  const SweepAggregationConfig& config = {});

  // Servo readings and scans, each in time order. A scan is used once the servo readings reach
  // past its last beam; AddScan returns the sweeps it completed (oldest first).
  void AddServo(const msgs::ServoAngle& angle);
  std::vector<msgs::PointCloud> AddScan(const msgs::LaserScan& scan);

 private:
  std::optional<double> TiltAt(Time t) const;
  std::vector<msgs::PointCloud> Drain();
  msgs::PointCloud Finish();

  Rigid3d base_from_lidar_;
  std::function<Rigid3d(Time)> odometry_;
  SweepAggregationConfig config_;
  std::deque<msgs::ServoAngle> servo_;
  std::deque<msgs::LaserScan> waiting_;        // scans the servo readings do not cover yet
  std::vector<Eigen::Vector3d> points_odom_;   // the current sweep, odometric frame
  int scans_ = 0;
  Time last_beam_;
  int direction_ = 0;                          // +1 up, -1 down, 0 unknown
  double extreme_ = 0.0;                       // the tilt farthest along the current direction
};

}  // namespace sws::perception
