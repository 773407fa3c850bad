// A map build and the log's ground truth (simulated logs), outside the stack, which never reads
// it: the true track to build on (pose_source: ground_truth), and the build's poses scored
// against it (map.json's pose_rmse_m and its kin, docs/map-files.md).
#pragma once

#include "stack/io/swslog_reader.h"
#include "stack/mapping/map_builder.h"

namespace sws::scenarios {

// xy errors, RMS and max (m); -1 where there is nothing to compare (no ground truth, no anchor
// fixes, no refined trajectory).
struct MapPoseErrors {
  double rmse_m = -1.0, max_m = -1.0;                    // the poses before the anchor fixes
  double anchored_rmse_m = -1.0, anchored_max_m = -1.0;  // after them
  double refined_rmse_m = -1.0, refined_max_m = -1.0;    // the refinement's trajectory
};

// The log's ground_truth stream as a pose track. Throws InputError when the log has none.
mapping::PoseTrack GroundTruthPoseTrack(const io::LogReader& log, const mapping::TrikeStreams& streams = {});

MapPoseErrors ScoreMapPoses(const io::LogReader& log, const mapping::MapBuildResult& build);

}  // namespace sws::scenarios
