#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "stack/common/error.h"
#include "stack/common/random.h"
#include "stack/io/swslog_reader.h"
#include "stack/io/swslog_summary.h"
#include "stack/io/swslog_writer.h"

namespace sws::io {
namespace {
namespace fs = std::filesystem;

constexpr float kInf = std::numeric_limits<float>::infinity();

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sws_swslog_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `f`, expects an InputError whose message contains every one of `parts`.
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

LogMetadata SampleMetadata() {
  LogMetadata m;
  m.world = "tiny";
  m.robot = "wheelchair";
  m.seed = 42;
  m.created_by = "swslog_test";
  m.sensor_configs = {{"lidar_front", {{"rate_hz", 40}, {"beams", 1081}}}, {"imu", {{"rate_hz", 100}}}};
  m.extra = {{"scenario", "unit test"}};
  return m;
}

// ---- message generators: deterministic, NaN-free, with the awkward cases (empty arrays, +inf).

std::vector<float> Floats(RandomStream& rng, size_t n, double no_return_p) {
  std::vector<float> v(n);
  for (float& f : v) f = rng.Bernoulli(no_return_p) ? kInf : static_cast<float>(rng.Uniform(0.02, 30.0));
  return v;
}

msgs::LaserScan Scan(RandomStream& rng, Time t, size_t beams, bool intensities) {
  msgs::LaserScan s;
  s.stamp = t;
  s.frame_id = "lidar_front";
  s.angle_min_rad = -2.356194490192345;
  s.angle_increment_rad = 0.004363323129985824;
  s.time_increment = Duration::Nanoseconds(17'361);
  s.range_min_m = 0.023;
  s.range_max_m = 30.0;
  s.ranges_m = Floats(rng, beams, 0.2);
  if (intensities) {
    s.intensities.resize(beams);
    for (float& f : s.intensities) f = static_cast<float>(rng.Uniform());
  }
  return s;
}

msgs::PointCloud Cloud(RandomStream& rng, Time t, size_t n, bool intensities) {
  msgs::PointCloud c;
  c.stamp = t;
  c.frame_id = "odom";
  c.scan_count = static_cast<int>(rng.UniformInt(0, 9));
  for (size_t i = 0; i < n; ++i) {
    c.points_m.emplace_back(static_cast<float>(rng.Normal(0, 5)), static_cast<float>(rng.Normal(0, 5)),
                            static_cast<float>(rng.Uniform(-1, 3)));
    if (intensities) c.intensities.push_back(static_cast<float>(rng.Uniform()));
  }
  return c;
}

msgs::DepthImage Depth(RandomStream& rng, Time t, int w, int h) {
  msgs::DepthImage d;
  d.stamp = t;
  d.frame_id = "tof_left";
  d.width = w;
  d.height = h;
  d.horizontal_fov_rad = 0.6981317007977318;
  d.vertical_fov_rad = 0.5235987755982988;
  d.range_m = Floats(rng, static_cast<size_t>(w * h), 0.1);
  return d;
}

msgs::Imu ImuMsg(RandomStream& rng, Time t, bool orientation) {
  msgs::Imu m;
  m.stamp = t;
  m.frame_id = "imu";
  m.angular_velocity_radps = {rng.Normal(0, 0.1), rng.Normal(0, 0.1), rng.Normal(0, 0.5)};
  m.linear_acceleration_mps2 = {rng.Normal(0, 0.3), rng.Normal(0, 0.3), 9.81 + rng.Normal(0, 0.1)};
  m.has_orientation = orientation;
  if (orientation) {
    m.orientation = Eigen::Quaterniond(rng.Normal(), rng.Normal(), rng.Normal(), rng.Normal()).normalized();
    m.orientation_sigma_rad = {0.01, 0.01, rng.Uniform(0.02, 0.1)};
  }
  return m;
}

msgs::GpsFix Gps(RandomStream& rng, Time t) {
  msgs::GpsFix g;
  g.stamp = t;
  g.latitude_deg = 40.6070 + rng.Normal(0, 1e-4);
  g.longitude_deg = -75.3780 + rng.Normal(0, 1e-4);
  g.altitude_m = 120 + rng.Normal(0, 2);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = rng.Normal(0, 2);
  g.covariance_enu_m2 = a * a.transpose();
  g.valid = rng.Bernoulli(0.8);
  return g;
}

msgs::PoseStamped Pose(RandomStream& rng, Time t) {
  msgs::PoseStamped p;
  p.stamp = t;
  p.parent_frame = "map";
  p.child_frame = "base_link";
  p.parent_from_child = Rigid3d::FromRollPitchYaw({rng.Uniform(-500, 500), rng.Uniform(-500, 500), rng.Uniform(0, 5)},
                                                  rng.Normal(0, 0.02), rng.Normal(0, 0.05), rng.Uniform(-3.14, 3.14));
  p.linear_velocity_mps = {rng.Normal(), rng.Normal(), 0.0};
  p.angular_velocity_radps = {0.0, 0.0, rng.Normal()};
  return p;
}

msgs::PoleDetections Poles(RandomStream& rng, Time t, size_t n) {
  msgs::PoleDetections p;
  p.stamp = t;
  p.frame_id = "lidar_rear";
  for (size_t i = 0; i < n; ++i) {
    p.detections.push_back({rng.Uniform(0.5, 40.0), rng.Uniform(-1.57, 1.57), i % 4 == 3 ? -1.0 : rng.Uniform(0.02, 0.7),
                            i % 3 == 0 ? -1 : static_cast<int>(i) * 7});
  }
  return p;
}

using Expected = std::map<std::string, std::vector<LogMessage>>;

// Writes every message type, ~3 s of data, interleaved in time; returns what was written.
Expected WriteSample(const fs::path& file, const LogWriterOptions& options = {}) {
  RandomStream rng(7, "swslog_test");
  LogWriter w(file, SampleMetadata(), options);
  w.AddStream("lidar_front", MessageType::kLaserScan, "lidar_front");
  w.AddStream("nodding_cloud", MessageType::kPointCloud, "odom");
  w.AddStream("tof_left", MessageType::kDepthImage, "tof_left");
  w.AddStream("wheel_ticks", MessageType::kWheelTicks, "base_link");
  w.AddStream("imu", MessageType::kImu, "imu");
  w.AddStream("gps", MessageType::kGpsFix, "gps");
  w.AddStream("servo", MessageType::kServoAngle, "servo");
  w.AddStream("cmd_vel", MessageType::kVelocityCommand, "base_link");
  w.AddStream("ground_truth", MessageType::kPoseStamped, "map", "base_link");
  w.AddStream("empty_stream", MessageType::kImu, "imu");
  w.AddStream("odometry", MessageType::kSpeedSteering, "base_link");
  w.AddStream("poles", MessageType::kPoleDetections, "lidar_rear");
  Expected out;
  auto put = [&](const std::string& stream, const auto& msg) {
    w.Write(stream, msg);
    out[stream].push_back(msg);
  };
  for (int k = 0; k < 300; ++k) {  // 10 ms ticks
    const Time t = Time::FromNanoseconds(1'000'000'000 + int64_t{10'000'000} * k);
    put("imu", ImuMsg(rng, t, k % 3 != 0));
    put("wheel_ticks", msgs::WheelTicks{t, 1000 + 3 * k, -2000 - 5 * k, 16384});
    if (k % 2 == 0) put("ground_truth", Pose(rng, t));
    if (k % 3 == 0) put("servo", msgs::ServoAngle{t, rng.Uniform(-0.09, 0.09)});
    if (k % 5 == 0) put("cmd_vel", msgs::VelocityCommand{t, rng.Uniform(0, 1.5), rng.Normal(0, 0.3)});
    if (k % 25 == 0) put("gps", Gps(rng, t));
    if (k % 4 == 0) put("odometry", msgs::SpeedSteering{t, rng.Uniform(-0.5, 6.0), rng.Uniform(-0.6, 0.6)});
    if (k % 21 == 0) put("poles", Poles(rng, t, k == 21 ? 0 : static_cast<size_t>(rng.UniformInt(1, 18))));
    if (k % 3 == 1) {  // ~33 Hz; an empty scan and one with intensities among them
      const size_t beams = k == 4 ? 0 : 1081;
      put("lidar_front", Scan(rng, t, beams, k % 9 == 1));
    }
    if (k % 19 == 0) put("nodding_cloud", Cloud(rng, t, k == 0 ? 0 : 2000 + k, k % 38 == 0));
    if (k % 14 == 0) put("tof_left", k == 14 ? Depth(rng, t, 0, 0) : Depth(rng, t, 60, 48));
  }
  // Equal stamps within a stream are allowed.
  put("servo", msgs::ServoAngle{Time::FromNanoseconds(int64_t{1'000'000'000} + int64_t{299} * 10'000'000), 0.05});
  w.SetMetadata("note", "written by WriteSample");
  w.Finish();
  return out;
}

// ---- field-for-field comparison

void ExpectSame(const msgs::LaserScan& a, const msgs::LaserScan& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.frame_id, b.frame_id);
  EXPECT_EQ(a.angle_min_rad, b.angle_min_rad);
  EXPECT_EQ(a.angle_increment_rad, b.angle_increment_rad);
  EXPECT_EQ(a.time_increment, b.time_increment);
  EXPECT_EQ(a.range_min_m, b.range_min_m);
  EXPECT_EQ(a.range_max_m, b.range_max_m);
  EXPECT_EQ(a.ranges_m, b.ranges_m);
  EXPECT_EQ(a.intensities, b.intensities);
}
void ExpectSame(const msgs::PointCloud& a, const msgs::PointCloud& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.frame_id, b.frame_id);
  ASSERT_EQ(a.points_m.size(), b.points_m.size());
  for (size_t i = 0; i < a.points_m.size(); ++i) EXPECT_EQ(a.points_m[i], b.points_m[i]) << i;
  EXPECT_EQ(a.intensities, b.intensities);
  EXPECT_EQ(a.scan_count, b.scan_count);
}
void ExpectSame(const msgs::DepthImage& a, const msgs::DepthImage& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.frame_id, b.frame_id);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  EXPECT_EQ(a.horizontal_fov_rad, b.horizontal_fov_rad);
  EXPECT_EQ(a.vertical_fov_rad, b.vertical_fov_rad);
  EXPECT_EQ(a.range_m, b.range_m);
}
void ExpectSame(const msgs::WheelTicks& a, const msgs::WheelTicks& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.left_ticks, b.left_ticks);
  EXPECT_EQ(a.right_ticks, b.right_ticks);
  EXPECT_EQ(a.ticks_per_revolution, b.ticks_per_revolution);
}
void ExpectSameQuaternion(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  EXPECT_EQ(a.w(), b.w());
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}
void ExpectSame(const msgs::Imu& a, const msgs::Imu& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.frame_id, b.frame_id);
  EXPECT_EQ(a.angular_velocity_radps, b.angular_velocity_radps);
  EXPECT_EQ(a.linear_acceleration_mps2, b.linear_acceleration_mps2);
  EXPECT_EQ(a.has_orientation, b.has_orientation);
  ExpectSameQuaternion(a.orientation, b.orientation);
  EXPECT_EQ(a.orientation_sigma_rad, b.orientation_sigma_rad);
}
void ExpectSame(const msgs::GpsFix& a, const msgs::GpsFix& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.latitude_deg, b.latitude_deg);
  EXPECT_EQ(a.longitude_deg, b.longitude_deg);
  EXPECT_EQ(a.altitude_m, b.altitude_m);
  EXPECT_EQ(a.covariance_enu_m2, b.covariance_enu_m2);
  EXPECT_EQ(a.valid, b.valid);
}
void ExpectSame(const msgs::ServoAngle& a, const msgs::ServoAngle& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.angle_rad, b.angle_rad);
}
void ExpectSame(const msgs::VelocityCommand& a, const msgs::VelocityCommand& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.linear_mps, b.linear_mps);
  EXPECT_EQ(a.angular_radps, b.angular_radps);
}
void ExpectSame(const msgs::PoseStamped& a, const msgs::PoseStamped& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.parent_frame, b.parent_frame);
  EXPECT_EQ(a.child_frame, b.child_frame);
  EXPECT_EQ(a.parent_from_child.translation(), b.parent_from_child.translation());
  ExpectSameQuaternion(a.parent_from_child.rotation(), b.parent_from_child.rotation());
  EXPECT_EQ(a.linear_velocity_mps, b.linear_velocity_mps);
  EXPECT_EQ(a.angular_velocity_radps, b.angular_velocity_radps);
}
void ExpectSame(const msgs::SpeedSteering& a, const msgs::SpeedSteering& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.steering_rad, b.steering_rad);
}
void ExpectSame(const msgs::PoleDetections& a, const msgs::PoleDetections& b) {
  EXPECT_EQ(a.stamp, b.stamp);
  EXPECT_EQ(a.frame_id, b.frame_id);
  ASSERT_EQ(a.detections.size(), b.detections.size());
  for (size_t i = 0; i < a.detections.size(); ++i) {
    EXPECT_EQ(a.detections[i].range_m, b.detections[i].range_m) << i;
    EXPECT_EQ(a.detections[i].bearing_rad, b.detections[i].bearing_rad) << i;
    EXPECT_EQ(a.detections[i].radius_m, b.detections[i].radius_m) << i;
    EXPECT_EQ(a.detections[i].landmark_id, b.detections[i].landmark_id) << i;
  }
}
void ExpectSame(const LogMessage& a, const LogMessage& b) {
  ASSERT_EQ(a.index(), b.index());
  std::visit([&](const auto& x) { ExpectSame(x, std::get<std::decay_t<decltype(x)>>(b)); }, a);
}

template <class T>
void ExpectStreamReadsBack(const LogReader& log, const Expected& expected, const std::string& stream) {
  SCOPED_TRACE(stream);
  const std::vector<T> got = log.Read<T>(stream);
  const auto& want = expected.at(stream);
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE(i);
    ExpectSame(std::get<T>(want[i]), got[i]);
  }
}

}  // namespace

TEST(SwsLog, RoundTripEveryMessageType) {
  const fs::path file = TempDir("round_trip") / "run.swslog";
  // Small transactions, so the sample spans many of them.
  const Expected expected = WriteSample(file, {.messages_per_transaction = 97});
  const LogReader log(file);
  ExpectStreamReadsBack<msgs::LaserScan>(log, expected, "lidar_front");
  ExpectStreamReadsBack<msgs::PointCloud>(log, expected, "nodding_cloud");
  ExpectStreamReadsBack<msgs::DepthImage>(log, expected, "tof_left");
  ExpectStreamReadsBack<msgs::WheelTicks>(log, expected, "wheel_ticks");
  ExpectStreamReadsBack<msgs::Imu>(log, expected, "imu");
  ExpectStreamReadsBack<msgs::GpsFix>(log, expected, "gps");
  ExpectStreamReadsBack<msgs::ServoAngle>(log, expected, "servo");
  ExpectStreamReadsBack<msgs::VelocityCommand>(log, expected, "cmd_vel");
  ExpectStreamReadsBack<msgs::PoseStamped>(log, expected, "ground_truth");
  ExpectStreamReadsBack<msgs::SpeedSteering>(log, expected, "odometry");
  ExpectStreamReadsBack<msgs::PoleDetections>(log, expected, "poles");
  EXPECT_TRUE(log.Read<msgs::Imu>("empty_stream").empty());
  EXPECT_TRUE(log.Read<msgs::PoleDetections>("poles")[1].detections.empty());
  EXPECT_EQ(log.Stream("poles").type_name, "PoleDetections");
  EXPECT_EQ(log.Stream("odometry").type_name, "SpeedSteering");

  // The awkward cases really are in the sample.
  const auto scans = log.Read<msgs::LaserScan>("lidar_front");
  EXPECT_TRUE(scans[1].ranges_m.empty());
  EXPECT_TRUE(std::any_of(scans[0].ranges_m.begin(), scans[0].ranges_m.end(), [](float r) { return std::isinf(r); }));
  EXPECT_EQ(log.Read<msgs::PointCloud>("nodding_cloud")[0].points_m.size(), 0u);
  EXPECT_EQ(log.Read<msgs::DepthImage>("tof_left")[1].width, 0);
}

TEST(SwsLog, StreamsTableAndMetadata) {
  const fs::path file = TempDir("streams") / "run.swslog";
  const Expected expected = WriteSample(file);
  const LogReader log(file);
  EXPECT_EQ(log.schema_version(), 1);
  EXPECT_EQ(log.Metadata("schema_version"), "1");
  EXPECT_EQ(log.Metadata("world"), "tiny");
  EXPECT_EQ(log.Metadata("robot"), "wheelchair");
  EXPECT_EQ(log.Metadata("seed"), "42");
  EXPECT_EQ(log.Metadata("clock"), "sim");
  EXPECT_EQ(log.Metadata("created_by"), "swslog_test");
  EXPECT_EQ(log.Metadata("scenario"), "unit test");
  EXPECT_EQ(log.Metadata("note"), "written by WriteSample");
  EXPECT_FALSE(log.Metadata("software_version").value_or("").empty());
  EXPECT_EQ(nlohmann::json::parse(*log.Metadata("sensor_configs"))["lidar_front"]["beams"], 1081);
  EXPECT_FALSE(log.Metadata("nope"));

  ASSERT_EQ(log.streams().size(), 12u);
  EXPECT_TRUE(std::is_sorted(log.streams().begin(), log.streams().end(),
                             [](const StreamInfo& a, const StreamInfo& b) { return a.name < b.name; }));
  const StreamInfo& imu = log.Stream("imu");
  EXPECT_EQ(imu.type, MessageType::kImu);
  EXPECT_EQ(imu.type_name, "Imu");
  EXPECT_EQ(imu.frame_id, "imu");
  EXPECT_EQ(imu.count, 300);
  EXPECT_EQ(imu.first, Time::FromSeconds(1.0));
  EXPECT_EQ(imu.last, Time::FromSeconds(3.99));
  EXPECT_NEAR(imu.rate_hz(), 100.0, 1e-9);
  const StreamInfo& gt = log.Stream("ground_truth");
  EXPECT_EQ(gt.frame_id, "map");
  EXPECT_EQ(gt.child_frame_id, "base_link");
  EXPECT_EQ(log.Stream("empty_stream").count, 0);
  EXPECT_EQ(log.Stream("empty_stream").rate_hz(), 0.0);
  EXPECT_EQ(log.start_time(), Time::FromSeconds(1.0));
  EXPECT_EQ(log.end_time(), Time::FromSeconds(3.99));
  for (const auto& [name, msgs] : expected) EXPECT_EQ(log.Stream(name).count, static_cast<int64_t>(msgs.size())) << name;
}

TEST(SwsLog, MergedIterationIsInTimeOrder) {
  const fs::path file = TempDir("merge") / "run.swslog";
  const Expected expected = WriteSample(file);
  const LogReader log(file);
  const std::vector<std::string> names = {"lidar_front", "imu", "wheel_ticks", "ground_truth"};
  LogCursor c = log.Merge(names);
  std::map<std::string, int64_t> next_seq;
  Time last;
  std::string last_stream;
  int64_t n = 0;
  while (std::optional<LogRecord> r = c.Next()) {
    ASSERT_GE(r->stamp(), last);
    if (r->stamp() == last && n > 0) {  // ties come in the order the streams were named
      const auto pos = [&](const std::string& s) { return std::find(names.begin(), names.end(), s) - names.begin(); };
      EXPECT_GE(pos(r->stream->name), pos(last_stream));
    }
    EXPECT_EQ(r->seq, next_seq[r->stream->name]++);
    ExpectSame(expected.at(r->stream->name).at(static_cast<size_t>(r->seq)), r->message);
    last = r->stamp();
    last_stream = r->stream->name;
    ++n;
  }
  int64_t want = 0;
  for (const std::string& s : names) want += static_cast<int64_t>(expected.at(s).size());
  EXPECT_EQ(n, want);

  int64_t all = 0;
  LogCursor every = log.MergeAll();
  while (every.Next()) ++all;
  int64_t total = 0;
  for (const auto& [name, m] : expected) total += static_cast<int64_t>(m.size());
  EXPECT_EQ(all, total);
}

TEST(SwsLog, TimeRangeReads) {
  const fs::path file = TempDir("range") / "run.swslog";
  WriteSample(file);
  const LogReader log(file);
  const TimeRange range{Time::FromSeconds(2.0), Time::FromSeconds(2.5)};
  const auto imu = log.Read<msgs::Imu>("imu", range);
  ASSERT_EQ(imu.size(), 50u);
  EXPECT_EQ(imu.front().stamp, Time::FromSeconds(2.0));
  EXPECT_EQ(imu.back().stamp, Time::FromSeconds(2.49));
  EXPECT_TRUE(log.Read<msgs::Imu>("imu", {Time::FromSeconds(10), Time::FromSeconds(11)}).empty());
  EXPECT_EQ(log.Read<msgs::Imu>("imu", {Time::FromSeconds(0), Time::FromSeconds(1.005)}).size(), 1u);
  LogCursor c = log.Merge({"imu", "wheel_ticks"}, range);
  int n = 0;
  while (std::optional<LogRecord> r = c.Next()) {
    EXPECT_GE(r->stamp(), range.begin);
    EXPECT_LT(r->stamp(), range.end);
    ++n;
  }
  EXPECT_EQ(n, 100);
}

// A recording held in memory holds what its log holds, and reads the same: merged in time order
// with the same ties, by time range, one stream at a time.
TEST(MemoryRecording, ACopyOfALogReadsTheSame) {
  const fs::path file = TempDir("memory") / "run.swslog";
  WriteSample(file);
  const LogReader log(file);
  const MemoryRecording memory = CopyToMemory(log);
  EXPECT_EQ(memory.name(), log.name());
  EXPECT_EQ(memory.metadata(), log.metadata());
  ASSERT_EQ(memory.streams().size(), log.streams().size());
  for (size_t k = 0; k < log.streams().size(); ++k) {
    const StreamInfo &a = log.streams()[k], &b = memory.streams()[k];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.frame_id, b.frame_id);
    EXPECT_EQ(a.child_frame_id, b.child_frame_id);
    EXPECT_EQ(a.count, b.count);
    if (a.count > 0) {
      EXPECT_EQ(a.first, b.first);
      EXPECT_EQ(a.last, b.last);
    }
  }
  EXPECT_EQ(memory.duration().nanoseconds(), log.duration().nanoseconds());
  const std::vector<std::string> names = {"servo", "imu", "wheel_ticks", "ground_truth", "lidar_front"};
  for (const TimeRange& range : {TimeRange{}, TimeRange{Time::FromSeconds(2.0), Time::FromSeconds(2.5)}}) {
    LogCursor a = log.Merge(names, range), b = memory.Merge(names, range);
    int64_t n = 0;
    for (std::optional<LogRecord> x = a.Next(), y = b.Next();; x = a.Next(), y = b.Next(), ++n) {
      ASSERT_EQ(x.has_value(), y.has_value()) << "after " << n << " records";
      if (!x) break;
      EXPECT_EQ(x->stream->name, y->stream->name);
      EXPECT_EQ(x->seq, y->seq);
      ExpectSame(x->message, y->message);
    }
    EXPECT_GT(n, 100);
  }
  EXPECT_EQ(memory.Read<msgs::Imu>("imu").size(), log.Read<msgs::Imu>("imu").size());
}

TEST(MemoryRecording, BadInputNamesTheRecordingAndTheStream) {
  MemoryRecording r("trike lap in memory");
  r.AddStream("imu", MessageType::kImu, "imu");
  ExpectInputError([&] { r.AddStream("imu", MessageType::kImu, "imu"); }, {"trike lap in memory", "'imu' declared twice"});
  ExpectInputError([&] { r.AddStream("gps", MessageType::kGpsFix, ""); }, {"'gps' needs a frame_id"});
  msgs::Imu m;
  m.stamp = Time::FromSeconds(2.0);
  r.Add("imu", m);
  m.stamp = Time::FromSeconds(1.0);
  ExpectInputError([&] { r.Add("imu", m); }, {"trike lap in memory", "stream 'imu'", "older than the one before"});
  ExpectInputError([&] { r.Add("gps", m); }, {"no stream 'gps'"});
  ExpectInputError([&] { r.Add("imu", msgs::WheelTicks{}); }, {"holds Imu messages, not WheelTicks"});
  ExpectInputError([&] { r.Merge({"imu", "imu"}); }, {"'imu' named twice"});
  ExpectInputError([&] { r.Read<msgs::GpsFix>("lidar"); }, {"no stream 'lidar'", "streams present: imu"});
  ExpectInputError([&] { r.Read<msgs::GpsFix>("imu"); }, {"holds Imu messages, not GpsFix"});
  EXPECT_EQ(r.Read<msgs::Imu>("imu").size(), 1u);
}

TEST(SwsLog, SameWritesGiveByteIdenticalFiles) {
  const fs::path a = TempDir("identical_a") / "run.swslog";
  const fs::path b = TempDir("identical_b") / "other_name.swslog";
  WriteSample(a);
  WriteSample(b);
  const std::string bytes_a = ReadBytes(a);
  ASSERT_GT(bytes_a.size(), 100'000u);
  EXPECT_TRUE(bytes_a == ReadBytes(b)) << "two logs of the same writes differ";
  // And with other batching the content is equal (the pages may differ): check via the reader.
  const fs::path c = TempDir("identical_c") / "run.swslog";
  WriteSample(c, {.messages_per_transaction = 10});
  EXPECT_EQ(LogReader(a).Read<msgs::LaserScan>("lidar_front").size(),
            LogReader(c).Read<msgs::LaserScan>("lidar_front").size());
}

TEST(SwsLog, NanReadsBackAsNan) {
  const fs::path file = TempDir("nan") / "run.swslog";
  {
    LogWriter w(file, SampleMetadata());
    w.AddStream("servo", MessageType::kServoAngle, "servo");
    w.AddStream("lidar", MessageType::kLaserScan, "lidar");
    w.Write("servo", msgs::ServoAngle{Time(), std::nan("")});
    msgs::LaserScan s;
    s.frame_id = "lidar";
    s.ranges_m = {1.0f, std::numeric_limits<float>::quiet_NaN(), kInf, -kInf};
    w.Write("lidar", s);
    w.Finish();
  }
  const LogReader log(file);
  EXPECT_TRUE(std::isnan(log.Read<msgs::ServoAngle>("servo")[0].angle_rad));
  const auto r = log.Read<msgs::LaserScan>("lidar")[0].ranges_m;
  ASSERT_EQ(r.size(), 4u);
  EXPECT_TRUE(std::isnan(r[1]));
  EXPECT_EQ(r[2], kInf);
  EXPECT_EQ(r[3], -kInf);
}

TEST(SwsLog, PartialFileUntilFinish) {
  const fs::path dir = TempDir("partial");
  const fs::path file = dir / "run.swslog";
  LogWriter w(file, SampleMetadata());
  w.AddStream("servo", MessageType::kServoAngle, "servo");
  for (int i = 0; i < 5000; ++i) w.Write("servo", msgs::ServoAngle{Time::FromNanoseconds(int64_t{i} * 1'000'000), 0.01 * i});
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(fs::exists(w.partial_path()));
  EXPECT_EQ(w.partial_path(), dir / "run.swslog.partial");
  // A partial file is not a log.
  ExpectInputError([&] { LogReader{w.partial_path()}; }, {"run.swslog.partial", "unfinished"});
  w.Finish();
  EXPECT_TRUE(fs::exists(file));
  EXPECT_FALSE(fs::exists(w.partial_path()));
  EXPECT_EQ(LogReader(file).Stream("servo").count, 5000);
}

TEST(SwsLog, InterruptedWriterLeavesNoFile) {
  const fs::path dir = TempDir("interrupted");
  const fs::path file = dir / "run.swslog";
  {
    LogWriter w(file, SampleMetadata(), {.messages_per_transaction = 100});
    w.AddStream("imu", MessageType::kImu, "imu");
    RandomStream rng(1, "imu");
    for (int i = 0; i < 1000; ++i) w.Write("imu", ImuMsg(rng, Time::FromNanoseconds(int64_t{i} * 10'000'000), true));
  }  // destroyed without Finish
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(dir / "run.swslog.partial"));
  EXPECT_TRUE(fs::is_empty(dir)) << "no journal or temporary file left behind";

  // An exception unwinding through the recorder has the same effect.
  try {
    LogWriter w(file, SampleMetadata());
    w.AddStream("servo", MessageType::kServoAngle, "servo");
    w.Write("servo", msgs::ServoAngle{Time::FromSeconds(1), 0});
    w.Write("servo", msgs::ServoAngle{Time::FromSeconds(0.5), 0});  // out of order: throws
  } catch (const InputError&) {
  }
  EXPECT_TRUE(fs::is_empty(dir));

  // A stale partial file from a killed run is replaced, and a finished log replaces an old one.
  std::ofstream(dir / "run.swslog.partial") << "garbage";
  std::ofstream(file) << "old";
  {
    LogWriter w(file, SampleMetadata());
    w.Finish();
  }
  EXPECT_EQ(LogReader(file).streams().size(), 0u);
  EXPECT_FALSE(fs::exists(dir / "run.swslog.partial"));
}

TEST(SwsLogReader, BadInputNamesTheFile) {
  const fs::path dir = TempDir("bad_input");
  // Missing file.
  ExpectInputError([&] { LogReader{dir / "missing.swslog"}; }, {"missing.swslog", "no such file"});
  // A folder.
  ExpectInputError([&] { LogReader{dir}; }, {dir.string(), "folder"});
  // Not an SQLite file (text, and empty).
  std::ofstream(dir / "text.swslog") << "lidar_front,0,1,2\n";
  ExpectInputError([&] { LogReader{dir / "text.swslog"}; }, {"text.swslog", "not an SQLite file"});
  std::ofstream(dir / "empty.swslog").flush();
  ExpectInputError([&] { LogReader{dir / "empty.swslog"}; }, {"empty.swslog", "not an SQLite file"});

  // An SQLite file without a metadata table.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "other.sqlite").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE t (x INTEGER); INSERT INTO t VALUES (1);", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  ExpectInputError([&] { LogReader{dir / "other.sqlite"}; }, {"other.sqlite", "no metadata table"});

  // Wrong schema versions.
  const fs::path good = dir / "good.swslog";
  WriteSample(good);
  auto with_version = [&](const std::string& name, const std::string& version) {
    const fs::path p = dir / name;
    fs::copy_file(good, p);
    sqlite3* db = nullptr;
    EXPECT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK);
    const std::string sql = "UPDATE metadata SET value = '" + version + "' WHERE key = 'schema_version'";
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    return p;
  };
  ExpectInputError([&] { LogReader{with_version("v2.swslog", "2")}; }, {"v2.swslog", "schema_version 2", "newer"});
  ExpectInputError([&] { LogReader{with_version("v0.swslog", "0")}; }, {"v0.swslog", "schema_version 0"});
  ExpectInputError([&] { LogReader{with_version("vx.swslog", "one")}; }, {"vx.swslog", "schema_version 'one'"});
  {
    const fs::path p = dir / "nover.swslog";
    fs::copy_file(good, p);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(p.c_str(), &db), SQLITE_OK);
    sqlite3_exec(db, "DELETE FROM metadata WHERE key = 'schema_version'", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    ExpectInputError([&] { LogReader{p}; }, {"nover.swslog", "no schema_version"});
  }

  // A stream that is absent: the message names it and lists those present.
  const LogReader log(good);
  ExpectInputError([&] { log.Stream("lidar_rear"); }, {"good.swslog", "'lidar_rear'", "cmd_vel, empty_stream, gps"});
  ExpectInputError([&] { log.Read<msgs::LaserScan>("lidar_rear"); }, {"good.swslog", "'lidar_rear'", "lidar_front"});
  ExpectInputError([&] { log.Merge({"imu", "lidar_rear"}); }, {"good.swslog", "'lidar_rear'", "wheel_ticks"});
  // A stream read as the wrong type.
  ExpectInputError([&] { log.Read<msgs::LaserScan>("imu"); }, {"good.swslog", "'imu'", "Imu", "LaserScan"});
}

TEST(SwsLogReader, CorruptRowsAndUnknownTypes) {
  const fs::path dir = TempDir("corrupt");
  const fs::path file = dir / "run.swslog";
  WriteSample(file);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "UPDATE lidar_front SET ranges_m = X'00000000' WHERE seq = 3;"
                         "UPDATE streams SET type = 'FutureThing' WHERE name = 'servo';",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const LogReader log(file);
  ExpectInputError([&] { log.Read<msgs::LaserScan>("lidar_front"); }, {"run.swslog", "lidar_front", "seq 3", "ranges_m"});
  EXPECT_FALSE(log.Stream("servo").type.has_value());
  ExpectInputError([&] { log.Iterate("servo"); }, {"run.swslog", "FutureThing"});
  // MergeAll skips what it cannot read.
  LogCursor all = log.MergeAll({Time::FromSeconds(1.0), Time::FromSeconds(1.02)});
  int n = 0;
  while (std::optional<LogRecord> r = all.Next()) {
    EXPECT_NE(r->stream->name, "servo");
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(SwsLogWriter, RejectsInvalidStreamNames) {
  const fs::path dir = TempDir("names");
  LogWriter w(dir / "run.swslog", SampleMetadata());
  for (const std::string& bad : std::vector<std::string>{"", "1lidar", "Lidar", "lidar-front", "lidar front", "lidar.front", "_x", "a__b",
                                "metadata", "streams", "sqlite_master", "select", "order", "table",
                                "x\"; DROP TABLE streams; --", std::string(64, 'a')}) {
    EXPECT_FALSE(IsValidStreamName(bad)) << bad;
    ExpectInputError([&] { w.AddStream(bad, MessageType::kImu, "imu"); }, {"run.swslog", "invalid stream name"});
  }
  for (const std::string& good : std::vector<std::string>{"lidar_front", "wheel_ticks", "imu", "gps", "servo", "tof_left", "tof_right",
                                 "cmd_vel", "ground_truth", "lidar_2", std::string(63, 'a')}) {
    EXPECT_TRUE(IsValidStreamName(good)) << good;
    w.AddStream(good, MessageType::kImu, "imu");
  }
  ExpectInputError([&] { w.AddStream("imu", MessageType::kImu, "imu"); }, {"'imu'", "twice"});
  ExpectInputError([&] { w.AddStream("no_frame", MessageType::kImu, ""); }, {"'no_frame'", "frame_id"});
  ExpectInputError([&] { w.AddStream("pose", MessageType::kPoseStamped, "map"); }, {"'pose'", "child_frame_id"});
  w.Finish();
  EXPECT_EQ(LogReader(dir / "run.swslog").streams().size(), 11u);
}

TEST(SwsLogWriter, RejectsBadMessagesAndKeepsGoing) {
  const fs::path dir = TempDir("bad_messages");
  LogWriter w(dir / "run.swslog", SampleMetadata());
  w.AddStream("lidar", MessageType::kLaserScan, "lidar_front");
  w.AddStream("gt", MessageType::kPoseStamped, "map", "base_link");
  w.AddStream("tof", MessageType::kDepthImage, "tof_left");
  msgs::LaserScan s;
  s.stamp = Time::FromSeconds(1);
  s.frame_id = "lidar_front";
  s.ranges_m = {1, 2, 3};
  w.Write("lidar", s);
  ExpectInputError([&] { w.Write("nope", s); }, {"undeclared stream 'nope'"});
  ExpectInputError([&] { w.Write("gt", s); }, {"'gt'", "PoseStamped", "LaserScan"});
  msgs::LaserScan other_frame = s;
  other_frame.frame_id = "lidar_rear";
  ExpectInputError([&] { w.Write("lidar", other_frame); }, {"'lidar'", "lidar_front", "lidar_rear"});
  msgs::LaserScan early = s;
  early.stamp = Time::FromSeconds(0.5);
  ExpectInputError([&] { w.Write("lidar", early); }, {"'lidar'", "earlier"});
  msgs::LaserScan bad_intensities = s;
  bad_intensities.intensities = {0.5f};
  ExpectInputError([&] { w.Write("lidar", bad_intensities); }, {"1 intensities for 3 ranges"});
  msgs::DepthImage d;
  d.frame_id = "tof_left";
  d.width = 2;
  d.height = 2;
  d.range_m = {1, 2, 3};
  ExpectInputError([&] { w.Write("tof", d); }, {"2 x 2 image with 3 ranges"});
  msgs::PoseStamped p;
  p.child_frame = "trike";
  ExpectInputError([&] { w.Write("gt", p); }, {"'gt'", "map_from_base_link", "map_from_trike"});
  ExpectInputError([&] { w.SetMetadata("schema_version", "7"); }, {"reserved"});
  msgs::LaserScan no_frame = s;  // an empty frame_id takes the stream's
  no_frame.frame_id.clear();
  w.Write("lidar", no_frame);
  w.Finish();
  const auto scans = LogReader(dir / "run.swslog").Read<msgs::LaserScan>("lidar");
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[1].frame_id, "lidar_front");

  LogMetadata reserved = SampleMetadata();
  reserved.extra["seed"] = "1";
  ExpectInputError([&] { LogWriter(dir / "x.swslog", reserved); }, {"x.swslog", "'seed'", "reserved"});
  ExpectInputError([&] { LogWriter(dir / "missing" / "x.swslog", SampleMetadata()); }, {"x.swslog", "does not exist"});
  LogMetadata bad_clock = SampleMetadata();
  bad_clock.clock = "gps";
  ExpectInputError([&] { LogWriter(dir / "x.swslog", bad_clock); }, {"x.swslog", "clock 'gps'"});
  EXPECT_FALSE(fs::exists(dir / "x.swslog.partial"));
}

TEST(SwsLogSummary, TextAndJson) {
  const fs::path file = TempDir("summary") / "run.swslog";
  WriteSample(file);
  const LogSummary s = SummarizeLog(file);
  EXPECT_EQ(s.file_size_bytes, fs::file_size(file));
  EXPECT_EQ(s.duration(), Duration::Seconds(2.99));
  const std::string text = FormatLogSummary(s);
  for (const char* part : {"run.swslog", "schema_version 1", "duration 2.990 s", "lidar_front", "LaserScan",
                           "map -> base_link", "100.00", "world", "tiny", "sensor_configs", "JSON"}) {
    EXPECT_NE(text.find(part), std::string::npos) << part << " not in:\n" << text;
  }
  const nlohmann::ordered_json j = LogSummaryJson(s);
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["file_size_bytes"], fs::file_size(file));
  EXPECT_DOUBLE_EQ(j["duration_s"].get<double>(), 2.99);
  EXPECT_EQ(j["metadata"]["world"], "tiny");
  EXPECT_EQ(j["metadata"]["sensor_configs"]["lidar_front"]["beams"], 1081);
  ASSERT_EQ(j["streams"].size(), 12u);
  bool found = false;
  for (const auto& st : j["streams"]) {
    if (st["name"] == "imu") {
      found = true;
      EXPECT_EQ(st["type"], "Imu");
      EXPECT_EQ(st["count"], 300);
      EXPECT_NEAR(st["rate_hz"].get<double>(), 100.0, 1e-9);
      EXPECT_EQ(st["first_ns"], 1'000'000'000);
      EXPECT_DOUBLE_EQ(st["last_s"].get<double>(), 3.99);
    }
    if (st["name"] == "empty_stream") {
      EXPECT_TRUE(st["first_s"].is_null());
    }
  }
  EXPECT_TRUE(found);
  ExpectInputError([&] { SummarizeLog(file.parent_path() / "nope.swslog"); }, {"nope.swslog"});
}

TEST(SwsLogWriter, PoleDetectionsFrameAndCorruptBlob) {
  const fs::path dir = TempDir("poles");
  {
    LogWriter w(dir / "run.swslog", SampleMetadata());
    w.AddStream("trees", MessageType::kPoleDetections, "laser");
    msgs::PoleDetections p{Time::FromSeconds(1), "laser", {{10.0, 0.5, 0.2}}};
    w.Write("trees", p);
    p.frame_id = "other";
    ExpectInputError([&] { w.Write("trees", p); }, {"trees", "frame_id 'laser'", "'other'"});
    p.frame_id = "";  // an empty frame takes the stream's
    p.stamp = Time::FromSeconds(2);
    w.Write("trees", p);
    w.Finish();
  }
  const auto trees = LogReader(dir / "run.swslog").Read<msgs::PoleDetections>("trees");
  ASSERT_EQ(trees.size(), 2u);
  EXPECT_EQ(trees[1].frame_id, "laser");
  EXPECT_EQ(trees[1].detections[0].radius_m, 0.2);
  // A detections BLOB shorter than its count says is an InputError naming the stream and row.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "run.swslog").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, "UPDATE trees SET detection_count = 2 WHERE seq = 1", nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  ExpectInputError([&] { LogReader(dir / "run.swslog").Read<msgs::PoleDetections>("trees"); },
                   {"run.swslog", "'trees'", "seq 1", "detections holds 4 values, expected 8"});
  // A log written before landmark ids holds three values a detection: its ids read back as -1.
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir / "run.swslog").c_str(), &db), SQLITE_OK);
    const char* old_row =  // 10.0, 0.5, 0.2 as little-endian float64
        "UPDATE trees SET detection_count = 1, detections = X'0000000000002440000000000000E03F9A9999999999C93F' WHERE seq = 1";
    ASSERT_EQ(sqlite3_exec(db, old_row, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  const auto old = LogReader(dir / "run.swslog").Read<msgs::PoleDetections>("trees");
  ASSERT_EQ(old[0].detections.size(), 1u);
  EXPECT_EQ(old[0].detections[0].range_m, 10.0);
  EXPECT_EQ(old[0].detections[0].radius_m, 0.2);
  EXPECT_EQ(old[0].detections[0].landmark_id, -1);
}

}  // namespace sws::io
