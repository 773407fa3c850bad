// Clips of a run: replays a .swslog in MuJoCo (the robot posed from the logged ground truth, the
// pedestrians from the world), renders off-screen and pipes the frames to ffmpeg (H.264 MP4).
// Optional overlay: the lidar hits of each frame's latest scans, drawn where they landed.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace sws::sim {

struct ClipOptions {
  std::filesystem::path log;
  std::filesystem::path out;
  std::string camera = "chase";  // "chase" (behind the robot) or "top" (above it, north up)
  std::string overlay = "none";  // "none" or "lidar"
  int width = 640;
  int height = 480;
  double fps = 30.0;
  double start_s = 0.0;     // clip start, from the log's start
  double duration_s = 0.0;  // 0: to the end of the log
};

struct ClipResult {
  int frames = 0;
  double video_s = 0.0;
  double wall_s = 0.0;
  double render_fps = 0.0;  // frames rendered and encoded per wall-clock second
};

// Throws InputError for a bad log, option, or when ffmpeg is missing or fails; the MP4 appears
// only when complete. `progress` gets (frames done, frames total).
ClipResult RenderClip(const ClipOptions& options, const std::function<void(double, double)>& progress = {});

}  // namespace sws::sim
