#include "sim/raycast/ray_caster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>

#include "sim/raycast/bvh.h"
#include "sim/raycast/geom_ray.h"
#include "stack/common/error.h"

namespace sws::sim {
// Named (not anonymous) so RayCaster::Impl can hold these types without -Wsubobject-linkage.
namespace raycast_internal {

// Query masks: bits 0-5 are geom groups, bit 6 "in every group" (planes and height fields, which
// mj_ray never excludes by group). A geom of the world body (body 0) has its bit shifted into the
// high byte, which a query only sets when flg_static is on. A node's mask is the OR of its geoms'.
constexpr uint16_t kAnyGroupBit = 1u << 6;
constexpr int kWorldBodyShift = 8;

// AABB padding. mj_ray can report a hit a hair outside a geom's exact surface (near-tangent rays:
// rounding in the discriminant b*b - a*c moves the accepted point by ~eps * distance^2 / radius),
// so boxes are padded well beyond that: 0.1 mm plus 1e-8 of the coordinate magnitude.
constexpr mjtNum kPadAbs = 1e-4;
constexpr mjtNum kPadRel = 1e-8;

// The moving tree is rebuilt when refitting has let its SAH cost grow by this factor.
constexpr mjtNum kRebuildCostRatio = 1.5;

struct Prim {
  mjtNum pos[3];
  mjtNum mat[9];
  mjtNum size[3];
  GeomConsts k;
  int geom;
  int body;
  uint16_t mask;
  uint8_t type;
  uint8_t moving;
};

struct Tree {
  Bvh4 bvh;
  std::vector<Prim> prims;  // in tree order; a geom split into slices appears once per slice
  int geoms = 0;            // distinct geoms
};

struct RayCtx {
  TreeRay tree;  // origin, direction, inverse direction, query mask
  mjtNum vv;     // vec . vec, as ray_sphere computes it
  int bodyexclude;
};

struct Hit {
  mjtNum x;
  int geom;
};

}  // namespace raycast_internal

using namespace raycast_internal;  // NOLINT: this file's own internals

struct RayCaster::Impl {
  const mjModel* m = nullptr;
  Tree static_tree;
  Tree moving_tree;
  std::vector<Prim> unbounded;  // infinite planes
  int skipped = 0;
  int rebuilds = 0;
  // Poses for mj_rayMesh / mj_rayHfield, which read them from an mjData: a zeroed mjData whose
  // geom_xpos / geom_xmat point at our own copies. Only made when the model has such geoms.
  std::unique_ptr<mjData> shim;
  std::vector<mjtNum> shim_xpos, shim_xmat;
  std::vector<Aabb> refit_boxes;  // Update's scratch

  Impl(const mjModel* model, const mjData* d);
  void ComputeBox(const Prim& p, Aabb& box) const;
  // `split`: give long tilted boxes several tight boxes in the tree (static tree only: the copies
  // of a geom are not refitted).
  void Build(Tree& tree, std::vector<Prim> prims, bool split) const;
  mjtNum Refit(Tree& tree);
  static void SetPose(Prim& p, const mjData& d);
  mjtNum IntersectPrim(const Prim& p, const RayCtx& r) const;
  void TestPrims(const Prim* prims, int n, const RayCtx& r, Hit& best) const;
  mjtNum CastOne(const RayCtx& r, mjtNum cutoff, int* geomid) const;
  static void SetupRay(RayCtx& r, const mjtNum* vec);
};

RayCaster::Impl::Impl(const mjModel* model, const mjData* d) : m(model) {
  SWS_CHECK(m != nullptr && d != nullptr, "RayCaster needs a model and its data");
  std::vector<Prim> static_prims, moving_prims;
  bool needs_shim = false;
  for (int g = 0; g < m->ngeom; ++g) {
    // Invisible geoms are never hit (ray_eliminate in engine_ray.c).
    const int mat = m->geom_matid[g];
    if ((mat < 0 && m->geom_rgba[4 * g + 3] == 0) || (mat >= 0 && m->mat_rgba[4 * mat + 3] == 0)) {
      ++skipped;
      continue;
    }
    Prim p{};
    p.geom = g;
    p.body = m->geom_bodyid[g];
    p.type = static_cast<uint8_t>(m->geom_type[g]);
    std::copy(m->geom_size + 3 * g, m->geom_size + 3 * g + 3, p.size);
    p.k = raycast_internal::MakeGeomConsts(p.type, p.size);
    const bool any_group = p.type == mjGEOM_PLANE || p.type == mjGEOM_HFIELD;
    const int group = std::min(mjNGROUP - 1, std::max(0, m->geom_group[g]));
    p.mask = any_group ? kAnyGroupBit : static_cast<uint16_t>(1u << group);
    if (p.body == 0) p.mask = static_cast<uint16_t>(p.mask << kWorldBodyShift);
    // Static: welded to the world (no joint on the way up) and not under a mocap body.
    p.moving = !(m->body_weldid[p.body] == 0 && m->body_mocapid[m->body_rootid[p.body]] < 0);
    SetPose(p, *d);
    // The pose must come from kinematics: a fresh mj_makeData has all-zero geom_xmat.
    const mjtNum* r = p.mat;
    const mjtNum det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                       r[2] * (r[3] * r[7] - r[4] * r[6]);
    SWS_CHECK(std::fabs(det - 1) < 1e-6, "RayCaster: geom " + std::to_string(g) +
                                             " has no pose; run mj_forward or mj_kinematics on the mjData first");
    if (p.type == mjGEOM_MESH || p.type == mjGEOM_HFIELD) needs_shim = true;
    if (p.type == mjGEOM_PLANE && (p.size[0] <= 0 || p.size[1] <= 0)) {
      unbounded.push_back(p);
    } else if (p.moving) {
      moving_prims.push_back(p);
    } else {
      static_prims.push_back(p);
    }
  }
  if (needs_shim) {
    shim = std::make_unique<mjData>();
    std::memset(static_cast<void*>(shim.get()), 0, sizeof(mjData));
    shim_xpos.assign(d->geom_xpos, d->geom_xpos + 3 * m->ngeom);
    shim_xmat.assign(d->geom_xmat, d->geom_xmat + 9 * m->ngeom);
    shim->geom_xpos = shim_xpos.data();
    shim->geom_xmat = shim_xmat.data();
  }
  Build(static_tree, std::move(static_prims), true);
  Build(moving_tree, std::move(moving_prims), false);
  rebuilds = 1;
}

void RayCaster::Impl::SetPose(Prim& p, const mjData& d) {
  std::copy(d.geom_xpos + 3 * p.geom, d.geom_xpos + 3 * p.geom + 3, p.pos);
  std::copy(d.geom_xmat + 9 * p.geom, d.geom_xmat + 9 * p.geom + 9, p.mat);
}

// World-space AABB of a geom, padded (see kPadAbs). Exact extents per type; meshes take the
// larger of their bounding box (geom_size) and bounding sphere (geom_rbound).
void RayCaster::Impl::ComputeBox(const Prim& p, Aabb& box) const {
  const mjtNum* R = p.mat;  // world_from_geom, row major
  const mjtNum* s = p.size;
  mjtNum center[3] = {p.pos[0], p.pos[1], p.pos[2]};
  mjtNum ext[3] = {0, 0, 0};
  for (int i = 0; i < 3; ++i) {
    const mjtNum a0 = std::fabs(R[3 * i]), a1 = std::fabs(R[3 * i + 1]), a2 = std::fabs(R[3 * i + 2]);
    switch (p.type) {
      case mjGEOM_SPHERE: ext[i] = s[0]; break;
      case mjGEOM_CAPSULE: ext[i] = a2 * s[1] + s[0]; break;
      case mjGEOM_CYLINDER: ext[i] = a2 * s[1] + s[0] * std::sqrt(std::max<mjtNum>(0, 1 - a2 * a2)); break;
      case mjGEOM_ELLIPSOID:
        ext[i] = std::sqrt(R[3 * i] * R[3 * i] * s[0] * s[0] + R[3 * i + 1] * R[3 * i + 1] * s[1] * s[1] +
                           R[3 * i + 2] * R[3 * i + 2] * s[2] * s[2]);
        break;
      case mjGEOM_BOX: ext[i] = a0 * s[0] + a1 * s[1] + a2 * s[2]; break;
      case mjGEOM_PLANE: ext[i] = a0 * s[0] + a1 * s[1]; break;
      case mjGEOM_MESH: ext[i] = std::max(a0 * s[0] + a1 * s[1] + a2 * s[2], m->geom_rbound[p.geom]); break;
      case mjGEOM_HFIELD: {
        // Local box: x +-size0, y +-size1, z from -size3 (base) to +size2 (top).
        const mjtNum* hs = m->hfield_size + 4 * m->geom_dataid[p.geom];
        const mjtNum zc = 0.5 * (hs[2] - hs[3]), zh = 0.5 * (hs[2] + hs[3]);
        center[i] = p.pos[i] + R[3 * i + 2] * zc;
        ext[i] = a0 * hs[0] + a1 * hs[1] + a2 * zh;
        break;
      }
      default: SWS_CHECK(false, "RayCaster: unexpected geom type " + std::to_string(p.type));
    }
  }
  for (int i = 0; i < 3; ++i) {
    const mjtNum pad = kPadAbs + kPadRel * (std::fabs(center[i]) + ext[i]);
    box.lo[i] = center[i] - ext[i] - pad;
    box.hi[i] = center[i] + ext[i] + pad;
  }
}

namespace {

// The padded world AABB of a box with centre c, rotation R (row major) and half-sizes s.
void BoxAabb(const mjtNum* c, const mjtNum* R, const mjtNum* s, Aabb& box) {
  for (int i = 0; i < 3; ++i) {
    const mjtNum e = std::fabs(R[3 * i]) * s[0] + std::fabs(R[3 * i + 1]) * s[1] + std::fabs(R[3 * i + 2]) * s[2];
    const mjtNum pad = kPadAbs + kPadRel * (std::fabs(c[i]) + e);
    box.lo[i] = c[i] - e - pad;
    box.hi[i] = c[i] + e + pad;
  }
}

// A long box tilted off the world axes (a sloped sidewalk slab) has an AABB far larger than
// itself, which every nearly horizontal ray over it enters. Cut along its local axes into slices
// whose AABBs overhang the box by at most kSliceLeak; the slices' boxes cover the box, so the
// geom (one and the same, referenced from several leaves) is still reached wherever it is hit.
constexpr mjtNum kSliceLeak = 0.25;   // m
constexpr int kMaxSlicesPerAxis = 64;

void SplitBox(const Prim& p, std::vector<Aabb>& out) {
  int k[3];
  for (int j = 0; j < 3; ++j) {
    // Column j of R is local axis j in the world; what it adds off its dominant world axis leaks.
    const mjtNum a0 = std::fabs(p.mat[j]), a1 = std::fabs(p.mat[3 + j]), a2 = std::fabs(p.mat[6 + j]);
    const mjtNum leak = p.size[j] * (a0 + a1 + a2 - std::max(a0, std::max(a1, a2)));
    k[j] = std::clamp(static_cast<int>(std::ceil(leak / kSliceLeak)), 1, kMaxSlicesPerAxis);
  }
  const mjtNum half[3] = {p.size[0] / k[0], p.size[1] / k[1], p.size[2] / k[2]};
  for (int i0 = 0; i0 < k[0]; ++i0) {
    for (int i1 = 0; i1 < k[1]; ++i1) {
      for (int i2 = 0; i2 < k[2]; ++i2) {
        const mjtNum off[3] = {-p.size[0] + (2 * i0 + 1) * half[0], -p.size[1] + (2 * i1 + 1) * half[1],
                               -p.size[2] + (2 * i2 + 1) * half[2]};
        mjtNum c[3];
        for (int i = 0; i < 3; ++i) {
          c[i] = p.pos[i] + p.mat[3 * i] * off[0] + p.mat[3 * i + 1] * off[1] + p.mat[3 * i + 2] * off[2];
        }
        Aabb b;
        BoxAabb(c, p.mat, half, b);
        out.push_back(b);
      }
    }
  }
}

}  // namespace

void RayCaster::Impl::Build(Tree& tree, std::vector<Prim> prims, bool split) const {
  std::vector<Aabb> boxes;
  std::vector<uint16_t> masks;
  std::vector<int> item_prim;  // tree item -> prim
  boxes.reserve(prims.size());
  for (size_t i = 0; i < prims.size(); ++i) {
    if (split && prims[i].type == mjGEOM_BOX) {
      SplitBox(prims[i], boxes);
    } else {
      boxes.emplace_back();
      ComputeBox(prims[i], boxes.back());
    }
    masks.resize(boxes.size(), prims[i].mask);
    item_prim.resize(boxes.size(), static_cast<int>(i));
  }
  const std::vector<int> order = tree.bvh.Build(boxes, masks);
  tree.prims.clear();
  tree.prims.reserve(order.size());
  for (int i : order) tree.prims.push_back(prims[item_prim[i]]);
  tree.geoms = static_cast<int>(prims.size());
}

mjtNum RayCaster::Impl::Refit(Tree& tree) {
  refit_boxes.resize(tree.prims.size());
  for (size_t i = 0; i < tree.prims.size(); ++i) ComputeBox(tree.prims[i], refit_boxes[i]);
  return tree.bvh.Refit(refit_boxes);
}

inline mjtNum RayCaster::Impl::IntersectPrim(const Prim& p, const RayCtx& r) const {
  switch (p.type) {
    case mjGEOM_MESH: return mj_rayMesh(m, shim.get(), p.geom, r.tree.pnt, r.tree.vec);
    case mjGEOM_HFIELD: return mj_rayHfield(m, shim.get(), p.geom, r.tree.pnt, r.tree.vec);
    default:
      return raycast_internal::RayPrimitive(p.type, p.pos, p.mat, p.size, p.k, r.tree.pnt, r.tree.vec, r.vv);
  }
}

inline void RayCaster::Impl::TestPrims(const Prim* prims, int n, const RayCtx& r, Hit& best) const {
  for (int i = 0; i < n; ++i) {
    const Prim& p = prims[i];
    if (!(p.mask & r.tree.qmask) || p.body == r.bodyexclude) continue;
    const mjtNum x = IntersectPrim(p, r);
    // mj_ray scans geoms in id order and keeps a strictly closer hit: the lowest id wins ties.
    if (x >= 0 && (x < best.x || (x == best.x && (best.geom < 0 || p.geom < best.geom)))) {
      best.x = x;
      best.geom = p.geom;
    }
  }
}

void RayCaster::Impl::SetupRay(RayCtx& r, const mjtNum* vec) {
  r.tree.SetDirection(vec);
  r.vv = vec[0] * vec[0] + vec[1] * vec[1] + vec[2] * vec[2];
  SWS_CHECK(!(std::sqrt(r.vv) < mjMINVAL), "RayCaster::Cast: vector length is too small");
}

mjtNum RayCaster::Impl::CastOne(const RayCtx& r, mjtNum cutoff, int* geomid) const {
  Hit best{cutoff, -1};
  if (!(cutoff >= 0)) {
    if (geomid) *geomid = -1;
    return -1;
  }
  if (!unbounded.empty()) TestPrims(unbounded.data(), static_cast<int>(unbounded.size()), r, best);
  for (const Tree* t : {&static_tree, &moving_tree}) {
    const Prim* prims = t->prims.data();
    t->bvh.Traverse(r.tree, best.x, [&](int first, int count) { TestPrims(prims + first, count, r, best); });
  }
  if (geomid) *geomid = best.geom;
  return best.geom < 0 ? -1 : best.x;
}

namespace {

RayCtx MakeQuery(const mjtNum* pnt, const mjtByte* geomgroup, mjtByte flg_static, int bodyexclude) {
  RayCtx r{};
  for (int i = 0; i < 3; ++i) r.tree.pnt[i] = pnt[i];
  uint16_t groups = kAnyGroupBit;
  for (int g = 0; g < mjNGROUP; ++g) {
    if (!geomgroup || geomgroup[g]) groups |= static_cast<uint16_t>(1u << g);
  }
  r.tree.qmask = static_cast<uint16_t>(groups | (flg_static ? groups << kWorldBodyShift : 0));
  r.bodyexclude = bodyexclude;
  return r;
}

}  // namespace

RayCaster::RayCaster(const mjModel* m, const mjData* d) : impl_(std::make_unique<Impl>(m, d)) {}
RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

void RayCaster::Update(const mjData& d) {
  Impl& im = *impl_;
  for (Prim& p : im.unbounded) {
    if (p.moving) Impl::SetPose(p, d);
  }
  for (Prim& p : im.moving_tree.prims) Impl::SetPose(p, d);
  if (im.shim) {
    for (const Prim& p : im.moving_tree.prims) {
      std::copy(p.pos, p.pos + 3, &im.shim_xpos[3 * p.geom]);
      std::copy(p.mat, p.mat + 9, &im.shim_xmat[9 * p.geom]);
    }
  }
  if (im.moving_tree.prims.empty()) return;
  const mjtNum cost = im.Refit(im.moving_tree);
  if (cost > kRebuildCostRatio * im.moving_tree.bvh.built_cost()) {
    std::vector<Prim> prims = std::move(im.moving_tree.prims);
    im.Build(im.moving_tree, std::move(prims), false);
    ++im.rebuilds;
  }
}

mjtNum RayCaster::Cast(const mjtNum pnt[3], const mjtNum vec[3], const mjtByte* geomgroup, mjtByte flg_static,
                       int bodyexclude, int* geomid, mjtNum cutoff) const {
  RayCtx r = MakeQuery(pnt, geomgroup, flg_static, bodyexclude);
  Impl::SetupRay(r, vec);
  return impl_->CastOne(r, cutoff, geomid);
}

void RayCaster::CastMany(const mjtNum pnt[3], const mjtNum* vec, const mjtByte* geomgroup, mjtByte flg_static,
                         int bodyexclude, int* geomid, mjtNum* dist, int nray, mjtNum cutoff) const {
  RayCtx r = MakeQuery(pnt, geomgroup, flg_static, bodyexclude);
  for (int i = 0; i < nray; ++i) {
    Impl::SetupRay(r, vec + 3 * i);
    dist[i] = impl_->CastOne(r, cutoff, geomid ? geomid + i : nullptr);
  }
}

RayCaster::Stats RayCaster::stats() const {
  Stats s;
  s.static_geoms = impl_->static_tree.geoms;
  s.moving_geoms = impl_->moving_tree.geoms;
  s.unbounded_geoms = static_cast<int>(impl_->unbounded.size());
  s.skipped_geoms = impl_->skipped;
  s.static_nodes = impl_->static_tree.bvh.node_count();
  s.moving_nodes = impl_->moving_tree.bvh.node_count();
  s.moving_rebuilds = impl_->rebuilds;
  return s;
}

}  // namespace sws::sim
