// RayCaster: mj_ray over an acceleration structure. MuJoCo 2.2.2's mj_ray tests every geom of the
// model (no BVH), so a lidar's cost grows with the world; RayCaster answers the same query, with
// the same result, in time that grows roughly with the log of the geom count.
//
// Semantics are those of mj_ray(m, d, pnt, vec, geomgroup, flg_static, bodyexclude, &geomid) in
// MuJoCo 2.2.2 (src/engine/engine_ray.c), rule for rule:
//   - The ray is pnt + x*vec, x >= 0. The returned distance x is in units of |vec| (metres only
//     when vec is a unit vector); -1 and geomid -1 when nothing is hit.
//   - Skipped geoms: those of body `bodyexclude` (-1: none; it is compared with geom_bodyid, so
//     it excludes that one body, not its children); invisible geoms (no material and
//     geom_rgba alpha == 0, or a material with mat_rgba alpha == 0: the material's alpha decides,
//     geom_rgba is then ignored); when flg_static == 0, the geoms of the world body (body 0) ONLY
//     (geoms of a static child body such as `ground` are still hit); geoms whose group is off in
//     `geomgroup` (6 flags; group clamped to [0, 5]; NULL means every group), except planes and
//     height fields, which no group mask excludes.
//   - Nearest hit wins; on an exact tie the lowest geom id wins.
//   - A ray starting inside a box, sphere, capsule, cylinder or ellipsoid returns the exit point;
//     a plane is hit only from its front (+z) side and, when its size is > 0, within its
//     rendered rectangle; near-tangent rays are decided by MuJoCo's discriminant threshold
//     (mjMINVAL), and boxes, cylinders and capsules by their bounding-sphere pre-test first.
//   - |vec| < mjMINVAL is an error (mj_ray calls mju_error; here an always-on check).
// The per-type intersection arithmetic is MuJoCo's, operation for operation (geom_ray.h), so
// distances agree bit for bit on the primitive types; meshes and height fields call MuJoCo's own
// mj_rayMesh / mj_rayHfield.
//
// Structure: geoms of static bodies (welded to the world, not under a mocap body) go into a
// 4-wide AABB tree (binned SAH; long tilted boxes such as sloped sidewalk slabs are referenced
// from several tight slices) built once, from their poses at construction. Geoms of moving
// bodies (mocap bodies such as pedestrians, bodies with joints such as a robot) go into a second
// tree that Update() refits from mjData, rebuilding it when refitting has let it degrade.
// Infinite planes are tested on every ray. Child boxes are floats rounded outwards with a margin
// that covers the float slab test's rounding, so culling never loses a hit mj_ray would report.
//
// What is captured at construction and not re-read: geom types, sizes, groups, visibility
// (geom_rgba / mat_rgba alpha), body ids, and the poses of static geoms. Changing any of these
// in the mjModel afterwards needs a new RayCaster.
//
// Thread safety: Cast and CastMany are const and allocate nothing; any number of threads may call
// them concurrently. Update must not run concurrently with them.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace sws::sim {

class RayCaster {
 public:
  static constexpr mjtNum kNoCutoff = std::numeric_limits<mjtNum>::infinity();

  // `d` must hold the model's kinematics (mj_forward or mj_kinematics has run): the poses of
  // static geoms are read from d->geom_xpos / geom_xmat here, once; moving ones here and in
  // Update. `m` must outlive the RayCaster.
  RayCaster(const mjModel* m, const mjData* d);
  ~RayCaster();
  RayCaster(RayCaster&&) noexcept;
  RayCaster& operator=(RayCaster&&) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Reads the poses of the moving geoms from `d` (after mj_forward / mj_step / mj_kinematics).
  // Cast then answers as mj_ray on this `d` would. Cost: O(moving geoms), about 3 us for the 60
  // pedestrian geoms of lehigh_loop; a sensor may call it once per scan rather than per step.
  void Update(const mjData& d);

  // As mj_ray(m, d, pnt, vec, geomgroup, flg_static, bodyexclude, geomid), for the `d` of the
  // last Update (or the constructor). With a cutoff, a nearest hit farther than `cutoff` (in
  // units of |vec|) is reported as no hit (-1, geomid -1), as mj_multiRay does in later MuJoCo;
  // the cutoff lets the search stop early. `geomid` may be NULL.
  mjtNum Cast(const mjtNum pnt[3], const mjtNum vec[3], const mjtByte* geomgroup, mjtByte flg_static,
              int bodyexclude, int* geomid, mjtNum cutoff = kNoCutoff) const;

  // `nray` rays from one origin (e.g. one lidar scan): vec is nray x 3; results go to
  // geomid[i] (may be NULL) and dist[i]. Same answers as Cast on each ray, with the filter set
  // up once. Argument order as in later MuJoCo's mj_multiRay.
  void CastMany(const mjtNum pnt[3], const mjtNum* vec, const mjtByte* geomgroup, mjtByte flg_static,
                int bodyexclude, int* geomid, mjtNum* dist, int nray, mjtNum cutoff = kNoCutoff) const;

  struct Stats {
    int static_geoms = 0;     // in the static tree
    int moving_geoms = 0;     // in the moving tree
    int unbounded_geoms = 0;  // infinite planes, tested on every ray
    int skipped_geoms = 0;    // invisible: never hit by mj_ray
    int static_nodes = 0;
    int moving_nodes = 0;
    int moving_rebuilds = 0;  // moving-tree rebuilds since construction (the first build counts)
  };
  Stats stats() const;

  struct Impl;  // public so internal helpers in the .cc can name it

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace sws::sim
