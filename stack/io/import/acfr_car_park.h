// Importer of the ACFR Car Park set (../shared/datasets/acfr_car_park/SOURCE.md): the Ute's
// 40 Hz dead reckoning, the SICK laser's 361-beam scans with the reflective-tape flags as
// intensities, the RTK-grade 5 Hz GPS and the 15 surveyed poles, on the file's own clock
// (the run starts at 45.0 s).
//
// Log streams: odometry (SpeedSteering, frame base_link), lidar (LaserScan, frame lidar: beam 0
// at -pi/2 = vehicle right, 0.5 deg steps counter-clockwise; no-return codes 81.87-81.91 become
// +inf; intensities = code / 32768, so 0, 0.25, 0.5, 0.75, 1), gps (GpsFix, frame gps, at a
// placeholder origin). Metadata: surveyed_poles, map_origin, vehicle, dataset, dataset_clock.
#pragma once

#include <filesystem>
#include <vector>

#include "stack/common/map_frame.h"
#include "stack/io/import/acfr_text.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/speed_steering.h"

namespace sws::io::import {

// Not the true origin (the set does not give one): a point on the University of Sydney campus.
inline constexpr GeoOrigin kCarParkPlaceholderOrigin{-33.8888, 151.1940, 0.0};
// 1-sigma horizontal error of each GPS fix: the SOURCE's RTK figure (about 1 cm white noise,
// 2-3 cm second differences; the reference EKF uses 5 cm): 2 cm. Vertical not recorded (10 m).
inline constexpr double kCarParkGpsSigmaM = 0.02;
inline constexpr int kCarParkBeams = 361;
// Ranges at or above this are the SICK's "no return" codes (81.87 .. 81.91 m); the largest real
// return in the set is 46.15 m.
inline constexpr double kCarParkNoReturnM = 81.0;

struct SurveyedPole {
  int id = 0;                                          // 1..15, row order of beac_juan3.mat
  Eigen::Vector2d east_north_m = Eigen::Vector2d::Zero();  // local frame of the GPS
};

struct CarParkData {
  std::vector<msgs::SpeedSteering> odometry;
  std::vector<msgs::LaserScan> scans;  // frame "lidar"
  std::vector<LocalFix> gps;
  std::vector<SurveyedPole> poles;
};

// Reads DIR/text/{odometry,laser,intensity,gps,beacons}.txt. Throws InputError for a missing
// folder or file (naming it), a malformed row or a time that goes back (file and line), laser and
// intensity rows whose times disagree, an intensity code other than 0, 8192, 16384, 24576, 32768,
// and a negative range.
CarParkData ReadCarPark(const std::filesystem::path& dir);

// Reads the set and writes it to `out` (atomically: on any error no file is left).
ImportSummary ImportCarPark(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace sws::io::import
