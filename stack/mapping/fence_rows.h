// Fence posts are poles to a lidar but not landmarks to keep (the paper's second-block false
// positives): thin posts standing in a row a few metres apart along a property line; so are the
// mullions of a glass front. Street signs
// and meters stand alone or in pairs, and trees and meters are thicker. A landmark no thicker than
// max_signature_m with two such neighbours within max_spacing_m on either side of it, nearly in
// line (the angle at it at least min_row_angle_rad), is in a row, and so are those neighbours.
// One post in a row can measure thicker: a landmark up to max_member_signature_m between two thin
// ones in line, evenly spaced (within max_spacing_change_m), counts as thin.
#pragma once

#include "stack/mapping/landmark.h"

namespace sws::mapping {

struct FenceRowConfig {
  bool enabled = true;
  // Chain-link posts: 2.5-3.5 cm radius; a glass front's mullions (8 x 12 cm, a row 1.6 m apart
  // where the wall behind is not seen) up to 0.07 (tuning worlds 1-10: 3 false positives in a row
  // at 0.07, none at 0.05; the first street pole in a row appears at 0.11).
  double max_signature_m = 0.07;
  double max_spacing_m = 4.0;
  double min_row_angle_rad = 2.8;   // 160 deg
  // A post mapped thicker (tuning world 20: 0.113 m in a row of 0.03 m posts 3 m apart). Half the
  // meters and most lamp posts measure below it, but they do not stand between two thin posts.
  double max_member_signature_m = 0.115;
  double max_spacing_change_m = 0.5;  // fences are evenly spaced

  template <class A>
  void Visit(A& a) {
    a("enabled", enabled);
    a("max_signature_m", max_signature_m, {0.0, 1.0});
    a("max_spacing_m", max_spacing_m, {0.0, 100.0});
    a("min_row_angle_rad", min_row_angle_rad, {0.0, 3.1416});
    a("max_member_signature_m", max_member_signature_m, {0.0, 1.0});
    a("max_spacing_change_m", max_spacing_change_m, {0.0, 100.0});
  }
};

// The map without the landmarks that form fence rows; *removed counts them.
LandmarkMap RemoveFenceRows(const LandmarkMap& map, const FenceRowConfig& config, int* removed);

}  // namespace sws::mapping
