// The ray-casting benchmark: MuJoCo's mj_ray against RayCaster on the same rays, in one run, on one
// thread, with every answer compared. `raycast_benchmark` (bench/) and the sws CLI call it.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "worlds/world.h"

namespace sws::sim {

struct Ray {
  mjtNum pnt[3];
  mjtNum vec[3];
};

// A Hokuyo UTM-30LX on a nodding mount, carried along the world's sidewalk loop.
struct LoopScanOptions {
  double pose_spacing_m = 1.0;         // one scan every this much arc length along the loop
  double height_m = 0.9;               // scan origin above the sidewalk surface
  int beams = 1081;                    // UTM-30LX: 1081 beams ...
  double field_of_view_rad = 4.71238898038469;  // ... over 270 deg, centred on the heading
  double tilt_amplitude_rad = 0.08726646259971647;  // nodding: +-5 deg pitch of the scan plane ...
  int tilt_period_poses = 12;          // ... a sine over this many consecutive poses
};

// One scan (`beams` unit-length rays from one origin, consecutive in the result) per pose along
// world.loop; the pose at arc length s is at LoopPoint(s), heading LoopTangent(s), height
// SurfaceElevation + height_m, pitched (nose down positive) by the nodding angle of its index.
std::vector<Ray> LoopScanRays(const worlds::World& world, const LoopScanOptions& options = {});

struct RaycastBenchmarkOptions {
  // Ground, landmarks, structure, pedestrians (docs/world-files.md), as the simulated lidars use.
  std::array<mjtByte, mjNGROUP> geomgroup = {1, 1, 1, 1, 0, 0};
  mjtByte flg_static = 1;
  int bodyexclude = -1;
  double tolerance = 1e-6;     // a distance difference above this is a mismatch
  double min_fast_seconds = 0.5;  // the fast caster repeats the rays until it has run this long
};

struct RaycastBenchmarkResult {
  int64_t rays = 0;
  int64_t hits = 0;        // rays mj_ray reports a hit for
  int64_t mismatches = 0;  // different geom id, or |distance difference| > tolerance
  int64_t first_mismatch = -1;  // index of the first mismatching ray, -1 when none
  int ngeom = 0;
  // Times are CPU time of the calling thread (CLOCK_THREAD_CPUTIME_ID).
  double build_ms = 0;     // RayCaster construction (tree builds)
  double mj_ray_seconds = 0;
  double fast_seconds = 0;  // per pass over the rays
  double mj_ray_mrays_per_s = 0;
  double fast_mrays_per_s = 0;
  double speedup = 0;       // fast_mrays_per_s / mj_ray_mrays_per_s
};

// Runs mj_forward on `d` (so both see the same poses), builds a RayCaster, then casts every ray
// with mj_ray and with RayCaster::Cast on the calling thread, timing each, and counts mismatches.
RaycastBenchmarkResult RunRaycastBenchmark(const mjModel* m, mjData* d, const std::vector<Ray>& rays,
                                           const RaycastBenchmarkOptions& options = {});

// {"rays", "mismatches", "mj_ray_mrays_per_s", "fast_mrays_per_s", "speedup", then the rest}.
nlohmann::ordered_json ToJson(const RaycastBenchmarkResult& result);

}  // namespace sws::sim
