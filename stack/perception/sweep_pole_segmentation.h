// Pole segmentation on the chair's nodding-lidar sweeps (paper section 5.3): the same procedure as
// the trike's (section 4.2.2) with the sweep as input. No ground removal (the lowest beam meets
// the ground about 9-10 m out and segmentation stops at 8 m), Euclidean clustering at 45 cm (the
// nod's vertical resolution is coarser than the side scans'), the same pole gates and signature,
// and the pole's axis from the half-seen centroid. Each pole is an observation
// z = [range, bearing, signature] from the base frame's origin.
#pragma once

#include <vector>

#include "stack/common/config.h"
#include "stack/perception/euclidean_clustering.h"
#include "stack/perception/pole_gates.h"

namespace sws::perception {

// The paper's gates, with two changes for the sweep's view. It spans +-5 deg of tilt, so a pole
// at range r shows 0.17 r of its height: the height gate is what a pole shows at 2 m, and fewer
// points make a cluster. The person test compares bands measured from the ground, which a sweep
// (0.5-1.3 m up at 5 m) does not see: off.
inline PoleGateConfig SweepPoleGates() {
  PoleGateConfig g;
  g.min_points = 8;
  g.min_height_m = 0.3;
  g.reject_person_shaped = false;
  return g;
}

struct SweepPoleSegmentationConfig {
  double max_range_m = 8.0;      // horizontal, from the lidar (paper)
  double min_height_m = 0.05;    // points nearer the ground than this (base frame z) are dropped
  ClusteringConfig clustering = {0.45, 8, 1'000'000};  // 45 cm (paper)
  PoleGateConfig gates = SweepPoleGates();

  template <class A>
  void Visit(A& a) {
    a("max_range_m", max_range_m, {0.1, 100.0});
    a("min_height_m", min_height_m, {-10.0, 10.0});
    a("clustering", clustering);
    a("gates", gates);
  }
};

struct SweepPole {
  Eigen::Vector3d z = Eigen::Vector3d::Zero();  // range_m, bearing_rad (base frame, x forward), signature_m
  ClusterShape shape;
};

struct SweepSegmentationStats {
  int points = 0, clusters = 0, poles = 0;
};

// sweep: points in the base frame; lidar_xy: the lidar's place in it (the viewpoint).
std::vector<SweepPole> SegmentSweepPoles(const Points3& sweep, const Eigen::Vector2d& lidar_xy,
                                         const SweepPoleSegmentationConfig& config, SweepSegmentationStats* stats = nullptr);

}  // namespace sws::perception
