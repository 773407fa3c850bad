// LogWriter: records a run into a .swslog file (schema: docs/log-format.md).
//
//   LogWriter log("out/run.swslog", {.world = "lehigh_loop", .robot = "wheelchair", .seed = 7,
//                                     .created_by = "sws sim record"});
//   log.AddStream("lidar_front", MessageType::kLaserScan, "lidar_front");
//   log.AddStream("ground_truth", MessageType::kPoseStamped, "map", "base_link");
//   log.Write("lidar_front", scan);  // ... in time order within each stream
//   log.Finish();                    // only now does out/run.swslog exist
//
// The log is written to "<path>.partial" and renamed to `path` only by Finish(), after the last
// commit, so an interrupted run never leaves a file that looks complete; destroying a writer that
// was not finished removes the partial file. The same sequence of calls gives a byte-identical
// file: nothing in it depends on the wall clock, the process or the machine (store a wall-clock
// time yourself with SetMetadata if you want one).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "stack/common/time.h"
#include "stack/io/swslog.h"

namespace sws::io {

// Metadata every log carries (the `metadata` table; schema_version is added by the writer).
struct LogMetadata {
  std::string world;             // world name, or the dataset's name for imported real data
  std::string robot;             // robot description ("wheelchair", "trike") or real platform
  uint64_t seed = 0;             // scenario seed (0 for real data)
  std::string clock = "sim";     // what t_ns counts from: "sim" (start of the run) or "unix" (epoch, UTC)
  std::string software_version;  // empty: this build's sws version
  std::string created_by;        // what wrote the log, e.g. "sws sim record", "sws import acfr"
  nlohmann::ordered_json sensor_configs = nlohmann::ordered_json::object();  // by stream name
  std::map<std::string, std::string> extra;  // further keys; must not reuse the keys above
};

struct LogWriterOptions {
  // A transaction is committed after this many messages or this much data time, whichever
  // comes first (both deterministic: no wall clock).
  int64_t messages_per_transaction = 2000;
  Duration time_per_transaction = Duration::Seconds(1.0);
  // SQLite page size in bytes (a power of two, 512..65536). Large pages keep scans inline.
  int page_size = 65536;
  // fsync the file (and its folder) before and after the final rename.
  bool sync_on_finish = true;
};

class LogWriter {
 public:
  // Creates "<path>.partial" (replacing a stale one). Throws InputError naming the file when its
  // folder is missing or not writable, when a metadata key is reserved, or clock is neither
  // "sim" nor "unix".
  LogWriter(std::filesystem::path path, LogMetadata metadata, LogWriterOptions options = {});
  // Unfinished: closes and removes the partial file.
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  // Declares a stream (its table). `frame_id` is the frame of every message in it (the parent
  // frame for PoseStamped, whose child frame is `child_frame_id`); for types without a frame
  // field it names the sensor or body (e.g. "base_link" for cmd_vel). Throws InputError for an
  // invalid name (IsValidStreamName), a name already declared, or an empty frame_id.
  void AddStream(std::string_view name, MessageType type, std::string_view frame_id,
                 std::string_view child_frame_id = "");
  bool HasStream(std::string_view name) const;

  // Appends a message to a declared stream. Throws InputError when the stream is unknown or of
  // another type, the message's frame (if it has one and it is not empty) differs from the
  // stream's, its stamp is earlier than the stream's previous one, or an array's size disagrees
  // with the message's own counts (DepthImage width x height, intensities vs. ranges/points).
  void Write(std::string_view stream, const msgs::LaserScan& m);
  void Write(std::string_view stream, const msgs::PointCloud& m);
  void Write(std::string_view stream, const msgs::DepthImage& m);
  void Write(std::string_view stream, const msgs::WheelTicks& m);
  void Write(std::string_view stream, const msgs::Imu& m);
  void Write(std::string_view stream, const msgs::GpsFix& m);
  void Write(std::string_view stream, const msgs::ServoAngle& m);
  void Write(std::string_view stream, const msgs::VelocityCommand& m);
  void Write(std::string_view stream, const msgs::PoseStamped& m);
  void Write(std::string_view stream, const msgs::SpeedSteering& m);
  void Write(std::string_view stream, const msgs::PoleDetections& m);
  void Write(std::string_view stream, const LogMessage& m);

  // Adds or replaces a metadata key (not schema_version) before Finish.
  void SetMetadata(const std::string& key, const std::string& value);

  // Commits the last messages, writes the metadata and stream tables and the time indexes,
  // closes the file and renames it to its final path. Throws InputError on failure (the partial
  // file is then removed when the writer is destroyed).
  void Finish();
  // Finish() into `path` instead of the writer's own: a recording that did not reach its end
  // keeps what it has under a name that says so.
  void FinishAs(const std::filesystem::path& path);

  bool finished() const;
  const std::filesystem::path& path() const;          // final path
  const std::filesystem::path& partial_path() const;  // "<path>.partial" while writing
  int64_t message_count() const;                      // over all streams
  int64_t payload_bytes() const;                      // bytes of array BLOBs written so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sws::io
