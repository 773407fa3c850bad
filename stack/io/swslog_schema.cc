#include "stack/io/swslog_schema.h"

#include <fmt/format.h>
#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <cstring>
#include <type_traits>

#include "stack/common/error.h"

namespace sws::io {

namespace {

constexpr std::array<std::string_view, 11> kTypeNames = {
    "LaserScan",   "PointCloud",    "DepthImage",     "WheelTicks", "Imu", "GpsFix", "ServoAngle", "VelocityCommand",
    "PoseStamped", "SpeedSteering", "PoleDetections"};
static_assert(kTypeNames.size() == std::variant_size_v<LogMessage>);

}  // namespace

std::string_view MessageTypeName(MessageType type) { return kTypeNames.at(static_cast<size_t>(type)); }

std::optional<MessageType> ParseMessageType(std::string_view name) {
  for (size_t i = 0; i < kTypeNames.size(); ++i) {
    if (kTypeNames[i] == name) return static_cast<MessageType>(i);
  }
  return std::nullopt;
}

Time StampOf(const LogMessage& m) {
  return std::visit([](const auto& msg) { return msg.stamp; }, m);
}

bool IsValidStreamName(std::string_view name) {
  if (name.empty() || name.size() > 63) return false;
  if (!(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  if (name.find("__") != std::string_view::npos) return false;
  if (name == "metadata" || name == "streams" || name.starts_with("sqlite_")) return false;
  if (sqlite3_keyword_check(name.data(), static_cast<int>(name.size()))) return false;
  return true;
}

namespace schema {

namespace {

using sqlite::Statement;

const std::vector<Column> kLaserScan = {
    {"angle_min_rad", "REAL"}, {"angle_increment_rad", "REAL"}, {"time_increment_ns", "INTEGER"},
    {"range_min_m", "REAL"},   {"range_max_m", "REAL"},         {"beam_count", "INTEGER"},
    {"ranges_m", "BLOB"},      {"intensities", "BLOB"}};
const std::vector<Column> kPointCloud = {
    {"point_count", "INTEGER"}, {"scan_count", "INTEGER"}, {"points_m", "BLOB"}, {"intensities", "BLOB"}};
const std::vector<Column> kDepthImage = {{"width", "INTEGER"},         {"height", "INTEGER"},
                                         {"horizontal_fov_rad", "REAL"}, {"vertical_fov_rad", "REAL"},
                                         {"range_m", "BLOB"}};
const std::vector<Column> kWheelTicks = {
    {"left_ticks", "INTEGER"}, {"right_ticks", "INTEGER"}, {"ticks_per_revolution", "INTEGER"}};
const std::vector<Column> kImu = {{"angular_velocity_x_radps", "REAL"},
                                  {"angular_velocity_y_radps", "REAL"},
                                  {"angular_velocity_z_radps", "REAL"},
                                  {"linear_acceleration_x_mps2", "REAL"},
                                  {"linear_acceleration_y_mps2", "REAL"},
                                  {"linear_acceleration_z_mps2", "REAL"},
                                  {"has_orientation", "INTEGER"},
                                  {"orientation_w", "REAL"},
                                  {"orientation_x", "REAL"},
                                  {"orientation_y", "REAL"},
                                  {"orientation_z", "REAL"},
                                  {"orientation_sigma_roll_rad", "REAL"},
                                  {"orientation_sigma_pitch_rad", "REAL"},
                                  {"orientation_sigma_yaw_rad", "REAL"}};
const std::vector<Column> kGpsFix = {{"latitude_deg", "REAL"}, {"longitude_deg", "REAL"}, {"altitude_m", "REAL"},
                                     {"cov_ee_m2", "REAL"},    {"cov_en_m2", "REAL"},     {"cov_eu_m2", "REAL"},
                                     {"cov_ne_m2", "REAL"},    {"cov_nn_m2", "REAL"},     {"cov_nu_m2", "REAL"},
                                     {"cov_ue_m2", "REAL"},    {"cov_un_m2", "REAL"},     {"cov_uu_m2", "REAL"},
                                     {"valid", "INTEGER"}};
const std::vector<Column> kServoAngle = {{"angle_rad", "REAL"}};
const std::vector<Column> kVelocityCommand = {{"linear_mps", "REAL"}, {"angular_radps", "REAL"}};
const std::vector<Column> kPoseStamped = {{"x_m", "REAL"},
                                          {"y_m", "REAL"},
                                          {"z_m", "REAL"},
                                          {"qw", "REAL"},
                                          {"qx", "REAL"},
                                          {"qy", "REAL"},
                                          {"qz", "REAL"},
                                          {"yaw_rad", "REAL"},
                                          {"linear_velocity_x_mps", "REAL"},
                                          {"linear_velocity_y_mps", "REAL"},
                                          {"linear_velocity_z_mps", "REAL"},
                                          {"angular_velocity_x_radps", "REAL"},
                                          {"angular_velocity_y_radps", "REAL"},
                                          {"angular_velocity_z_radps", "REAL"}};
const std::vector<Column> kSpeedSteering = {{"speed_mps", "REAL"}, {"steering_rad", "REAL"}};
// detections: 4n float64 (range_m, bearing_rad, radius_m, landmark_id per pole), so values read
// back exactly; logs written before landmark ids hold 3n (the ids read back as -1).
const std::vector<Column> kPoleDetections = {{"detection_count", "INTEGER"}, {"detections", "BLOB"}};

// Little-endian float32 arrays. On a little-endian host the message's own storage is bound.
size_t BindFloats(Statement& s, int i, const float* data, size_t n, BindScratch& scratch) {
  if constexpr (std::endian::native == std::endian::little) {
    s.BindBlob(i, data, n * sizeof(float));
  } else {
    std::vector<float>& buf = scratch.buffers.emplace_back(n);
    for (size_t k = 0; k < n; ++k) {
      uint32_t u;
      std::memcpy(&u, data + k, 4);
      u = ((u & 0xFFu) << 24) | ((u & 0xFF00u) << 8) | ((u >> 8) & 0xFF00u) | (u >> 24);
      std::memcpy(&buf[k], &u, 4);
    }
    s.BindBlob(i, buf.data(), n * sizeof(float));
  }
  return n * sizeof(float);
}

// Little-endian float64 arrays, as BindFloats.
size_t BindDoubles(Statement& s, int i, const double* data, size_t n, BindScratch& scratch) {
  if constexpr (std::endian::native == std::endian::little) {
    s.BindBlob(i, data, n * sizeof(double));
  } else {
    std::vector<double>& buf = scratch.double_buffers.emplace_back(n);
    for (size_t k = 0; k < n; ++k) {
      uint64_t u;
      std::memcpy(&u, data + k, 8);
      u = __builtin_bswap64(u);
      std::memcpy(&buf[k], &u, 8);
    }
    s.BindBlob(i, buf.data(), n * sizeof(double));
  }
  return n * sizeof(double);
}

[[noreturn]] void FailRow(const Statement& s, const RowContext& where, const std::string& what) {
  throw InputError(fmt::format("{}: stream '{}', row seq {}: {}", where.file, where.stream, s.Int(0), what));
}

// Reads a float32 BLOB of exactly `expected` values (any count when expected < 0).
std::vector<float> ReadFloats(const Statement& s, int col, int64_t expected, const RowContext& where,
                              std::string_view column) {
  if (s.IsNull(col)) FailRow(s, where, fmt::format("{} is NULL", column));
  const std::string_view blob = s.Blob(col);
  if (blob.size() % sizeof(float) != 0) {
    FailRow(s, where, fmt::format("{} has {} bytes, not a whole number of float32", column, blob.size()));
  }
  const size_t n = blob.size() / sizeof(float);
  if (expected >= 0 && static_cast<int64_t>(n) != expected) {
    FailRow(s, where, fmt::format("{} holds {} values, expected {}", column, n, expected));
  }
  std::vector<float> out(n);
  if (n > 0) std::memcpy(out.data(), blob.data(), blob.size());
  if constexpr (std::endian::native != std::endian::little) {
    for (float& f : out) {
      uint32_t u;
      std::memcpy(&u, &f, 4);
      u = ((u & 0xFFu) << 24) | ((u & 0xFF00u) << 8) | ((u >> 8) & 0xFF00u) | (u >> 24);
      std::memcpy(&f, &u, 4);
    }
  }
  return out;
}

// Reads a float64 BLOB of exactly `expected` values (any count when expected < 0).
std::vector<double> ReadDoubles(const Statement& s, int col, int64_t expected, const RowContext& where,
                                std::string_view column) {
  if (s.IsNull(col)) FailRow(s, where, fmt::format("{} is NULL", column));
  const std::string_view blob = s.Blob(col);
  if (blob.size() % sizeof(double) != 0) {
    FailRow(s, where, fmt::format("{} has {} bytes, not a whole number of float64", column, blob.size()));
  }
  const size_t n = blob.size() / sizeof(double);
  if (expected >= 0 && static_cast<int64_t>(n) != expected) {
    FailRow(s, where, fmt::format("{} holds {} values, expected {}", column, n, expected));
  }
  std::vector<double> out(n);
  if (n > 0) std::memcpy(out.data(), blob.data(), blob.size());
  if constexpr (std::endian::native != std::endian::little) {
    for (double& d : out) {
      uint64_t u;
      std::memcpy(&u, &d, 8);
      u = __builtin_bswap64(u);
      std::memcpy(&d, &u, 8);
    }
  }
  return out;
}

// Intensities: empty, or one per beam or point.
std::vector<float> ReadIntensities(const Statement& s, int col, int64_t n, const RowContext& where) {
  std::vector<float> v = ReadFloats(s, col, -1, where, "intensities");
  if (!v.empty() && static_cast<int64_t>(v.size()) != n) {
    FailRow(s, where, fmt::format("intensities holds {} values, expected 0 or {}", v.size(), n));
  }
  return v;
}

int64_t Count(const Statement& s, int col, const RowContext& where, std::string_view column) {
  const int64_t n = s.Int(col);
  if (n < 0 || n > (int64_t{1} << 31)) FailRow(s, where, fmt::format("{} = {} is out of range", column, n));
  return n;
}

void BindVec3(Statement& s, int i, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) s.BindDouble(i + k, v[k]);
}
Eigen::Vector3d ReadVec3(const Statement& s, int col) { return {s.Double(col), s.Double(col + 1), s.Double(col + 2)}; }


}  // namespace

const std::vector<Column>& ColumnsOf(MessageType type) {
  switch (type) {
    case MessageType::kLaserScan: return kLaserScan;
    case MessageType::kPointCloud: return kPointCloud;
    case MessageType::kDepthImage: return kDepthImage;
    case MessageType::kWheelTicks: return kWheelTicks;
    case MessageType::kImu: return kImu;
    case MessageType::kGpsFix: return kGpsFix;
    case MessageType::kServoAngle: return kServoAngle;
    case MessageType::kVelocityCommand: return kVelocityCommand;
    case MessageType::kPoseStamped: return kPoseStamped;
    case MessageType::kSpeedSteering: return kSpeedSteering;
    case MessageType::kPoleDetections: return kPoleDetections;
  }
  SWS_CHECK(false, "unknown message type");
}

std::string CreateTableSql(std::string_view name, MessageType type) {
  std::string sql = fmt::format("CREATE TABLE {} (seq INTEGER PRIMARY KEY, t_ns INTEGER NOT NULL", sqlite::Quote(name));
  for (const Column& c : ColumnsOf(type)) {
    // REAL columns may hold NULL (SQLite stores NaN as NULL); the others never do.
    sql += fmt::format(", {} {}{}", c.name, c.sql_type, c.sql_type == "REAL" ? "" : " NOT NULL");
  }
  return sql + ")";
}

std::string CreateIndexSql(std::string_view name) {
  return fmt::format("CREATE INDEX {} ON {} (t_ns)", sqlite::Quote(std::string(name) + "__t_ns"), sqlite::Quote(name));
}

std::string InsertSql(std::string_view name, MessageType type) {
  std::string cols = "seq, t_ns", params = "?, ?";
  for (const Column& c : ColumnsOf(type)) {
    cols += fmt::format(", {}", c.name);
    params += ", ?";
  }
  return fmt::format("INSERT INTO {} ({}) VALUES ({})", sqlite::Quote(name), cols, params);
}

std::string SelectSql(std::string_view name, MessageType type) {
  std::string cols = "seq, t_ns";
  for (const Column& c : ColumnsOf(type)) cols += fmt::format(", {}", c.name);
  return fmt::format("SELECT {} FROM {} WHERE seq >= ?1 AND seq < ?2 ORDER BY seq", cols, sqlite::Quote(name));
}

// ---- Bind: parameter 2 onwards, in ColumnsOf order.

size_t Bind(Statement& s, const msgs::LaserScan& m, BindScratch& scratch) {
  s.BindDouble(2, m.angle_min_rad);
  s.BindDouble(3, m.angle_increment_rad);
  s.BindInt(4, m.time_increment.nanoseconds());
  s.BindDouble(5, m.range_min_m);
  s.BindDouble(6, m.range_max_m);
  s.BindInt(7, static_cast<int64_t>(m.ranges_m.size()));
  return BindFloats(s, 8, m.ranges_m.data(), m.ranges_m.size(), scratch) +
         BindFloats(s, 9, m.intensities.data(), m.intensities.size(), scratch);
}

size_t Bind(Statement& s, const msgs::PointCloud& m, BindScratch& scratch) {
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f must be three packed floats");
  s.BindInt(2, static_cast<int64_t>(m.points_m.size()));
  s.BindInt(3, m.scan_count);
  return BindFloats(s, 4, m.points_m.empty() ? nullptr : m.points_m.data()->data(), 3 * m.points_m.size(), scratch) +
         BindFloats(s, 5, m.intensities.data(), m.intensities.size(), scratch);
}

size_t Bind(Statement& s, const msgs::DepthImage& m, BindScratch& scratch) {
  s.BindInt(2, m.width);
  s.BindInt(3, m.height);
  s.BindDouble(4, m.horizontal_fov_rad);
  s.BindDouble(5, m.vertical_fov_rad);
  return BindFloats(s, 6, m.range_m.data(), m.range_m.size(), scratch);
}

size_t Bind(Statement& s, const msgs::WheelTicks& m, BindScratch&) {
  s.BindInt(2, m.left_ticks);
  s.BindInt(3, m.right_ticks);
  s.BindInt(4, m.ticks_per_revolution);
  return 0;
}

size_t Bind(Statement& s, const msgs::Imu& m, BindScratch&) {
  BindVec3(s, 2, m.angular_velocity_radps);
  BindVec3(s, 5, m.linear_acceleration_mps2);
  s.BindInt(8, m.has_orientation ? 1 : 0);
  s.BindDouble(9, m.orientation.w());
  s.BindDouble(10, m.orientation.x());
  s.BindDouble(11, m.orientation.y());
  s.BindDouble(12, m.orientation.z());
  BindVec3(s, 13, m.orientation_sigma_rad);
  return 0;
}

size_t Bind(Statement& s, const msgs::GpsFix& m, BindScratch&) {
  s.BindDouble(2, m.latitude_deg);
  s.BindDouble(3, m.longitude_deg);
  s.BindDouble(4, m.altitude_m);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.BindDouble(5 + 3 * r + c, m.covariance_enu_m2(r, c));
  }
  s.BindInt(14, m.valid ? 1 : 0);
  return 0;
}

size_t Bind(Statement& s, const msgs::ServoAngle& m, BindScratch&) {
  s.BindDouble(2, m.angle_rad);
  return 0;
}

size_t Bind(Statement& s, const msgs::VelocityCommand& m, BindScratch&) {
  s.BindDouble(2, m.linear_mps);
  s.BindDouble(3, m.angular_radps);
  return 0;
}

size_t Bind(Statement& s, const msgs::PoseStamped& m, BindScratch&) {
  const Rigid3d& p = m.parent_from_child;
  BindVec3(s, 2, p.translation());
  s.BindDouble(5, p.rotation().w());
  s.BindDouble(6, p.rotation().x());
  s.BindDouble(7, p.rotation().y());
  s.BindDouble(8, p.rotation().z());
  s.BindDouble(9, p.Yaw());
  BindVec3(s, 10, m.linear_velocity_mps);
  BindVec3(s, 13, m.angular_velocity_radps);
  return 0;
}

size_t Bind(Statement& s, const msgs::SpeedSteering& m, BindScratch&) {
  s.BindDouble(2, m.speed_mps);
  s.BindDouble(3, m.steering_rad);
  return 0;
}

size_t Bind(Statement& s, const msgs::PoleDetections& m, BindScratch& scratch) {
  s.BindInt(2, static_cast<int64_t>(m.detections.size()));
  std::vector<double>& v = scratch.double_buffers.emplace_back();
  v.reserve(4 * m.detections.size());
  for (const msgs::PoleDetection& d : m.detections)
    v.insert(v.end(), {d.range_m, d.bearing_rad, d.radius_m, static_cast<double>(d.landmark_id)});
  return BindDoubles(s, 3, v.data(), v.size(), scratch);
}

// ---- Decode: column 0 is seq, 1 is t_ns, then ColumnsOf order.

LogMessage Decode(const Statement& s, MessageType type, const RowContext& where) {
  const Time stamp = Time::FromNanoseconds(s.Int(1));
  switch (type) {
    case MessageType::kLaserScan: {
      msgs::LaserScan m;
      m.stamp = stamp;
      m.frame_id = where.frame_id;
      m.angle_min_rad = s.Double(2);
      m.angle_increment_rad = s.Double(3);
      m.time_increment = Duration::Nanoseconds(s.Int(4));
      m.range_min_m = s.Double(5);
      m.range_max_m = s.Double(6);
      const int64_t n = Count(s, 7, where, "beam_count");
      m.ranges_m = ReadFloats(s, 8, n, where, "ranges_m");
      m.intensities = ReadIntensities(s, 9, n, where);
      return m;
    }
    case MessageType::kPointCloud: {
      msgs::PointCloud m;
      m.stamp = stamp;
      m.frame_id = where.frame_id;
      const int64_t n = Count(s, 2, where, "point_count");
      m.scan_count = static_cast<int>(s.Int(3));
      const std::vector<float> xyz = ReadFloats(s, 4, 3 * n, where, "points_m");
      m.points_m.resize(static_cast<size_t>(n));
      for (size_t i = 0; i < m.points_m.size(); ++i) m.points_m[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      m.intensities = ReadIntensities(s, 5, n, where);
      return m;
    }
    case MessageType::kDepthImage: {
      msgs::DepthImage m;
      m.stamp = stamp;
      m.frame_id = where.frame_id;
      const int64_t w = Count(s, 2, where, "width");
      const int64_t h = Count(s, 3, where, "height");
      m.width = static_cast<int>(w);
      m.height = static_cast<int>(h);
      m.horizontal_fov_rad = s.Double(4);
      m.vertical_fov_rad = s.Double(5);
      m.range_m = ReadFloats(s, 6, w * h, where, "range_m");
      return m;
    }
    case MessageType::kWheelTicks: {
      msgs::WheelTicks m;
      m.stamp = stamp;
      m.left_ticks = s.Int(2);
      m.right_ticks = s.Int(3);
      m.ticks_per_revolution = static_cast<int32_t>(s.Int(4));
      return m;
    }
    case MessageType::kImu: {
      msgs::Imu m;
      m.stamp = stamp;
      m.frame_id = where.frame_id;
      m.angular_velocity_radps = ReadVec3(s, 2);
      m.linear_acceleration_mps2 = ReadVec3(s, 5);
      m.has_orientation = s.Int(8) != 0;
      m.orientation = Eigen::Quaterniond(s.Double(9), s.Double(10), s.Double(11), s.Double(12));
      m.orientation_sigma_rad = ReadVec3(s, 13);
      return m;
    }
    case MessageType::kGpsFix: {
      msgs::GpsFix m;
      m.stamp = stamp;
      m.latitude_deg = s.Double(2);
      m.longitude_deg = s.Double(3);
      m.altitude_m = s.Double(4);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m.covariance_enu_m2(r, c) = s.Double(5 + 3 * r + c);
      }
      m.valid = s.Int(14) != 0;
      return m;
    }
    case MessageType::kServoAngle: {
      msgs::ServoAngle m;
      m.stamp = stamp;
      m.angle_rad = s.Double(2);
      return m;
    }
    case MessageType::kVelocityCommand: {
      msgs::VelocityCommand m;
      m.stamp = stamp;
      m.linear_mps = s.Double(2);
      m.angular_radps = s.Double(3);
      return m;
    }
    case MessageType::kPoseStamped: {
      msgs::PoseStamped m;
      m.stamp = stamp;
      m.parent_frame = where.frame_id;
      m.child_frame = where.child_frame_id;
      m.parent_from_child =
          Rigid3d(ReadVec3(s, 2), Eigen::Quaterniond(s.Double(5), s.Double(6), s.Double(7), s.Double(8)));
      // column 9, yaw_rad, is derived (for sqlite3 users) and not read back.
      m.linear_velocity_mps = ReadVec3(s, 10);
      m.angular_velocity_radps = ReadVec3(s, 13);
      return m;
    }
    case MessageType::kSpeedSteering: {
      msgs::SpeedSteering m;
      m.stamp = stamp;
      m.speed_mps = s.Double(2);
      m.steering_rad = s.Double(3);
      return m;
    }
    case MessageType::kPoleDetections: {
      msgs::PoleDetections m;
      m.stamp = stamp;
      m.frame_id = where.frame_id;
      const int64_t n = Count(s, 2, where, "detection_count");
      const std::vector<double> v = ReadDoubles(s, 3, -1, where, "detections");
      const size_t stride = n > 0 && v.size() == 3 * static_cast<size_t>(n) ? 3 : 4;
      if (v.size() != stride * static_cast<size_t>(n))
        FailRow(s, where, fmt::format("detections holds {} values, expected {} (4 per detection)", v.size(), 4 * n));
      m.detections.resize(static_cast<size_t>(n));
      for (size_t i = 0; i < m.detections.size(); ++i) {
        const double* d = &v[stride * i];
        m.detections[i] = {d[0], d[1], d[2], stride == 4 ? static_cast<int>(d[3]) : -1};
      }
      return m;
    }
  }
  SWS_CHECK(false, "unknown message type");
}

}  // namespace schema
}  // namespace sws::io
