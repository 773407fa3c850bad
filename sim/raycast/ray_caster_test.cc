// RayCaster against MuJoCo 2.2.2's mj_ray: the per-type arithmetic bit for bit (against
// mju_rayGeom), analytic answers per geom type, every filtering rule of mj_ray, meshes and height
// fields, and agreement on random rays of many kinds in the tiny and lehigh_loop worlds, before and
// after the pedestrians move.
#include "sim/raycast/ray_caster.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "sim/model/model_loader.h"
#include "sim/raycast/geom_ray.h"
#include "sim/raycast/raycast_benchmark.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

constexpr double kTolerance = 1e-6;
const std::array<mjtByte, mjNGROUP> kGroups0to3 = {1, 1, 1, 1, 0, 0};

struct Scene {
  explicit Scene(const std::string& xml) : loaded(LoadModelFromString(xml)), data(mj_makeData(loaded.model.get())) {
    mj_forward(m(), d());
  }
  mjModel* m() const { return loaded.model.get(); }
  mjData* d() const { return data.get(); }
  int Geom(const char* name) const { return mj_name2id(m(), mjOBJ_GEOM, name); }
  int Body(const char* name) const { return mj_name2id(m(), mjOBJ_BODY, name); }
  LoadedModel loaded;
  DataPtr data;
};

std::string Mjcf(const std::string& assets, const std::string& worldbody) {
  return "<mujoco><asset>" + assets + "</asset><worldbody>" + worldbody + "</worldbody></mujoco>";
}

// Casts with both and compares: same geom, distance within kTolerance. Counts what it saw.
struct Checker {
  const mjModel* m;
  const mjData* d;
  const RayCaster& caster;
  int rays = 0, hits = 0, misses = 0, mismatches = 0;
  std::vector<int> hits_per_body;

  Checker(const mjModel* model, const mjData* data, const RayCaster& c)
      : m(model), d(data), caster(c), hits_per_body(model->nbody, 0) {}

  void Check(const mjtNum* pnt, const mjtNum* vec, const mjtByte* groups, mjtByte flg_static, int bodyexclude,
             const char* family) {
    int ref_id = -2, fast_id = -2;
    const mjtNum ref = mj_ray(m, d, pnt, vec, groups, flg_static, bodyexclude, &ref_id);
    const mjtNum fast = caster.Cast(pnt, vec, groups, flg_static, bodyexclude, &fast_id);
    ++rays;
    if (ref_id >= 0) {
      ++hits;
      ++hits_per_body[m->geom_bodyid[ref_id]];
    } else {
      ++misses;
    }
    if (ref_id != fast_id || !(std::fabs(ref - fast) <= kTolerance)) {
      if (++mismatches <= 10) {
        ADD_FAILURE() << family << ": mj_ray " << ref_id << " at " << ref << ", RayCaster " << fast_id << " at "
                      << fast << "; pnt " << pnt[0] << " " << pnt[1] << " " << pnt[2] << " vec " << vec[0] << " "
                      << vec[1] << " " << vec[2] << " flg_static " << int(flg_static) << " bodyexclude "
                      << bodyexclude << (groups ? "" : " all groups");
      }
    }
  }
};

// Expects RayCaster and mj_ray to give `geom` at `dist` for this ray.
void ExpectHit(const Scene& s, const RayCaster& c, std::array<mjtNum, 3> pnt, std::array<mjtNum, 3> vec, int geom,
               mjtNum dist, const mjtByte* groups = nullptr, mjtByte flg_static = 1, int bodyexclude = -1) {
  int ref_id = -2, fast_id = -2;
  const mjtNum ref = mj_ray(s.m(), s.d(), pnt.data(), vec.data(), groups, flg_static, bodyexclude, &ref_id);
  const mjtNum fast = c.Cast(pnt.data(), vec.data(), groups, flg_static, bodyexclude, &fast_id);
  EXPECT_EQ(ref_id, geom) << "mj_ray itself";
  EXPECT_EQ(fast_id, geom);
  if (geom >= 0) {
    EXPECT_NEAR(ref, dist, 1e-9) << "mj_ray itself";
    EXPECT_NEAR(fast, dist, 1e-9);
  } else {
    EXPECT_EQ(ref, -1);
    EXPECT_EQ(fast, -1);
  }
}

// --- the per-type arithmetic --------------------------------------------------------------------

TEST(GeomRay, MatchesMjuRayGeomBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 2);
  const int types[] = {mjGEOM_PLANE, mjGEOM_SPHERE, mjGEOM_CAPSULE, mjGEOM_ELLIPSOID, mjGEOM_CYLINDER, mjGEOM_BOX};
  for (int type : types) {
    SCOPED_TRACE(type);
    int hits = 0, inside = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      mjtNum gpos[3] = {100 * u(rng), 100 * u(rng), 10 * u(rng)};
      mjtNum quat[4] = {u(rng), u(rng), u(rng), u(rng)};
      if (i % 4 == 0) quat[1] = quat[2] = 0;  // upright: axis-parallel local directions below
      mju_normalize4(quat);
      mjtNum mat[9];
      mju_quat2Mat(mat, quat);
      mjtNum size[3] = {pos(rng), pos(rng), pos(rng)};
      if (type == mjGEOM_PLANE && i % 3 == 0) size[0] = size[1] = 0;  // infinite
      // Origin: near the geom (some inside), aimed at a point near its centre, or axis-aligned.
      mjtNum pnt[3], vec[3];
      const double reach = i % 5 == 0 ? 0.5 : 6;
      for (int a = 0; a < 3; ++a) pnt[a] = gpos[a] + reach * u(rng);
      if (i % 7 == 0) {
        vec[0] = vec[1] = vec[2] = 0;
        vec[i % 3] = u(rng) < 0 ? -1.5 : 0.7;
      } else {
        for (int a = 0; a < 3; ++a) vec[a] = gpos[a] + u(rng) - pnt[a];
      }
      if (mju_norm3(vec) < 1e-9) continue;
      const mjtNum ref = mju_rayGeom(gpos, mat, size, pnt, vec, type);
      const raycast_internal::GeomConsts k = raycast_internal::MakeGeomConsts(type, size);
      const mjtNum vv = vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2];
      const mjtNum fast = raycast_internal::RayPrimitive(type, gpos, mat, size, k, pnt, vec, vv);
      ASSERT_EQ(std::memcmp(&ref, &fast, sizeof ref), 0) << "case " << i << ": " << ref << " vs " << fast;
      if (ref >= 0) ++hits;
      if (reach < 1) ++inside;
    }
    EXPECT_GT(hits, n / 5);
    EXPECT_GT(inside, n / 10);
  }
}

TEST(GeomRay, MatchesMjuRayGeomOnFacesEdgesAndCorners) {
  // Exactly representable poses and sizes, origins exactly on faces, edges and corners: zero
  // distances (with their sign), rays along faces, directions with zero components.
  const mjtNum pos[3] = {1.5, -2.25, 0.75}, size[3] = {0.25, 0.5, 1.0};
  const mjtNum eye[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const mjtNum rot[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};  // 90 deg about z, exact
  const mjtNum steps[] = {-1, -0.5, 0, 0.5, 1};
  int cases = 0, zeros = 0;
  for (int type : {mjGEOM_BOX, mjGEOM_CYLINDER, mjGEOM_CAPSULE, mjGEOM_SPHERE, mjGEOM_ELLIPSOID, mjGEOM_PLANE}) {
    const raycast_internal::GeomConsts k = raycast_internal::MakeGeomConsts(type, size);
    for (const mjtNum* mat : {eye, rot}) {
      for (mjtNum fx : steps) for (mjtNum fy : steps) for (mjtNum fz : steps) {
        const mjtNum local[3] = {fx * size[0], fy * size[1], fz * size[2]};
        mjtNum pnt[3];
        for (int i = 0; i < 3; ++i) pnt[i] = pos[i] + mat[3 * i] * local[0] + mat[3 * i + 1] * local[1] + mat[3 * i + 2] * local[2];
        for (mjtNum vx : steps) for (mjtNum vy : steps) for (mjtNum vz : steps) {
          const mjtNum vec[3] = {vx, vy, vz};
          if (vx == 0 && vy == 0 && vz == 0) continue;
          const mjtNum vv = vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2];
          const mjtNum ref = mju_rayGeom(pos, mat, size, pnt, vec, type);
          const mjtNum fast = raycast_internal::RayPrimitive(type, pos, mat, size, k, pnt, vec, vv);
          ASSERT_EQ(std::memcmp(&ref, &fast, sizeof ref), 0) << "type " << type << ": " << ref << " vs " << fast;
          ++cases;
          zeros += ref == 0;
        }
      }
    }
  }
  EXPECT_GT(zeros, 100);
  EXPECT_GT(cases, 10000);
}

// --- analytic answers per geom type ---------------------------------------------------------------

TEST(RayCaster, BoxAnalytic) {
  // Turned 90 deg about z: world half-extents x 1, y 0.5, z 2 around (1, 2, 3).
  Scene s(Mjcf("", R"(<geom name="b" type="box" pos="1 2 3" size="0.5 1 2" euler="0 0 90"/>)"));
  RayCaster c(s.m(), s.d());
  const int b = s.Geom("b");
  ExpectHit(s, c, {-5, 2, 3}, {1, 0, 0}, b, 5);
  ExpectHit(s, c, {-5, 2, 3}, {2, 0, 0}, b, 2.5);   // in units of |vec|
  ExpectHit(s, c, {1, 2, 3}, {0, 0, 1}, b, 2);      // from inside: the exit point
  ExpectHit(s, c, {1, 2, 10}, {0, 0, -1}, b, 5);
  ExpectHit(s, c, {1, -5, 4.5}, {0, 1, 0}, b, 6.5);
  ExpectHit(s, c, {-5, 2, 5.2}, {1, 0, 0}, -1, -1);  // passes over the top
  ExpectHit(s, c, {5, 2, 3}, {1, 0, 0}, -1, -1);     // pointing away
}

TEST(RayCaster, SphereAnalytic) {
  Scene s(Mjcf("", R"(<geom name="s" type="sphere" pos="0 0 1" size="0.5"/>)"));
  RayCaster c(s.m(), s.d());
  const int g = s.Geom("s");
  ExpectHit(s, c, {-3, 0, 1}, {1, 0, 0}, g, 2.5);
  ExpectHit(s, c, {0, 0, 1}, {0, 1, 0}, g, 0.5);  // from the centre
  ExpectHit(s, c, {-3, 0.3, 1}, {1, 0, 0}, g, 3 - 0.4);
  ExpectHit(s, c, {-3, 0.6, 1}, {1, 0, 0}, -1, -1);
}

TEST(RayCaster, CapsuleAnalytic) {
  // Radius 0.2, half-length 0.5 along z at the origin: caps centred at z = +-0.5.
  Scene s(Mjcf("", R"(<geom name="c" type="capsule" pos="0 0 0" size="0.2 0.5"/>)"));
  RayCaster c(s.m(), s.d());
  const int g = s.Geom("c");
  ExpectHit(s, c, {0, 0, 5}, {0, 0, -1}, g, 5 - 0.7);                          // top of the cap
  ExpectHit(s, c, {0, 0, -5}, {0, 0, 1}, g, 5 - 0.7);                          // bottom cap
  ExpectHit(s, c, {-2, 0, 0.3}, {1, 0, 0}, g, 1.8);                            // round side
  ExpectHit(s, c, {-2, 0, 0.6}, {1, 0, 0}, g, 2 - std::sqrt(0.04 - 0.01));     // on a cap
  ExpectHit(s, c, {-2, 0, 0.75}, {1, 0, 0}, -1, -1);
  ExpectHit(s, c, {0, 0, 0}, {1, 0, 0}, g, 0.2);                               // from inside
}

TEST(RayCaster, CylinderAnalytic) {
  // Radius 0.3, half-height 0.4, tilted 90 deg about y: its axis along world x, centred at (0, 0, 1).
  Scene s(Mjcf("", R"(<geom name="c" type="cylinder" pos="0 0 1" size="0.3 0.4" euler="0 90 0"/>)"));
  RayCaster c(s.m(), s.d());
  const int g = s.Geom("c");
  ExpectHit(s, c, {-3, 0, 1}, {1, 0, 0}, g, 2.6);          // flat end at x = -0.4
  ExpectHit(s, c, {0.2, 0, 5}, {0, 0, -1}, g, 5 - 1.3);    // round side at z = 1.3
  ExpectHit(s, c, {0.5, 0, 5}, {0, 0, -1}, -1, -1);        // beyond the flat end
  ExpectHit(s, c, {0, 0, 1}, {0, 1, 0}, g, 0.3);           // from inside
}

TEST(RayCaster, EllipsoidAnalytic) {
  // Semi-axes 1, 0.5, 0.25, turned 90 deg about z: world semi-axes x 0.5, y 1, z 0.25.
  Scene s(Mjcf("", R"(<geom name="e" type="ellipsoid" pos="0 0 0" size="1 0.5 0.25" euler="0 0 90"/>)"));
  RayCaster c(s.m(), s.d());
  const int g = s.Geom("e");
  ExpectHit(s, c, {-3, 0, 0}, {1, 0, 0}, g, 2.5);
  ExpectHit(s, c, {0, -3, 0}, {0, 1, 0}, g, 2);
  ExpectHit(s, c, {0, 0, 2}, {0, 0, -1}, g, 1.75);
  ExpectHit(s, c, {-3, 0, 0.3}, {1, 0, 0}, -1, -1);
}

TEST(RayCaster, PlaneAnalytic) {
  // An infinite ground plane and a finite 2 x 2 plane facing -x at x = 4.
  Scene s(Mjcf("", R"(<geom name="floor" type="plane" pos="0 0 0" size="0 0 1"/>
                      <geom name="wall" type="plane" pos="4 0 1" zaxis="-1 0 0" size="1 1 0.1"/>)"));
  RayCaster c(s.m(), s.d());
  EXPECT_EQ(c.stats().unbounded_geoms, 1);
  ExpectHit(s, c, {0, 0, 1}, {0, 0, -1}, s.Geom("floor"), 1);
  ExpectHit(s, c, {0, 0, -1}, {0, 0, 1}, -1, -1);  // a plane is hit from its front only
  ExpectHit(s, c, {0, 0, 1}, {1, 0, 0}, s.Geom("wall"), 4);
  ExpectHit(s, c, {0, 1.5, 1}, {1, 0, 0}, -1, -1);  // beside the finite plane
  ExpectHit(s, c, {8, 0, 1}, {-1, 0, 0}, -1, -1);   // its back
  ExpectHit(s, c, {0, 0, 1}, {1, 0, -0.1}, s.Geom("wall"), 4);
}

// --- mj_ray's rules ------------------------------------------------------------------------------

// Lanes along +x, one rule each; every ray starts at x = 0 on its lane (y = lane), z = 0.5.
const char* kRulesAssets = R"(
  <material name="clear" rgba="1 1 1 0"/>
  <material name="solid" rgba="1 1 1 1"/>)";
const char* kRulesWorld = R"(
  <geom name="world_box" type="box" group="2" pos="5 0 0.5" size="0.5 0.3 0.5"/>
  <body name="ground">
    <geom name="ground_box" type="box" group="0" pos="5 1 0.5" size="0.5 0.3 0.5"/>
    <geom name="ground_far" type="box" group="0" pos="9 0 0.5" size="0.5 0.3 0.5"/>
  </body>
  <geom name="invisible" type="box" pos="3 2 0.5" size="0.5 0.3 0.5" rgba="1 0 0 0"/>
  <geom name="behind_invisible" type="box" pos="6 2 0.5" size="0.5 0.3 0.5"/>
  <geom name="clear_material" type="box" material="clear" pos="3 3 0.5" size="0.5 0.3 0.5" rgba="1 0 0 1"/>
  <geom name="behind_clear" type="box" pos="6 3 0.5" size="0.5 0.3 0.5"/>
  <geom name="solid_material" type="box" material="solid" pos="3 4 0.5" size="0.5 0.3 0.5" rgba="1 0 0 0"/>
  <geom name="plane_group5" type="plane" group="5" pos="4 5 0.5" zaxis="-1 0 0" size="0.4 0.4 0.1"/>
  <geom name="twin_a" type="box" pos="5 6 0.5" size="0.5 0.3 0.5"/>
  <geom name="twin_b" type="box" pos="5 6 0.5" size="0.5 0.3 0.5"/>
  <body name="walker" mocap="true" pos="5 7 0">
    <geom name="walker_box" type="box" group="3" pos="0 0 0.5" size="0.5 0.3 0.5"/>
    <body name="walker_bag" pos="2 0 0">
      <geom name="bag_box" type="box" group="3" pos="0 0 0.5" size="0.5 0.3 0.5"/>
    </body>
  </body>
  <geom name="group_high" type="box" group="4" pos="3 8 0.5" size="0.5 0.3 0.5"/>
  <geom name="group_low" type="box" group="1" pos="6 8 0.5" size="0.5 0.3 0.5"/>
  <body name="arm" pos="0 9 0">
    <joint name="hinge" type="hinge" axis="0 0 1"/>
    <geom name="arm_box" type="box" group="2" pos="5 0 0.5" size="0.5 0.3 0.5"/>
  </body>)";

TEST(RayCaster, FollowsEveryMjRayRule) {
  Scene s(Mjcf(kRulesAssets, kRulesWorld));
  // Out-of-range groups are clamped to [0, 5] by mj_ray: 9 acts as 5, -3 as 0.
  s.m()->geom_group[s.Geom("group_high")] = 9;
  s.m()->geom_group[s.Geom("group_low")] = -3;
  RayCaster c(s.m(), s.d());
  EXPECT_EQ(c.stats().skipped_geoms, 2);  // invisible, clear_material
  EXPECT_EQ(c.stats().moving_geoms, 3);   // walker_box, bag_box (under a mocap body), arm_box
  auto lane = [](double y) { return std::array<mjtNum, 3>{0, y, 0.5}; };
  const std::array<mjtNum, 3> x = {1, 0, 0};
  const mjtByte only2[mjNGROUP] = {0, 0, 1, 0, 0, 0};
  const mjtByte none[mjNGROUP] = {0, 0, 0, 0, 0, 0};
  const mjtByte only5[mjNGROUP] = {0, 0, 0, 0, 0, 1};
  const mjtByte only0[mjNGROUP] = {1, 0, 0, 0, 0, 0};

  // flg_static = 0 drops the world body's own geoms only, not those of a static child body.
  ExpectHit(s, c, lane(0), x, s.Geom("world_box"), 4.5);
  ExpectHit(s, c, lane(0), x, s.Geom("ground_far"), 8.5, nullptr, 0);
  ExpectHit(s, c, lane(1), x, s.Geom("ground_box"), 4.5, nullptr, 0);
  // bodyexclude drops one body's geoms (here the static `ground`).
  ExpectHit(s, c, lane(1), x, -1, -1, nullptr, 1, s.Body("ground"));
  // Invisible: no material and rgba alpha 0; a material with alpha 0 (whatever the geom rgba);
  // a material with alpha > 0 is visible even with geom rgba alpha 0.
  ExpectHit(s, c, lane(2), x, s.Geom("behind_invisible"), 5.5);
  ExpectHit(s, c, lane(3), x, s.Geom("behind_clear"), 5.5);
  ExpectHit(s, c, lane(4), x, s.Geom("solid_material"), 2.5);
  // Planes (and height fields) are never excluded by the group mask.
  ExpectHit(s, c, lane(5), x, s.Geom("plane_group5"), 4, none);
  ExpectHit(s, c, lane(5), x, s.Geom("plane_group5"), 4, only2);
  ExpectHit(s, c, lane(5), x, -1, -1, none, 0);  // but flg_static still applies
  // An exact tie goes to the lower geom id.
  ExpectHit(s, c, lane(6), x, std::min(s.Geom("twin_a"), s.Geom("twin_b")), 4.5);
  // bodyexclude on a mocap body does not exclude its child body.
  ExpectHit(s, c, lane(7), x, s.Geom("walker_box"), 4.5);
  ExpectHit(s, c, lane(7), x, s.Geom("bag_box"), 6.5, nullptr, 1, s.Body("walker"));
  ExpectHit(s, c, lane(7), x, -1, -1, only2);
  // Group clamping.
  ExpectHit(s, c, lane(8), x, s.Geom("group_high"), 2.5, only5);
  ExpectHit(s, c, lane(8), x, s.Geom("group_low"), 5.5, only0);
  ExpectHit(s, c, lane(8), x, -1, -1, only2);
  // A body on a joint.
  ExpectHit(s, c, lane(9), x, s.Geom("arm_box"), 4.5, only2, 0);

  // Every lane, filter and origin, against mj_ray.
  Checker check(s.m(), s.d(), c);
  const mjtByte* groups[] = {nullptr, kGroups0to3.data(), only2, none, only5, only0};
  const int excludes[] = {-1, 0, s.Body("ground"), s.Body("walker"), s.Body("walker_bag"), s.Body("arm")};
  for (int l = 0; l < 10; ++l) {
    for (double x0 : {0.0, 3.0, 5.0, 5.2, 12.0}) {
      for (const mjtNum* v : {x.data()}) {
        const mjtNum p[3] = {x0, static_cast<mjtNum>(l), 0.5};
        const mjtNum back[3] = {-v[0], -v[1], -v[2]};
        for (const mjtByte* g : groups) {
          for (int be : excludes) {
            for (mjtByte fs : {mjtByte{0}, mjtByte{1}}) {
              check.Check(p, v, g, fs, be, "lanes");
              check.Check(p, back, g, fs, be, "lanes backwards");
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(check.mismatches, 0);
  EXPECT_GT(check.hits, check.rays / 10);
  EXPECT_GT(check.misses, check.rays / 10);
}

TEST(RayCaster, CutoffReportsOnlyHitsWithinIt) {
  Scene s(Mjcf("", R"(<geom name="b" type="box" pos="5 0 0" size="0.5 0.5 0.5"/>)"));
  RayCaster c(s.m(), s.d());
  const mjtNum p[3] = {0, 0, 0}, v[3] = {2, 0, 0};  // hit at 4.5 m = 2.25 |vec|
  int id = -2;
  EXPECT_EQ(c.Cast(p, v, nullptr, 1, -1, &id, 2.0), -1);
  EXPECT_EQ(id, -1);
  EXPECT_EQ(c.Cast(p, v, nullptr, 1, -1, &id, 2.25), 2.25);
  EXPECT_EQ(id, s.Geom("b"));
  EXPECT_EQ(c.Cast(p, v, nullptr, 1, -1, &id, 100.0), 2.25);
  EXPECT_EQ(c.Cast(p, v, nullptr, 1, -1, nullptr), 2.25);  // geomid may be NULL
}

TEST(RayCaster, MeshesAndHeightFieldsUseMujocosOwnFunctions) {
  Scene s(R"(<mujoco>
    <asset>
      <mesh name="tet" vertex="0 0 0  1 0 0  0 1 0  0 0 1"/>
      <hfield name="hill" nrow="8" ncol="8" size="3 2 1 0.2"/>
    </asset>
    <worldbody>
      <geom name="rock" type="mesh" mesh="tet" pos="2 0 0.3" euler="10 20 30"/>
      <geom name="terrain" type="hfield" hfield="hill" pos="0 5 0" group="4"/>
      <body name="drone" pos="-2 0 1">
        <freejoint/>
        <geom name="drone_mesh" type="mesh" mesh="tet"/>
      </body>
    </worldbody></mujoco>)");
  mjModel* m = s.m();
  for (int i = 0; i < m->hfield_nrow[0] * m->hfield_ncol[0]; ++i) {
    m->hfield_data[i] = static_cast<float>(0.5 + 0.5 * std::sin(0.7 * i));
  }
  RayCaster c(m, s.d());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_rays = [&](Checker& check) {
    for (int i = 0; i < 3000; ++i) {
      const mjtNum* drone = s.d()->xpos + 3 * s.Body("drone");
      const mjtNum target[3] = {i % 3 == 1 ? drone[0] + 0.5 * u(rng) : 4 * u(rng),
                                i % 3 == 1 ? drone[1] + 0.5 * u(rng) : 2.5 + 4 * u(rng),
                                i % 3 == 1 ? drone[2] + 0.5 * u(rng) : 1.2 * u(rng) + 0.5};
      mjtNum p[3] = {6 * u(rng), 2.5 + 6 * u(rng), 3 + 2 * u(rng)};
      if (i % 3 == 0) p[2] = 0.5 * u(rng);  // low, grazing
      const mjtNum v[3] = {target[0] - p[0], target[1] - p[1], target[2] - p[2]};
      const mjtByte none[mjNGROUP] = {0, 0, 0, 0, 0, 0};
      check.Check(p, v, i % 2 ? nullptr : none, 1, -1, "mesh/hfield");
    }
  };
  Checker before(m, s.d(), c);
  random_rays(before);
  EXPECT_EQ(before.mismatches, 0);
  EXPECT_GT(before.hits_per_body[0], 300);
  EXPECT_GT(before.hits_per_body[s.Body("drone")], 30);
  // Fly the drone over the terrain.
  s.d()->qpos[0] = 0.5;
  s.d()->qpos[1] = 4;
  s.d()->qpos[2] = 1.5;
  mj_forward(m, s.d());
  c.Update(*s.d());
  Checker after(m, s.d(), c);
  random_rays(after);
  EXPECT_EQ(after.mismatches, 0);
  EXPECT_GT(after.hits_per_body[s.Body("drone")], 30);
}

TEST(RayCaster, FollowsBodiesOnJointsThroughUpdate) {
  Scene s(R"(<mujoco><option timestep="0.002"/><worldbody>
      <geom name="floor" type="box" pos="0 0 -0.1" size="10 10 0.1"/>
      <body name="chair" pos="0 0 0.5">
        <freejoint/>
        <geom name="seat" type="box" size="0.3 0.25 0.05" mass="20"/>
        <body name="wheel" pos="0 0.3 -0.2">
          <joint name="spin" type="hinge" axis="0 1 0"/>
          <geom name="tyre" type="cylinder" size="0.3 0.03" euler="90 0 0" mass="1"/>
        </body>
        <body name="mast" pos="0 0 0.6">
          <geom name="lidar" type="capsule" size="0.05 0.1"/>
          <geom name="bumper" type="ellipsoid" pos="0.3 0 -0.5" size="0.1 0.3 0.05"/>
        </body>
      </body></worldbody></mujoco>)");
  RayCaster c(s.m(), s.d());
  EXPECT_EQ(c.stats().moving_geoms, 4);  // all but the floor
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  s.d()->qvel[0] = 1.0;  // roll forward and yaw
  s.d()->qvel[5] = 2.0;
  for (int step = 0; step < 400; ++step) {
    mj_step(s.m(), s.d());
    if (step % 100 != 99) continue;
    c.Update(*s.d());
    Checker check(s.m(), s.d(), c);
    const mjtNum* chair = s.d()->xpos + 3 * s.Body("chair");
    for (int i = 0; i < 500; ++i) {
      const mjtNum p[3] = {chair[0] + 3 * u(rng), chair[1] + 3 * u(rng), 0.3 + std::fabs(2 * u(rng))};
      const mjtNum v[3] = {chair[0] + 0.4 * u(rng) - p[0], chair[1] + 0.4 * u(rng) - p[1], 0.5 + 0.5 * u(rng) - p[2]};
      check.Check(p, v, nullptr, 1, -1, "robot");
      check.Check(p, v, nullptr, 1, s.Body("mast"), "robot, mast excluded");
      check.Check(p, v, nullptr, 0, s.Body("chair"), "robot, no static");
    }
    EXPECT_EQ(check.mismatches, 0);
    EXPECT_GT(check.hits_per_body[s.Body("chair")] + check.hits_per_body[s.Body("wheel")] +
                  check.hits_per_body[s.Body("mast")],
              100);
  }
}

// --- generated worlds ----------------------------------------------------------------------------

struct WorldScene {
  explicit WorldScene(const std::string& name)
      : world([&] {
          const auto spec = worlds::LoadWorldSpec(std::string(SWS_SOURCE_DIR) + "/worlds/" + name + ".yaml");
          return worlds::GenerateWorld(spec, spec.seed);
        }()),
        scene(worlds::WorldToMjcf(world)) {}
  worlds::World world;
  Scene scene;
};

// Random rays of every kind a sensor or a test casts, each under several filters.
void CheckWorldRays(const WorldScene& ws, const RayCaster& c, uint64_t seed, int per_family) {
  const worlds::World& w = ws.world;
  const mjModel* m = ws.scene.m();
  const mjData* d = ws.scene.d();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double pi = M_PI;
  std::vector<int> pedestrians;
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_mocapid[b] >= 0) pedestrians.push_back(b);
  }
  ASSERT_FALSE(pedestrians.empty());
  const int ground = ws.scene.Body("ground");
  ASSERT_GE(ground, 0);
  const mjtByte only_poles[mjNGROUP] = {0, 1, 0, 0, 0, 0};
  struct Filter {
    const mjtByte* groups;
    mjtByte flg_static;
    int bodyexclude;
  };
  auto filters = [&](int i) {
    const int ped = pedestrians[i % pedestrians.size()];
    return std::array<Filter, 6>{Filter{kGroups0to3.data(), 1, -1}, Filter{nullptr, 1, -1},
                                 Filter{kGroups0to3.data(), 0, -1}, Filter{only_poles, 1, -1},
                                 Filter{kGroups0to3.data(), 1, ped}, Filter{nullptr, 0, ground}};
  };
  auto sensor_pose = [&](mjtNum* p) {
    const double s = u(rng) * w.loop_length_m;
    const Eigen::Vector2d t = w.LoopTangent(s);
    const Eigen::Vector2d xy = w.LoopPoint(s) + (2 * u(rng) - 1) * Eigen::Vector2d(-t.y(), t.x());
    p[0] = xy.x();
    p[1] = xy.y();
    p[2] = w.SurfaceElevation(xy) + 0.3 + 1.7 * u(rng);
  };
  auto direction = [&](mjtNum* v, double elevation) {
    const double az = 2 * pi * u(rng);
    v[0] = std::cos(az) * std::cos(elevation);
    v[1] = std::sin(az) * std::cos(elevation);
    v[2] = std::sin(elevation);
  };
  const Eigen::AlignedBox2d& bounds = w.bounds;
  Checker check(m, d, c);
  int family_hits[6] = {0, 0, 0, 0, 0, 0}, family_rays[6] = {0, 0, 0, 0, 0, 0};
  for (int family = 0; family < 6; ++family) {
    const char* names[] = {"sensor pose, near horizontal", "from above", "missing everything",
                           "inside a geom", "at a pedestrian", "from far outside"};
    for (int i = 0; i < per_family; ++i) {
      mjtNum p[3], v[3];
      switch (family) {
        case 0:
          sensor_pose(p);
          direction(v, (2 * u(rng) - 1) * 0.15);
          break;
        case 1:
          p[0] = bounds.min().x() + u(rng) * bounds.sizes().x();
          p[1] = bounds.min().y() + u(rng) * bounds.sizes().y();
          p[2] = 30 + 30 * u(rng);
          direction(v, -pi / 2 + pi / 4 * u(rng));
          break;
        case 2: {  // outside the ground, pointing away from it or up into the sky
          const Eigen::Vector2d c0 = bounds.center();
          const double az = 2 * pi * u(rng);
          const double r = 0.5 * bounds.sizes().norm() + 20;
          p[0] = c0.x() + r * std::cos(az);
          p[1] = c0.y() + r * std::sin(az);
          p[2] = 2 * u(rng);
          v[0] = std::cos(az + 0.5 * (u(rng) - 0.5));
          v[1] = std::sin(az + 0.5 * (u(rng) - 0.5));
          v[2] = 0.3 * u(rng);
          break;
        }
        case 3: {  // from a visible geom's centre
          int g;
          do {
            g = static_cast<int>(u(rng) * m->ngeom) % m->ngeom;
          } while (m->geom_matid[g] >= 0 && m->mat_rgba[4 * m->geom_matid[g] + 3] == 0);
          for (int a = 0; a < 3; ++a) p[a] = d->geom_xpos[3 * g + a];
          direction(v, (2 * u(rng) - 1) * pi / 2);
          break;
        }
        case 4: {  // from 1-8 m away at a pedestrian, low
          const int b = pedestrians[static_cast<size_t>(u(rng) * pedestrians.size()) % pedestrians.size()];
          const mjtNum* q = d->xpos + 3 * b;
          const double az = 2 * pi * u(rng), r = 1 + 7 * u(rng);
          p[0] = q[0] + r * std::cos(az);
          p[1] = q[1] + r * std::sin(az);
          p[2] = q[2] + 0.3 + 1.5 * u(rng);
          const mjtNum target[3] = {q[0] + 0.3 * (u(rng) - 0.5), q[1] + 0.3 * (u(rng) - 0.5), q[2] + 1.6 * u(rng)};
          for (int a = 0; a < 3; ++a) v[a] = target[a] - p[a];
          break;
        }
        default: {  // kilometres away, aimed into the world (the trees' far-origin path)
          const Eigen::Vector2d c0 = bounds.center();
          const double az = 2 * pi * u(rng);
          p[0] = c0.x() + 5000 * std::cos(az);
          p[1] = c0.y() + 5000 * std::sin(az);
          p[2] = 10 + 100 * u(rng);
          const mjtNum target[3] = {bounds.min().x() + u(rng) * bounds.sizes().x(),
                                    bounds.min().y() + u(rng) * bounds.sizes().y(), w.spec.terrain.base_elevation_m};
          for (int a = 0; a < 3; ++a) v[a] = target[a] - p[a];
          break;
        }
      }
      const int hits_before = check.hits;
      for (const Filter& f : filters(i)) check.Check(p, v, f.groups, f.flg_static, f.bodyexclude, names[family]);
      family_hits[family] += check.hits - hits_before;
      family_rays[family] += 6;
    }
  }
  EXPECT_EQ(check.mismatches, 0);
  // The families do what they say.
  EXPECT_GT(family_hits[0], family_rays[0] / 4);
  EXPECT_GT(family_hits[1], family_rays[1] / 3);  // two filters of six see no ground
  EXPECT_GT(family_rays[2] - family_hits[2], family_rays[2] / 2);
  EXPECT_GT(family_hits[3], family_rays[3] / 2);
  int pedestrian_hits = 0;
  for (int b : pedestrians) pedestrian_hits += check.hits_per_body[b];
  EXPECT_GT(pedestrian_hits, per_family);
  EXPECT_GT(family_hits[5], family_rays[5] / 4);
}

void MovePedestrians(WorldScene& ws, RayCaster& c, double t_s, double jump_m, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  mjData* d = ws.scene.d();
  for (size_t k = 0; k < ws.world.pedestrians.size(); ++k) {
    const Eigen::Vector2d p = ws.world.pedestrians[k].PositionAt(t_s);
    d->mocap_pos[3 * k] = p.x() + jump_m * u(rng);
    d->mocap_pos[3 * k + 1] = p.y() + jump_m * u(rng);
  }
  mj_forward(ws.scene.m(), d);
  c.Update(*d);
}

TEST(RayCaster, AgreesWithMjRayInTinyWorld) {
  WorldScene ws("tiny");
  RayCaster c(ws.scene.m(), ws.scene.d());
  CheckWorldRays(ws, c, 1, 500);
  MovePedestrians(ws, c, 20.0, 0.0, 2);
  CheckWorldRays(ws, c, 2, 500);
}

TEST(RayCaster, AgreesWithMjRayInLehighLoop) {
  WorldScene ws("lehigh_loop");
  RayCaster c(ws.scene.m(), ws.scene.d());
  const RayCaster::Stats st = c.stats();
  EXPECT_EQ(st.moving_geoms, 3 * static_cast<int>(ws.world.pedestrians.size()));
  EXPECT_EQ(st.static_geoms + st.moving_geoms + st.unbounded_geoms + st.skipped_geoms, ws.scene.m()->ngeom);
  CheckWorldRays(ws, c, 3, 400);
}

TEST(RayCaster, AgreesWithMjRayInLehighLoopAfterPedestriansMove) {
  WorldScene ws("lehigh_loop");
  RayCaster c(ws.scene.m(), ws.scene.d());
  // Walk them on (refits), then scatter them by up to 150 m (the tree degrades and is rebuilt).
  MovePedestrians(ws, c, 30.0, 0.0, 4);
  CheckWorldRays(ws, c, 5, 250);
  MovePedestrians(ws, c, 30.0, 150.0, 6);
  EXPECT_GE(c.stats().moving_rebuilds, 2);
  CheckWorldRays(ws, c, 7, 250);
}

TEST(RayCaster, AgreesWithMjRayForAnyDirectionScale) {
  // Distances are in units of |vec|: tiny and huge direction vectors, and exact zeros in them.
  WorldScene ws("tiny");
  RayCaster c(ws.scene.m(), ws.scene.d());
  LoopScanOptions o;
  o.pose_spacing_m = 40;
  o.beams = 91;
  const std::vector<Ray> rays = LoopScanRays(ws.world, o);
  int hits = 0;
  for (double scale : {1e-14, 1e-7, 1.0, 1e7, 1e30, 1e38, 1e100}) {
    for (size_t i = 0; i < rays.size(); ++i) {
      mjtNum v[3] = {scale * rays[i].vec[0], scale * rays[i].vec[1], scale * rays[i].vec[2]};
      if (i % 5 == 0) v[i / 5 % 3] = 0;
      if (i % 7 == 0) v[2] = scale * 1e-30;
      if (mju_norm3(v) < 0.1 * scale) continue;  // mj_ray's floor is |vec| >= 1e-15
      int ref_id, fast_id;
      const mjtNum ref = mj_ray(ws.scene.m(), ws.scene.d(), rays[i].pnt, v, nullptr, 1, -1, &ref_id);
      const mjtNum fast = c.Cast(rays[i].pnt, v, nullptr, 1, -1, &fast_id);
      ASSERT_EQ(ref_id, fast_id) << "scale " << scale << " ray " << i;
      ASSERT_EQ(ref, fast) << "scale " << scale << " ray " << i;
      hits += ref_id >= 0;
    }
  }
  EXPECT_GT(hits, static_cast<int>(rays.size()) * 3);
}

TEST(RayCaster, CastManyMatchesCastOnLidarScans) {
  WorldScene ws("lehigh_loop");
  RayCaster c(ws.scene.m(), ws.scene.d());
  LoopScanOptions o;
  o.pose_spacing_m = 50;
  const std::vector<Ray> rays = LoopScanRays(ws.world, o);
  ASSERT_EQ(rays.size() % o.beams, 0u);
  std::vector<mjtNum> vec(3 * o.beams), dist(o.beams);
  std::vector<int> ids(o.beams);
  for (size_t s0 = 0; s0 < rays.size(); s0 += o.beams) {
    for (int j = 0; j < o.beams; ++j) std::copy(rays[s0 + j].vec, rays[s0 + j].vec + 3, &vec[3 * j]);
    c.CastMany(rays[s0].pnt, vec.data(), kGroups0to3.data(), 1, -1, ids.data(), dist.data(), o.beams);
    for (int j = 0; j < o.beams; ++j) {
      int id;
      const mjtNum x = c.Cast(rays[s0 + j].pnt, rays[s0 + j].vec, kGroups0to3.data(), 1, -1, &id);
      ASSERT_EQ(ids[j], id);
      ASSERT_EQ(dist[j], x);
    }
    c.CastMany(rays[s0].pnt, vec.data(), kGroups0to3.data(), 1, -1, nullptr, dist.data(), o.beams, 8.0);
    for (int j = 0; j < o.beams; ++j) EXPECT_LE(dist[j], 8.0);
  }
}

TEST(RayCaster, ConcurrentCastsGiveTheSerialAnswers) {
  WorldScene ws("tiny");
  const RayCaster c(ws.scene.m(), ws.scene.d());
  LoopScanOptions o;
  o.pose_spacing_m = 5;
  const std::vector<Ray> rays = LoopScanRays(ws.world, o);
  std::vector<mjtNum> serial(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) serial[i] = c.Cast(rays[i].pnt, rays[i].vec, nullptr, 1, -1, nullptr);
  std::vector<std::vector<mjtNum>> out(4, std::vector<mjtNum>(rays.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (size_t i = 0; i < rays.size(); ++i) out[t][i] = c.Cast(rays[i].pnt, rays[i].vec, nullptr, 1, -1, nullptr);
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(out[t], serial);
}

TEST(RaycastBenchmark, RunsOnTheTinyWorldWithoutMismatches) {
  WorldScene ws("tiny");
  LoopScanOptions o;
  o.pose_spacing_m = 10;
  const std::vector<Ray> rays = LoopScanRays(ws.world, o);
  EXPECT_EQ(rays.size(), static_cast<size_t>(std::ceil(ws.world.loop_length_m / 10)) * 1081);
  for (const Ray& r : rays) EXPECT_NEAR(mju_norm3(r.vec), 1.0, 1e-12);
  RaycastBenchmarkOptions bo;
  bo.min_fast_seconds = 0;
  const RaycastBenchmarkResult r = RunRaycastBenchmark(ws.scene.m(), ws.scene.d(), rays, bo);
  EXPECT_EQ(r.rays, static_cast<int64_t>(rays.size()));
  EXPECT_EQ(r.mismatches, 0);
  EXPECT_EQ(r.first_mismatch, -1);
  EXPECT_GT(r.hits, r.rays / 2);
  EXPECT_GT(r.speedup, 1.0);
  const nlohmann::ordered_json j = ToJson(r);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  ASSERT_GE(keys.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(keys.begin(), keys.begin() + 5),
            (std::vector<std::string>{"rays", "mismatches", "mj_ray_mrays_per_s", "fast_mrays_per_s", "speedup"}));
}

}  // namespace
}  // namespace sws::sim
