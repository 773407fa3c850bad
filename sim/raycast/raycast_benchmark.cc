#include "sim/raycast/raycast_benchmark.h"

#include <cmath>
#include <ctime>

#include "sim/raycast/ray_caster.h"
#include "stack/common/error.h"

namespace sws::sim {

std::vector<Ray> LoopScanRays(const worlds::World& world, const LoopScanOptions& o) {
  SWS_CHECK(o.pose_spacing_m > 0 && o.beams >= 2 && o.tilt_period_poses >= 1, "LoopScanRays: bad options");
  std::vector<Ray> rays;
  const int poses = static_cast<int>(std::ceil(world.loop_length_m / o.pose_spacing_m));
  rays.reserve(static_cast<size_t>(poses) * o.beams);
  for (int k = 0; k < poses; ++k) {
    const double s = k * o.pose_spacing_m;
    const Eigen::Vector2d xy = world.LoopPoint(s);
    const Eigen::Vector2d t = world.LoopTangent(s);
    const double heading = std::atan2(t.y(), t.x());
    const double pitch = o.tilt_amplitude_rad * std::sin(2 * M_PI * k / o.tilt_period_poses);
    const double z = world.SurfaceElevation(xy) + o.height_m;
    const double ch = std::cos(heading), sh = std::sin(heading), cp = std::cos(pitch), sp = std::sin(pitch);
    for (int j = 0; j < o.beams; ++j) {
      const double a = -0.5 * o.field_of_view_rad + o.field_of_view_rad * j / (o.beams - 1);
      // Beam in the sensor frame (x forward, y left), pitched about y, then turned to the heading.
      const double bx = std::cos(a) * cp, by = std::sin(a), bz = -std::cos(a) * sp;
      Ray r;
      r.pnt[0] = xy.x();
      r.pnt[1] = xy.y();
      r.pnt[2] = z;
      r.vec[0] = ch * bx - sh * by;
      r.vec[1] = sh * bx + ch * by;
      r.vec[2] = bz;
      rays.push_back(r);
    }
  }
  return rays;
}

RaycastBenchmarkResult RunRaycastBenchmark(const mjModel* m, mjData* d, const std::vector<Ray>& rays,
                                           const RaycastBenchmarkOptions& o) {
  // CPU time of this thread: what the casts cost, whatever else the machine runs meanwhile.
  auto now = [] {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  };
  mj_forward(m, d);
  RaycastBenchmarkResult r;
  r.rays = static_cast<int64_t>(rays.size());
  r.ngeom = m->ngeom;
  const size_t n = rays.size();
  const mjtByte* groups = o.geomgroup.data();

  const double t_build = now();
  const RayCaster caster(m, d);
  r.build_ms = 1e3 * (now() - t_build);

  std::vector<mjtNum> ref_dist(n), fast_dist(n);
  std::vector<int> ref_geom(n), fast_geom(n);

  const double t0 = now();
  for (size_t i = 0; i < n; ++i) {
    ref_dist[i] = mj_ray(m, d, rays[i].pnt, rays[i].vec, groups, o.flg_static, o.bodyexclude, &ref_geom[i]);
  }
  r.mj_ray_seconds = now() - t0;

  int passes = 0;
  const double t1 = now();
  double elapsed = 0;
  do {
    for (size_t i = 0; i < n; ++i) {
      fast_dist[i] = caster.Cast(rays[i].pnt, rays[i].vec, groups, o.flg_static, o.bodyexclude, &fast_geom[i]);
    }
    ++passes;
    elapsed = now() - t1;
  } while (elapsed < o.min_fast_seconds && n > 0);
  r.fast_seconds = elapsed / passes;

  for (size_t i = 0; i < n; ++i) {
    if (ref_geom[i] >= 0) ++r.hits;
    if (ref_geom[i] != fast_geom[i] || !(std::fabs(ref_dist[i] - fast_dist[i]) <= o.tolerance)) {
      if (r.mismatches == 0) r.first_mismatch = static_cast<int64_t>(i);
      ++r.mismatches;
    }
  }
  if (n > 0) {
    r.mj_ray_mrays_per_s = n / r.mj_ray_seconds / 1e6;
    r.fast_mrays_per_s = n / r.fast_seconds / 1e6;
    r.speedup = r.fast_mrays_per_s / r.mj_ray_mrays_per_s;
  }
  return r;
}

nlohmann::ordered_json ToJson(const RaycastBenchmarkResult& r) {
  nlohmann::ordered_json j;
  j["rays"] = r.rays;
  j["mismatches"] = r.mismatches;
  j["mj_ray_mrays_per_s"] = r.mj_ray_mrays_per_s;
  j["fast_mrays_per_s"] = r.fast_mrays_per_s;
  j["speedup"] = r.speedup;
  j["hits"] = r.hits;
  j["first_mismatch"] = r.first_mismatch;
  j["ngeom"] = r.ngeom;
  j["build_ms"] = r.build_ms;
  j["mj_ray_seconds"] = r.mj_ray_seconds;
  j["fast_seconds"] = r.fast_seconds;
  return j;
}

}  // namespace sws::sim
