// A pole landmark of the map (paper Eq. 9-14): 2D position in the map frame with its covariance,
// and the signature s (the pole's radius) that helps data association.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sws::mapping {

struct Landmark {
  int id = 0;
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();           // map frame
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();    // of position_m
  double signature_m = 0.0;                                       // radius estimate
  double signature_sigma_m = 0.05;
  int observations = 0;  // detections that went into it
  double height_m = 0.0; // cluster height above the ground (v1 only; 0 when unknown)
};

using LandmarkMap = std::vector<Landmark>;

// A landmark with a position known from elsewhere (the paper's satellite-tagged poles, Sect. 4.3).
struct Anchor {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // map frame
  double sigma_m = 0.3;                                  // of each coordinate
  int landmark_id = -1;  // the M_v1 landmark it tags; -1: the nearest one within match radius
  std::string name;
};

}  // namespace sws::mapping
