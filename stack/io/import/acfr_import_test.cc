#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "stack/common/error.h"
#include "stack/common/map_frame.h"
#include "stack/io/import/acfr_car_park.h"
#include "stack/io/import/acfr_victoria_park.h"
#include "stack/io/swslog_reader.h"

namespace sws::io::import {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sws_import_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void WriteFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

template <class F>
void ExpectInputError(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

// A tiny Victoria Park folder: 4 odometry rows, 3 GPS fixes, two scans with 3 trees.
fs::path VictoriaParkFixture(const std::string& name) {
  const fs::path d = TempDir(name);
  WriteFile(d / "text/odometry.txt",
            "# t_s speed_mps steering_rad\n0.973 0 -0.0035\n0.998 0.5 0.01\n1.023 1.0 0.02\n\n1.048 1.5 -0.1\n");
  WriteFile(d / "text/gps.txt", "# t_s x y\n0.000 -67.6 -41.7\n1.001 -67.7 -41.6\n2.002 -80.0 10.0\n");
  WriteFile(d / "tree_detections/measurements.dat",
            "     0.852   20.46202    0.88575    0.35404\n"
            "     0.852   29.59859    1.57079632679    0.25717\n"
            "     1.066   28.68462    3.0    0.24923\n");
  return d;
}

TEST(VictoriaParkImport, ReadsAndConvertsBearingsAndDiameters) {
  const VictoriaParkData data = ReadVictoriaPark(VictoriaParkFixture("vp_read"));
  ASSERT_EQ(data.odometry.size(), 4u);
  EXPECT_EQ(data.odometry[2].stamp, Time::FromSeconds(1.023));
  EXPECT_EQ(data.odometry[3].speed_mps, 1.5);
  EXPECT_EQ(data.odometry[3].steering_rad, -0.1);
  ASSERT_EQ(data.gps.size(), 3u);
  EXPECT_EQ(data.gps[2].east_north_m, Eigen::Vector2d(-80.0, 10.0));
  ASSERT_EQ(data.trees.size(), 2u);  // rows sharing a time are one scan
  ASSERT_EQ(data.trees[0].detections.size(), 2u);
  EXPECT_EQ(data.trees[0].frame_id, "lidar");
  EXPECT_NEAR(data.trees[0].detections[0].bearing_rad, 0.88575 - std::numbers::pi / 2, 1e-15);  // right: negative
  EXPECT_NEAR(data.trees[0].detections[1].bearing_rad, 0.0, 1e-10);                              // straight ahead
  EXPECT_GT(data.trees[1].detections[0].bearing_rad, 1.4);                                       // left: positive
  EXPECT_EQ(data.trees[0].detections[0].range_m, 20.46202);
  EXPECT_EQ(data.trees[0].detections[0].radius_m, 0.35404 / 2);
}

TEST(VictoriaParkImport, WritesALog) {
  const fs::path dir = VictoriaParkFixture("vp_log");
  const fs::path out = dir / "vp.swslog";
  const ImportSummary s = ImportVictoriaPark(dir, out);
  EXPECT_EQ(s.stream_counts.at("odometry"), 4);
  EXPECT_EQ(s.stream_counts.at("gps"), 3);
  EXPECT_EQ(s.stream_counts.at("trees"), 2);
  EXPECT_NEAR(s.start_s, 0.0, 1e-12);
  EXPECT_NEAR(s.end_s, 2.002, 1e-12);
  EXPECT_EQ(s.Json()["streams"]["trees"], 2);

  const LogReader log(out);
  EXPECT_EQ(log.Metadata("world"), "victoria_park");
  EXPECT_EQ(log.Metadata("created_by"), "sws import victoria-park");
  const auto origin = nlohmann::json::parse(*log.Metadata("map_origin"));
  const auto vehicle = nlohmann::json::parse(*log.Metadata("vehicle"));
  EXPECT_EQ(vehicle["wheelbase_m"], 2.83);
  EXPECT_EQ(vehicle["laser_a_m"], 3.78);
  EXPECT_EQ(vehicle["laser_b_m"], 0.50);
  EXPECT_FALSE(log.Metadata("surveyed_poles"));
  EXPECT_EQ(log.Stream("trees").type, MessageType::kPoleDetections);
  EXPECT_EQ(log.Read<msgs::PoleDetections>("trees")[0].detections[1].range_m, 29.59859);
  EXPECT_EQ(log.Read<msgs::SpeedSteering>("odometry")[1].speed_mps, 0.5);
  // The GPS goes back to the local frame through the recorded origin, outliers and all.
  const MapFrame frame(GeoOrigin{origin["latitude_deg"], origin["longitude_deg"], origin["altitude_m"]});
  const auto gps = log.Read<msgs::GpsFix>("gps");
  ASSERT_EQ(gps.size(), 3u);
  for (const msgs::GpsFix& g : gps) EXPECT_TRUE(g.valid);
  EXPECT_LT((frame.ToMap({gps[2].latitude_deg, gps[2].longitude_deg}) - Eigen::Vector2d(-80.0, 10.0)).norm(), 1e-6);
  EXPECT_EQ(gps[0].covariance_enu_m2(0, 0), kVictoriaParkGpsSigmaM * kVictoriaParkGpsSigmaM);
}

TEST(VictoriaParkImport, BadInputNamesFileAndLineAndLeavesNoLog) {
  ExpectInputError([] { ReadVictoriaPark("/nonexistent/victoria_park"); }, {"/nonexistent/victoria_park", "no such folder"});
  {
    const fs::path d = VictoriaParkFixture("vp_missing");
    fs::remove(d / "tree_detections/measurements.dat");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"missing tree_detections/measurements.dat"});
    EXPECT_FALSE(fs::exists(d / "x.swslog"));
  }
  {
    const fs::path d = VictoriaParkFixture("vp_malformed");
    WriteFile(d / "text/odometry.txt", "# header\n0.9 0 0\n1.0 abc 0\n");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"odometry.txt:3:", "'abc' is not a number"});
    WriteFile(d / "text/odometry.txt", "# header\n0.9 0 0\n1.0 0\n");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"odometry.txt:3:", "2 columns, expected 3"});
    EXPECT_FALSE(fs::exists(d / "x.swslog"));
    EXPECT_FALSE(fs::exists(d / "x.swslog.partial"));
  }
  {
    const fs::path d = VictoriaParkFixture("vp_time");
    WriteFile(d / "text/gps.txt", "0.0 1 1\n2.0 1 1\n1.5 1 1\n");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"gps.txt:3:", "earlier than"});
    WriteFile(d / "text/gps.txt", "0.0 1 1\n");
    WriteFile(d / "tree_detections/measurements.dat", "1.0 10 0.5 0.3\n0.9 10 0.5 0.3\n");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"measurements.dat:2:", "earlier than"});
    WriteFile(d / "tree_detections/measurements.dat", "1.0 10 3.5 0.3\n");
    ExpectInputError([&] { ImportVictoriaPark(d, d / "x.swslog"); }, {"measurements.dat:1:", "outside [0, pi]"});
    EXPECT_FALSE(fs::exists(d / "x.swslog"));
  }
}

// A tiny Car Park folder: scans of 361 beams with a few returns, no-returns and tape flags.
std::string ScanRow(double t, const std::vector<std::pair<int, std::string>>& set, const std::string& fill) {
  std::vector<std::string> v(kCarParkBeams, fill);
  for (const auto& [k, value] : set) v[static_cast<size_t>(k)] = value;
  std::ostringstream s;
  s << t;
  for (const std::string& x : v) s << ' ' << x;
  return s.str() + "\n";
}

fs::path CarParkFixture(const std::string& name) {
  const fs::path d = TempDir(name);
  WriteFile(d / "text/odometry.txt", "# t v s\n45.024 2.01 0.276\n45.049 2.02 0.277\n");
  WriteFile(d / "text/laser.txt", "# t r\n" + ScanRow(45.103, {{0, "0.84"}, {180, "12.5"}, {181, "12.52"}}, "81.91") +
                                      ScanRow(45.316, {{360, "3.00"}, {100, "81.87"}}, "20.00"));
  WriteFile(d / "text/intensity.txt", "# t i\n" + ScanRow(45.103, {{180, "8192"}, {181, "32768"}}, "0") +
                                          ScanRow(45.316, {{360, "16384"}}, "0"));
  WriteFile(d / "text/gps.txt", "# t x y\n45.047 5.10 4.20\n45.247 4.99 3.76\n");
  WriteFile(d / "text/beacons.txt", "# id x y\n1 2.895298108 -4.035253975\n2 9.948850543 6.923857981\n");
  return d;
}

TEST(CarParkImport, ReadsScansInTheSensorFrame) {
  const CarParkData data = ReadCarPark(CarParkFixture("cp_read"));
  ASSERT_EQ(data.scans.size(), 2u);
  const msgs::LaserScan& s = data.scans[0];
  EXPECT_EQ(s.size(), 361u);
  EXPECT_EQ(s.frame_id, "lidar");
  EXPECT_NEAR(s.BeamAngle(0), -std::numbers::pi / 2, 1e-15);    // vehicle right
  EXPECT_NEAR(s.BeamAngle(180), 0.0, 1e-15);                    // straight ahead
  EXPECT_NEAR(s.BeamAngle(360), std::numbers::pi / 2, 1e-12);   // left
  EXPECT_EQ(s.ranges_m[0], 0.84f);
  EXPECT_FALSE(s.IsReturn(1));
  EXPECT_EQ(s.ranges_m[180], 12.5f);
  EXPECT_EQ(s.intensities[180], 0.25f);
  EXPECT_EQ(s.intensities[181], 1.0f);
  EXPECT_EQ(s.intensities[0], 0.0f);
  EXPECT_FALSE(data.scans[1].IsReturn(100));  // 81.87 is a no-return code too
  EXPECT_EQ(data.scans[1].intensities[360], 0.5f);
  ASSERT_EQ(data.poles.size(), 2u);
  EXPECT_EQ(data.poles[1].id, 2);
  EXPECT_EQ(data.poles[1].east_north_m, Eigen::Vector2d(9.948850543, 6.923857981));
}

TEST(CarParkImport, WritesALogWithTheSurveyedPoles) {
  const fs::path dir = CarParkFixture("cp_log");
  const ImportSummary s = ImportCarPark(dir, dir / "cp.swslog");
  EXPECT_EQ(s.stream_counts.at("lidar"), 2);
  EXPECT_NEAR(s.Json()["duration_s"].get<double>(), 45.316 - 45.024, 1e-9);
  const LogReader log(dir / "cp.swslog");
  EXPECT_EQ(log.Metadata("world"), "acfr_car_park");
  const auto poles = nlohmann::json::parse(*log.Metadata("surveyed_poles"));
  ASSERT_EQ(poles.size(), 2u);
  EXPECT_EQ(poles[0]["id"], 1);
  EXPECT_EQ(poles[0]["x_m"], 2.895298108);
  EXPECT_EQ(poles[0]["y_m"], -4.035253975);
  EXPECT_TRUE(nlohmann::json::parse(*log.Metadata("map_origin")).contains("latitude_deg"));
  EXPECT_EQ(nlohmann::json::parse(*log.Metadata("vehicle"))["encoder_offset_m"], 0.76);
  const auto scans = log.Read<msgs::LaserScan>("lidar");
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_TRUE(std::isinf(scans[0].ranges_m[1]));
  EXPECT_EQ(scans[0].intensities[181], 1.0f);
  EXPECT_EQ(log.Read<msgs::GpsFix>("gps")[0].covariance_enu_m2(1, 1), kCarParkGpsSigmaM * kCarParkGpsSigmaM);
}

TEST(CarParkImport, BadInputNamesFileAndLineAndLeavesNoLog) {
  {
    const fs::path d = CarParkFixture("cp_missing");
    fs::remove(d / "text/beacons.txt");
    fs::remove(d / "text/gps.txt");
    ExpectInputError([&] { ImportCarPark(d, d / "x.swslog"); }, {"missing text/gps.txt, text/beacons.txt"});
  }
  {
    const fs::path d = CarParkFixture("cp_bad_code");
    WriteFile(d / "text/intensity.txt", ScanRow(45.103, {{7, "100"}}, "0") + ScanRow(45.316, {}, "0"));
    ExpectInputError([&] { ImportCarPark(d, d / "x.swslog"); }, {"intensity.txt:1:", "beam 7", "code 100"});
    EXPECT_FALSE(fs::exists(d / "x.swslog"));
  }
  {
    const fs::path d = CarParkFixture("cp_mismatch");
    WriteFile(d / "text/intensity.txt", "# t i\n" + ScanRow(45.103, {}, "0") + ScanRow(45.5, {}, "0"));
    ExpectInputError([&] { ImportCarPark(d, d / "x.swslog"); }, {"intensity.txt:3:", "differs from", "laser.txt:3"});
  }
  {
    const fs::path d = CarParkFixture("cp_short");
    WriteFile(d / "text/laser.txt", "45.1 1 2 3\n");
    ExpectInputError([&] { ImportCarPark(d, d / "x.swslog"); }, {"laser.txt:1:", "4 columns, expected 362"});
  }
  {
    const fs::path d = CarParkFixture("cp_time");
    WriteFile(d / "text/odometry.txt", "45.0 1 0\n45.0 1 0\n");
    ExpectInputError([&] { ImportCarPark(d, d / "x.swslog"); }, {"odometry.txt:2:", "equal to"});
    EXPECT_FALSE(fs::exists(d / "x.swslog"));
    EXPECT_FALSE(fs::exists(d / "x.swslog.partial"));
  }
}

}  // namespace
}  // namespace sws::io::import
