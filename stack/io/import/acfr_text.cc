#include "stack/io/import/acfr_text.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <charconv>
#include <cmath>
#include <fstream>

#include "stack/common/error.h"

namespace sws::io::import {
namespace fs = std::filesystem;

std::vector<TextRow> ReadTextTable(const fs::path& file, size_t columns) { return ReadTextTable(file, columns, columns); }

std::vector<TextRow> ReadTextTable(const fs::path& file, size_t min_columns, size_t max_columns) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(fmt::format("{}: no such file", file.string()));
  std::ifstream in(file);
  if (!in) throw InputError(fmt::format("{}: cannot read", file.string()));
  std::vector<TextRow> rows;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    size_t i = text.find_first_not_of(" \t\r");
    if (i == std::string::npos || text[i] == '#') continue;
    TextRow row;
    row.line = line;
    row.values.reserve(max_columns);
    const char* p = text.data() + i;
    const char* end = text.data() + text.size();
    while (p < end) {
      double v = 0.0;
      const auto [next, err] = std::from_chars(p, end, v);
      if (err != std::errc() || (next < end && *next != ' ' && *next != '\t' && *next != '\r')) {
        const char* word_end = p;
        while (word_end < end && *word_end != ' ' && *word_end != '\t' && *word_end != '\r') ++word_end;
        throw InputError(fmt::format("{}:{}: column {}: '{}' is not a number", file.string(), line,
                                     row.values.size() + 1, std::string(p, word_end)));
      }
      row.values.push_back(v);
      p = next;
      while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
    }
    const size_t expected = rows.empty() ? 0 : rows.front().values.size();  // every row as wide as the first
    if (row.values.size() < min_columns || row.values.size() > max_columns || (expected > 0 && row.values.size() != expected)) {
      const std::string wanted = expected > 0 ? fmt::format("{} (as line {})", expected, rows.front().line)
                                 : min_columns == max_columns ? fmt::format("{}", min_columns)
                                                               : fmt::format("{} to {}", min_columns, max_columns);
      throw InputError(fmt::format("{}:{}: {} columns, expected {}", file.string(), line, row.values.size(), wanted));
    }
    for (size_t c = 0; c < row.values.size(); ++c) {
      if (!std::isfinite(row.values[c])) {
        throw InputError(fmt::format("{}:{}: column {} is not finite", file.string(), line, c + 1));
      }
    }
    rows.push_back(std::move(row));
  }
  if (in.bad()) throw InputError(fmt::format("{}: read error", file.string()));
  return rows;
}

void CheckTimesIncrease(const fs::path& file, const std::vector<TextRow>& rows, bool allow_equal) {
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = rows[i - 1].values[0], b = rows[i].values[0];
    if (b < a || (!allow_equal && b == a)) {
      throw InputError(fmt::format("{}:{}: time {} s is {} the previous row's {} s (line {}); times must increase",
                                   file.string(), rows[i].line, b, b == a ? "equal to" : "earlier than", a,
                                   rows[i - 1].line));
    }
  }
}

void CheckDatasetFiles(const fs::path& dir, const std::vector<std::string>& files, const std::string& dataset) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw InputError(fmt::format("{}: no such folder (the {} dataset)", dir.string(), dataset));
  if (!fs::is_directory(dir, ec)) throw InputError(fmt::format("{}: not a folder (the {} dataset)", dir.string(), dataset));
  std::vector<std::string> missing;
  for (const std::string& f : files) {
    if (!fs::is_regular_file(dir / f, ec)) missing.push_back(f);
  }
  if (!missing.empty()) {
    throw InputError(fmt::format("{}: not the {} dataset: missing {}", dir.string(), dataset, fmt::join(missing, ", ")));
  }
}

msgs::GpsFix ToGpsFix(const LocalFix& fix, const MapFrame& frame, double sigma_horizontal_m) {
  msgs::GpsFix g;
  g.stamp = fix.stamp;
  const LatLon ll = frame.ToGeographic(fix.east_north_m);
  g.latitude_deg = ll.latitude_deg;
  g.longitude_deg = ll.longitude_deg;
  g.altitude_m = frame.origin().altitude_m;
  const double var = sigma_horizontal_m * sigma_horizontal_m;
  g.covariance_enu_m2 = Eigen::Vector3d(var, var, 100.0).asDiagonal();
  g.valid = true;
  return g;
}

nlohmann::ordered_json UteGeometry::Json() const {
  return {{"wheelbase_m", wheelbase_m},
          {"encoder_offset_m", encoder_offset_m},
          {"laser_a_m", laser_a_m},
          {"laser_b_m", laser_b_m}};
}

nlohmann::ordered_json ImportSummary::Json() const {
  nlohmann::ordered_json streams = nlohmann::ordered_json::object();
  for (const auto& [name, count] : stream_counts) streams[name] = count;
  return {{"out", out.string()}, {"streams", streams}, {"duration_s", end_s - start_s}, {"start_s", start_s},
          {"end_s", end_s}};
}

nlohmann::ordered_json OriginJson(const GeoOrigin& origin) {
  return {{"latitude_deg", origin.latitude_deg},
          {"longitude_deg", origin.longitude_deg},
          {"altitude_m", origin.altitude_m}};
}

}  // namespace sws::io::import
