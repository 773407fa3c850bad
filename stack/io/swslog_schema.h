// The table layout of schema version 1, one place for writer and reader (internal to stack_log):
// per message type its columns, and how a message binds to and decodes from a row.
// docs/log-format.md describes the same tables for people; keep the two in step.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "stack/io/swslog.h"
#include "stack/io/swslog_sqlite.h"

namespace sws::io::schema {

struct Column {
  std::string_view name;
  std::string_view sql_type;  // "INTEGER", "REAL", "BLOB"
};

// Columns of a stream table after the two that every one starts with: seq, t_ns.
const std::vector<Column>& ColumnsOf(MessageType type);

// DDL and statements for a stream table `name` of `type` (name already validated).
std::string CreateTableSql(std::string_view name, MessageType type);
std::string CreateIndexSql(std::string_view name);
std::string InsertSql(std::string_view name, MessageType type);
// SELECT seq, t_ns, <columns> ... WHERE seq >= ?1 AND seq < ?2 ORDER BY seq.
std::string SelectSql(std::string_view name, MessageType type);

// Scratch space for byte-swapped arrays on big-endian hosts (unused on little-endian ones); it
// must live until the statement has been stepped.
struct BindScratch {
  std::vector<std::vector<float>> buffers;
  std::vector<std::vector<double>> double_buffers;
};

// Binds parameters 2.. of an InsertSql statement (the caller binds seq and t_ns). Returns the
// number of array bytes bound.
size_t Bind(sqlite::Statement& s, const msgs::LaserScan& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::PointCloud& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::DepthImage& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::WheelTicks& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::Imu& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::GpsFix& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::ServoAngle& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::VelocityCommand& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::PoseStamped& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::SpeedSteering& m, BindScratch& scratch);
size_t Bind(sqlite::Statement& s, const msgs::PoleDetections& m, BindScratch& scratch);

// Where a row comes from, for error messages and for the frames a row does not store.
struct RowContext {
  std::string_view file;
  std::string_view stream;
  std::string_view frame_id;
  std::string_view child_frame_id;
};

// Decodes the current row of a SelectSql statement. Throws InputError naming file, stream and
// seq for an array whose size disagrees with its counts.
LogMessage Decode(const sqlite::Statement& s, MessageType type, const RowContext& where);

}  // namespace sws::io::schema
