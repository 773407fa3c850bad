#include "stack/io/import/acfr_car_park.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/io/swslog_writer.h"

namespace sws::io::import {
namespace fs = std::filesystem;

namespace {

constexpr const char* kDataset = "ACFR Car Park";
const char* const kOdometry = "text/odometry.txt";
const char* const kLaser = "text/laser.txt";
const char* const kIntensity = "text/intensity.txt";
const char* const kGps = "text/gps.txt";
const char* const kBeacons = "text/beacons.txt";
constexpr double kIntensityFullScale = 32768.0;  // the largest reflectivity code

msgs::LaserScan EmptyScan(Time stamp) {
  msgs::LaserScan s;
  s.stamp = stamp;
  s.frame_id = "lidar";
  s.angle_min_rad = -std::numbers::pi / 2;  // beam 0 points to the vehicle's right
  s.angle_increment_rad = DegreesToRadians(0.5);
  s.time_increment = Duration();  // not recorded; the scan's time stands for every beam
  s.range_min_m = 0.0;
  s.range_max_m = kCarParkNoReturnM;
  s.ranges_m.reserve(kCarParkBeams);
  s.intensities.reserve(kCarParkBeams);
  return s;
}

}  // namespace

CarParkData ReadCarPark(const fs::path& dir) {
  CheckDatasetFiles(dir, {kOdometry, kLaser, kIntensity, kGps, kBeacons}, kDataset);
  CarParkData data;

  const fs::path odometry_file = dir / kOdometry;
  const std::vector<TextRow> odometry = ReadTextTable(odometry_file, 3);  // t_s velocity_mps steering_rad
  CheckTimesIncrease(odometry_file, odometry, false);
  data.odometry.reserve(odometry.size());
  for (const TextRow& r : odometry) data.odometry.push_back({DatasetTime(r.values[0]), r.values[1], r.values[2]});

  const fs::path laser_file = dir / kLaser, intensity_file = dir / kIntensity;
  const std::vector<TextRow> laser = ReadTextTable(laser_file, 1 + kCarParkBeams);  // t_s r_0 .. r_360
  const std::vector<TextRow> intensity = ReadTextTable(intensity_file, 1 + kCarParkBeams);
  CheckTimesIncrease(laser_file, laser, false);
  if (laser.size() != intensity.size()) {
    throw InputError(fmt::format("{}: {} scans, but {} has {}", laser_file.string(), laser.size(),
                                 intensity_file.string(), intensity.size()));
  }
  data.scans.reserve(laser.size());
  for (size_t i = 0; i < laser.size(); ++i) {
    const TextRow& r = laser[i];
    const TextRow& q = intensity[i];
    if (r.values[0] != q.values[0]) {
      throw InputError(fmt::format("{}:{}: scan time {} s differs from {}:{} ({} s)", intensity_file.string(), q.line,
                                   q.values[0], laser_file.string(), r.line, r.values[0]));
    }
    msgs::LaserScan scan = EmptyScan(DatasetTime(r.values[0]));
    for (int k = 0; k < kCarParkBeams; ++k) {
      const double range = r.values[1 + k];
      if (range < 0.0) {
        throw InputError(fmt::format("{}:{}: beam {}: negative range {}", laser_file.string(), r.line, k, range));
      }
      const double code = q.values[1 + k];
      if (code < 0 || code > kIntensityFullScale || std::fmod(code, 8192.0) != 0.0) {
        throw InputError(fmt::format("{}:{}: beam {}: intensity code {} is not 0, 8192, 16384, 24576 or 32768",
                                     intensity_file.string(), q.line, k, code));
      }
      scan.ranges_m.push_back(range >= kCarParkNoReturnM ? msgs::LaserScan::kNoReturn : static_cast<float>(range));
      scan.intensities.push_back(static_cast<float>(code / kIntensityFullScale));
    }
    data.scans.push_back(std::move(scan));
  }

  const fs::path gps_file = dir / kGps;
  const std::vector<TextRow> gps = ReadTextTable(gps_file, 3);  // t_s east_m north_m
  CheckTimesIncrease(gps_file, gps, false);
  data.gps.reserve(gps.size());
  for (const TextRow& r : gps) data.gps.push_back({DatasetTime(r.values[0]), {r.values[1], r.values[2]}, r.line});

  const fs::path beacons_file = dir / kBeacons;
  for (const TextRow& r : ReadTextTable(beacons_file, 3)) {  // id east_m north_m
    const double id = r.values[0];
    if (id != std::floor(id) || id < 1 || id > 1000) {
      throw InputError(fmt::format("{}:{}: pole id {} is not a positive integer", beacons_file.string(), r.line, id));
    }
    for (const SurveyedPole& p : data.poles) {
      if (p.id == static_cast<int>(id)) {
        throw InputError(fmt::format("{}:{}: pole id {} appears twice", beacons_file.string(), r.line, p.id));
      }
    }
    data.poles.push_back({static_cast<int>(id), {r.values[1], r.values[2]}});
  }
  return data;
}

ImportSummary ImportCarPark(const fs::path& dir, const fs::path& out) {
  const CarParkData data = ReadCarPark(dir);  // all input checked before any output
  const MapFrame frame(kCarParkPlaceholderOrigin);
  LogMetadata meta;
  meta.world = "acfr_car_park";
  meta.robot = "acfr_ute";
  meta.clock = "sim";
  meta.created_by = "sws import car-park";
  meta.extra["dataset"] =
      "ACFR Car Park (E. Nebot, J. Nieto, ACFR, 2002): dead reckoning, SICK laser with tape flags, RTK-grade GPS, "
      "15 surveyed poles";
  meta.extra["dataset_clock"] = "the recording's own clock in seconds (the run starts at 45.0 s)";
  meta.extra["map_origin"] = OriginJson(kCarParkPlaceholderOrigin).dump();
  meta.extra["map_origin_note"] = "placeholder: the local east/north frame's true origin is not recorded";
  nlohmann::ordered_json vehicle = UteGeometry{}.Json();
  // SOURCE.md: an offset search puts the GPS antenna at the laser, (3.75, 0.50) m from the axle centre.
  vehicle["gps_antenna_a_m"] = 3.75;
  vehicle["gps_antenna_b_m"] = 0.50;
  meta.extra["vehicle"] = vehicle.dump();
  nlohmann::ordered_json poles = nlohmann::ordered_json::array();
  for (const SurveyedPole& p : data.poles) {
    poles.push_back({{"id", p.id}, {"x_m", p.east_north_m.x()}, {"y_m", p.east_north_m.y()}});
  }
  meta.extra["surveyed_poles"] = poles.dump();
  meta.sensor_configs["lidar"] = {{"model", "SICK LMS (180 deg, 0.5 deg steps)"},
                                  {"beams", kCarParkBeams},
                                  {"angle_min_rad", -std::numbers::pi / 2},
                                  {"angle_increment_rad", DegreesToRadians(0.5)},
                                  {"no_return", "codes >= 81 m (81.87 .. 81.91) -> +inf"},
                                  {"intensities", "reflectivity code / 32768: 0 none, 0.25 .. 1 reflective tape"}};
  meta.sensor_configs["gps"] = {{"sigma_horizontal_m", kCarParkGpsSigmaM}, {"grade", "RTK"}};

  LogWriter log(out, meta);
  log.AddStream("odometry", MessageType::kSpeedSteering, "base_link");
  log.AddStream("lidar", MessageType::kLaserScan, "lidar");
  log.AddStream("gps", MessageType::kGpsFix, "gps");
  for (const msgs::SpeedSteering& m : data.odometry) log.Write("odometry", m);
  for (const msgs::LaserScan& m : data.scans) log.Write("lidar", m);
  for (const LocalFix& f : data.gps) log.Write("gps", ToGpsFix(f, frame, kCarParkGpsSigmaM));
  log.Finish();

  ImportSummary s;
  s.out = out;
  s.Add("odometry", data.odometry);
  s.Add("lidar", data.scans);
  s.Add("gps", data.gps);
  return s;
}

}  // namespace sws::io::import
