// What the ACFR importers (Car Park, Victoria Park) share: the whitespace-separated text tables
// of the datasets' text/ conversions, the Ute's geometry, and writing an import into a .swslog.
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stack/common/map_frame.h"
#include "stack/common/time.h"
#include "stack/msgs/gps_fix.h"

namespace sws::io::import {

// One data row of a text table and where it came from.
struct TextRow {
  int line = 0;                // 1-based line number in the file
  std::vector<double> values;  // exactly the table's column count
};

// Reads a whitespace-separated numeric table: blank lines and lines starting with '#' are
// skipped; every other line must hold exactly `columns` numbers. Throws InputError "FILE: no such
// file" for a missing file and "FILE:LINE: ..." for a malformed row.
std::vector<TextRow> ReadTextTable(const std::filesystem::path& file, size_t columns);
// The same with optional trailing columns: every row has the first row's count, within
// [min_columns, max_columns].
std::vector<TextRow> ReadTextTable(const std::filesystem::path& file, size_t min_columns, size_t max_columns);

// Throws InputError "FILE:LINE: ..." unless column 0 (time, s) of consecutive rows increases
// (strictly, or non-strictly when `allow_equal`).
void CheckTimesIncrease(const std::filesystem::path& file, const std::vector<TextRow>& rows, bool allow_equal);

// Throws InputError naming the folder when it is missing, and each missing file (all of them at
// once, relative to the folder) when any of `files` is absent.
void CheckDatasetFiles(const std::filesystem::path& dir, const std::vector<std::string>& files,
                       const std::string& dataset);

// Seconds on a dataset's own clock to Time (rounded to the nanosecond).
inline Time DatasetTime(double t_s) { return Time::FromSeconds(t_s); }

// The ACFR Ute (both sets' SOURCE.md): wheelbase, encoder offset, laser mount.
struct UteGeometry {
  double wheelbase_m = 2.83;       // L
  double encoder_offset_m = 0.76;  // H: rear-left encoder wheel, left of the axle centre
  double laser_a_m = 3.78;         // laser ahead of the rear axle
  double laser_b_m = 0.50;         // laser left of the centreline
  nlohmann::ordered_json Json() const;
};

// A position on the dataset's local east/north plane, as its GPS and survey give it.
struct LocalFix {
  Time stamp;
  Eigen::Vector2d east_north_m = Eigen::Vector2d::Zero();
  int line = 0;  // source line, for messages
};

// A local east/north fix as a GpsFix: placed on the globe by `frame` (local = map frame), with
// covariance diag(sigma_h^2, sigma_h^2, (10 m)^2) (the sets record no height); always valid.
msgs::GpsFix ToGpsFix(const LocalFix& fix, const MapFrame& frame, double sigma_horizontal_m);

// How many messages each stream got, and the span of the data; what `sws import` prints.
struct ImportSummary {
  std::filesystem::path out;
  std::map<std::string, int64_t> stream_counts;
  double start_s = 0.0;
  double end_s = 0.0;
  // Records a stream's count and widens [start_s, end_s] by its first and last stamp.
  template <class Messages>
  void Add(const std::string& stream, const Messages& messages) {
    stream_counts[stream] = static_cast<int64_t>(messages.size());
    if (messages.empty()) return;
    const double a = messages.front().stamp.seconds(), b = messages.back().stamp.seconds();
    if (empty_) {
      start_s = a;
      end_s = b;
      empty_ = false;
    } else {
      start_s = std::min(start_s, a);
      end_s = std::max(end_s, b);
    }
  }
  nlohmann::ordered_json Json() const;  // {"out", "streams": {name: count}, "duration_s", "start_s", "end_s"}

 private:
  bool empty_ = true;
};

// {"latitude_deg", "longitude_deg", "altitude_m"}: the metadata key map_origin.
nlohmann::ordered_json OriginJson(const GeoOrigin& origin);

}  // namespace sws::io::import
