// Ray-geom intersection for the primitive geom types, written to reproduce MuJoCo 2.2.2's
// src/engine/engine_ray.c (ray_plane, ray_sphere, ray_capsule, ray_ellipsoid, ray_cylinder,
// ray_box, as dispatched by mju_rayGeom) operation for operation, so that the results agree with
// mj_ray bit for bit on IEEE double arithmetic without FMA contraction (x86-64-v2, no
// -ffast-math). Values MuJoCo computes from the geom size on every call (squared radius, the
// bounding-sphere radius, inverse squared semi-axes) are passed in precomputed with the same
// expression, which gives the same bits. Internal to sim/raycast; ray_caster_test.cc checks these
// against mju_rayGeom bit for bit.
//
// Conventions (as in MuJoCo): the ray is pnt + x*vec, x >= 0; the result x is in units of |vec|,
// -1 when there is no intersection. A ray starting inside a closed geom returns its exit point.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sws::sim::raycast_internal {

inline constexpr mjtNum kMinVal = mjMINVAL;  // 1e-15 in double builds

// Per-geom constants derived from geom_size exactly as engine_ray.c derives them.
struct GeomConsts {
  mjtNum bound_r2 = 0;  // bounding-sphere radius squared (box, cylinder, capsule): ssz*ssz
  mjtNum r2 = 0;        // size[0]*size[0] (sphere, capsule, cylinder)
  mjtNum inv_s2[3] = {0, 0, 0};  // ellipsoid: 1/(size[i]*size[i])
};

inline GeomConsts MakeGeomConsts(int type, const mjtNum* size) {
  GeomConsts k;
  k.r2 = size[0] * size[0];
  mjtNum ssz = 0;
  switch (type) {
    case mjGEOM_CAPSULE: ssz = size[0] + size[1]; break;
    case mjGEOM_CYLINDER: ssz = std::sqrt(size[0] * size[0] + size[1] * size[1]); break;
    case mjGEOM_BOX: ssz = std::sqrt(size[0] * size[0] + size[1] * size[1] + size[2] * size[2]); break;
    default: break;
  }
  k.bound_r2 = ssz * ssz;
  if (type == mjGEOM_ELLIPSOID) {
    for (int i = 0; i < 3; ++i) k.inv_s2[i] = 1 / (size[i] * size[i]);
  }
  return k;
}

// ray_map: the ray in the geom's local frame.
inline void RayMap(const mjtNum* pos, const mjtNum* mat, const mjtNum* pnt, const mjtNum* vec, mjtNum* lpnt,
                   mjtNum* lvec) {
  const mjtNum dif[3] = {pnt[0] - pos[0], pnt[1] - pos[1], pnt[2] - pos[2]};
  lpnt[0] = mat[0] * dif[0] + mat[3] * dif[1] + mat[6] * dif[2];
  lpnt[1] = mat[1] * dif[0] + mat[4] * dif[1] + mat[7] * dif[2];
  lpnt[2] = mat[2] * dif[0] + mat[5] * dif[1] + mat[8] * dif[2];
  lvec[0] = mat[0] * vec[0] + mat[3] * vec[1] + mat[6] * vec[2];
  lvec[1] = mat[1] * vec[0] + mat[4] * vec[1] + mat[7] * vec[2];
  lvec[2] = mat[2] * vec[0] + mat[5] * vec[1] + mat[8] * vec[2];
}

// ray_quad: smallest non-negative root of a*x^2 + 2*b*x + c = 0; both roots in x (-1 when the
// discriminant is below mjMINVAL).
inline mjtNum RayQuad(mjtNum a, mjtNum b, mjtNum c, mjtNum* x) {
  mjtNum det = b * b - a * c;
  if (det < kMinVal) {
    x[0] = -1;
    x[1] = -1;
    return -1;
  }
  det = std::sqrt(det);
  x[0] = (-b - det) / a;
  x[1] = (-b + det) / a;
  if (x[0] >= 0) return x[0];
  if (x[1] >= 0) return x[1];
  return -1;
}

// ray_sphere in world coordinates; vv = vec[0]*vec[0] + vec[1]*vec[1] + vec[2]*vec[2].
inline mjtNum RaySphereR2(const mjtNum* pos, mjtNum radius2, const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  const mjtNum dif[3] = {pnt[0] - pos[0], pnt[1] - pos[1], pnt[2] - pos[2]};
  const mjtNum b = vec[0] * dif[0] + vec[1] * dif[1] + vec[2] * dif[2];
  const mjtNum c = dif[0] * dif[0] + dif[1] * dif[1] + dif[2] * dif[2] - radius2;
  mjtNum xx[2];
  return RayQuad(vv, b, c, xx);
}

// ray_sphere(...) >= 0 as a yes/no, for the bounding-sphere pre-tests of box, cylinder and
// capsule: the same det; when det >= mjMINVAL and b <= 0 the larger root (-b + sqrt(det)) / a is
// >= 0 whatever the rounding (a > 0), so sqrt and the divisions are skipped; otherwise (b > 0,
// tiny or NaN det) it is MuJoCo's computation.
inline bool BoundingSphereHit(const mjtNum* pos, mjtNum radius2, const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  const mjtNum dif[3] = {pnt[0] - pos[0], pnt[1] - pos[1], pnt[2] - pos[2]};
  const mjtNum b = vec[0] * dif[0] + vec[1] * dif[1] + vec[2] * dif[2];
  const mjtNum c = dif[0] * dif[0] + dif[1] * dif[1] + dif[2] * dif[2] - radius2;
  if (b * b - vv * c >= kMinVal && b <= 0) return true;
  mjtNum xx[2];
  return RayQuad(vv, b, c, xx) >= 0;
}

inline mjtNum RayPlane(const mjtNum* pos, const mjtNum* mat, const mjtNum* size, const mjtNum* pnt,
                       const mjtNum* vec) {
  mjtNum lpnt[3], lvec[3];
  RayMap(pos, mat, pnt, vec, lpnt, lvec);
  if (lvec[2] > -kMinVal) return -1;  // not pointing at the front face
  const mjtNum x = -lpnt[2] / lvec[2];
  if (x < 0) return -1;
  const mjtNum p0 = lpnt[0] + x * lvec[0];
  const mjtNum p1 = lpnt[1] + x * lvec[1];
  if ((size[0] <= 0 || std::fabs(p0) <= size[0]) && (size[1] <= 0 || std::fabs(p1) <= size[1])) return x;
  return -1;
}

inline mjtNum RayCapsule(const mjtNum* pos, const mjtNum* mat, const mjtNum* size, const GeomConsts& k,
                         const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  if (!BoundingSphereHit(pos, k.bound_r2, pnt, vec, vv)) return -1;
  mjtNum lpnt[3], lvec[3];
  RayMap(pos, mat, pnt, vec, lpnt, lvec);
  mjtNum x = -1, sol, xx[2];

  // cylinder round side
  mjtNum a = lvec[0] * lvec[0] + lvec[1] * lvec[1];
  mjtNum b = lvec[0] * lpnt[0] + lvec[1] * lpnt[1];
  mjtNum c = lpnt[0] * lpnt[0] + lpnt[1] * lpnt[1] - k.r2;
  sol = RayQuad(a, b, c, xx);
  if (sol >= 0 && std::fabs(lpnt[2] + sol * lvec[2]) <= size[1]) {
    if (x < 0 || sol < x) x = sol;
  }

  // top cap
  mjtNum ldif[3] = {lpnt[0], lpnt[1], lpnt[2] - size[1]};
  a = lvec[0] * lvec[0] + lvec[1] * lvec[1] + lvec[2] * lvec[2];
  b = lvec[0] * ldif[0] + lvec[1] * ldif[1] + lvec[2] * ldif[2];
  c = ldif[0] * ldif[0] + ldif[1] * ldif[1] + ldif[2] * ldif[2] - k.r2;
  RayQuad(a, b, c, xx);
  for (int i = 0; i < 2; i++) {
    if (xx[i] >= 0 && lpnt[2] + xx[i] * lvec[2] >= size[1]) {
      if (x < 0 || xx[i] < x) x = xx[i];
    }
  }

  // bottom cap
  ldif[2] = lpnt[2] + size[1];
  b = lvec[0] * ldif[0] + lvec[1] * ldif[1] + lvec[2] * ldif[2];
  c = ldif[0] * ldif[0] + ldif[1] * ldif[1] + ldif[2] * ldif[2] - k.r2;
  RayQuad(a, b, c, xx);
  for (int i = 0; i < 2; i++) {
    if (xx[i] >= 0 && lpnt[2] + xx[i] * lvec[2] <= -size[1]) {
      if (x < 0 || xx[i] < x) x = xx[i];
    }
  }
  return x;
}

inline mjtNum RayEllipsoid(const mjtNum* pos, const mjtNum* mat, const GeomConsts& k, const mjtNum* pnt,
                           const mjtNum* vec) {
  mjtNum lpnt[3], lvec[3];
  RayMap(pos, mat, pnt, vec, lpnt, lvec);
  const mjtNum* s = k.inv_s2;
  const mjtNum a = s[0] * lvec[0] * lvec[0] + s[1] * lvec[1] * lvec[1] + s[2] * lvec[2] * lvec[2];
  const mjtNum b = s[0] * lvec[0] * lpnt[0] + s[1] * lvec[1] * lpnt[1] + s[2] * lvec[2] * lpnt[2];
  const mjtNum c = s[0] * lpnt[0] * lpnt[0] + s[1] * lpnt[1] * lpnt[1] + s[2] * lpnt[2] * lpnt[2] - 1;
  mjtNum xx[2];
  return RayQuad(a, b, c, xx);
}

inline mjtNum RayCylinder(const mjtNum* pos, const mjtNum* mat, const mjtNum* size, const GeomConsts& k,
                          const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  if (!BoundingSphereHit(pos, k.bound_r2, pnt, vec, vv)) return -1;
  mjtNum lpnt[3], lvec[3];
  RayMap(pos, mat, pnt, vec, lpnt, lvec);
  mjtNum x = -1, sol;

  // flat sides
  if (std::fabs(lvec[2]) > kMinVal) {
    for (int side = -1; side <= 1; side += 2) {
      sol = (side * size[1] - lpnt[2]) / lvec[2];
      if (sol >= 0) {
        const mjtNum p0 = lpnt[0] + sol * lvec[0];
        const mjtNum p1 = lpnt[1] + sol * lvec[1];
        if (p0 * p0 + p1 * p1 <= k.r2) {
          if (x < 0 || sol < x) x = sol;
        }
      }
    }
  }

  // round side
  const mjtNum a = lvec[0] * lvec[0] + lvec[1] * lvec[1];
  const mjtNum b = lvec[0] * lpnt[0] + lvec[1] * lpnt[1];
  const mjtNum c = lpnt[0] * lpnt[0] + lpnt[1] * lpnt[1] - k.r2;
  mjtNum xx[2];
  sol = RayQuad(a, b, c, xx);
  if (sol >= 0 && std::fabs(lpnt[2] + sol * lvec[2]) <= size[1]) {
    if (x < 0 || sol < x) x = sol;
  }
  return x;
}

// ray_box's face loop, as MuJoCo writes it.
inline mjtNum RayBoxFaces(const mjtNum* size, const mjtNum* lpnt, const mjtNum* lvec) {
  constexpr int iface[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  mjtNum x = -1, sol;
  for (int i = 0; i < 3; i++) {
    if (std::fabs(lvec[i]) > kMinVal) {
      for (int side = -1; side <= 1; side += 2) {
        sol = (side * size[i] - lpnt[i]) / lvec[i];
        if (sol >= 0) {
          const mjtNum p0 = lpnt[iface[i][0]] + sol * lvec[iface[i][0]];
          const mjtNum p1 = lpnt[iface[i][1]] + sol * lvec[iface[i][1]];
          if (std::fabs(p0) <= size[iface[i][0]] && std::fabs(p1) <= size[iface[i][1]]) {
            if (x < 0 || sol < x) x = sol;
          }
        }
      }
    }
  }
  return x;
}

inline mjtNum RayBox(const mjtNum* pos, const mjtNum* mat, const mjtNum* size, const GeomConsts& k,
                     const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  if (!BoundingSphereHit(pos, k.bound_r2, pnt, vec, vv)) return -1;
  mjtNum lpnt[3], lvec[3];
  RayMap(pos, mat, pnt, vec, lpnt, lvec);
#if defined(__SSE2__)
  // Both faces of an axis in the two lanes of one SSE2 register: the same IEEE operations per face
  // as the loop above, and the minimum of the accepted ones. Only the sign of a zero result could
  // depend on the order of the faces, so a zero goes through the loop.
  constexpr int iface[3][2] = {{1, 2}, {0, 2}, {0, 1}};
  const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
  const __m128d inf = _mm_set1_pd(INFINITY);
  __m128d best = inf;
  for (int i = 0; i < 3; i++) {
    if (std::fabs(lvec[i]) > kMinVal) {
      const int j0 = iface[i][0], j1 = iface[i][1];
      const __m128d sol = _mm_div_pd(_mm_sub_pd(_mm_set_pd(size[i], -size[i]), _mm_set1_pd(lpnt[i])),
                                     _mm_set1_pd(lvec[i]));
      const __m128d p0 = _mm_add_pd(_mm_set1_pd(lpnt[j0]), _mm_mul_pd(sol, _mm_set1_pd(lvec[j0])));
      const __m128d p1 = _mm_add_pd(_mm_set1_pd(lpnt[j1]), _mm_mul_pd(sol, _mm_set1_pd(lvec[j1])));
      const __m128d ok = _mm_and_pd(_mm_cmpge_pd(sol, _mm_setzero_pd()),
                                    _mm_and_pd(_mm_cmple_pd(_mm_and_pd(p0, abs_mask), _mm_set1_pd(size[j0])),
                                               _mm_cmple_pd(_mm_and_pd(p1, abs_mask), _mm_set1_pd(size[j1]))));
      best = _mm_min_pd(best, _mm_or_pd(_mm_and_pd(ok, sol), _mm_andnot_pd(ok, inf)));
    }
  }
  const mjtNum x = _mm_cvtsd_f64(_mm_min_sd(best, _mm_unpackhi_pd(best, best)));
  if (x == INFINITY) return -1;
  if (x == 0) return RayBoxFaces(size, lpnt, lvec);
  return x;
#else
  return RayBoxFaces(size, lpnt, lvec);
#endif
}

// mju_rayGeom for the primitive types (plane, sphere, capsule, ellipsoid, cylinder, box).
inline mjtNum RayPrimitive(int type, const mjtNum* pos, const mjtNum* mat, const mjtNum* size,
                           const GeomConsts& k, const mjtNum* pnt, const mjtNum* vec, mjtNum vv) {
  switch (type) {
    case mjGEOM_PLANE: return RayPlane(pos, mat, size, pnt, vec);
    case mjGEOM_SPHERE: return RaySphereR2(pos, k.r2, pnt, vec, vv);
    case mjGEOM_CAPSULE: return RayCapsule(pos, mat, size, k, pnt, vec, vv);
    case mjGEOM_ELLIPSOID: return RayEllipsoid(pos, mat, k, pnt, vec);
    case mjGEOM_CYLINDER: return RayCylinder(pos, mat, size, k, pnt, vec, vv);
    case mjGEOM_BOX: return RayBox(pos, mat, size, k, pnt, vec, vv);
    default: return -1;
  }
}

}  // namespace sws::sim::raycast_internal
