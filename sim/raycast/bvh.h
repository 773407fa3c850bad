// A 4-wide bounding-volume hierarchy over axis-aligned boxes, for RayCaster (internal to
// sim/raycast). Built by binned SAH into a binary tree, then collapsed to 4 children per node;
// child boxes are stored as floats, relative to the tree's centre and rounded outwards with a
// margin that covers every rounding of the float slab test (see Bvh4::Traverse), so a ray that
// meets an item's box in exact arithmetic always reaches that item. Each child also carries the
// OR of its items' 16-bit masks, so a query can skip subtrees that hold no geom it looks for.
#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sws::sim::raycast_internal {

struct Aabb {
  mjtNum lo[3] = {INFINITY, INFINITY, INFINITY};
  mjtNum hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  void Grow(const Aabb& b) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], b.lo[i]);
      hi[i] = std::max(hi[i], b.hi[i]);
    }
  }
  void Grow(const mjtNum* p) {
    for (int i = 0; i < 3; ++i) {
      lo[i] = std::min(lo[i], p[i]);
      hi[i] = std::max(hi[i], p[i]);
    }
  }
  mjtNum Area() const {
    const mjtNum dx = hi[0] - lo[0], dy = hi[1] - lo[1], dz = hi[2] - lo[2];
    if (!(dx >= 0 && dy >= 0 && dz >= 0)) return 0;
    return 2 * (dx * dy + dy * dz + dz * dx);
  }
};

// The ray as the trees see it. SetDirection fills vec, inv and huge.
struct TreeRay {
  mjtNum pnt[3];
  mjtNum vec[3];
  // 1 / float(vec), components below FLT_MIN in magnitude raised to +-FLT_MIN: every inverse is
  // finite, so a slab product is never 0 * inf (it may overflow to inf, which min/max handle).
  alignas(16) float inv[4];
  bool huge = false;  // a component beyond 1e37: the float inverse would vanish; use the double path
  uint16_t qmask;     // a child is entered only if (its mask & qmask) != 0

  void SetDirection(const mjtNum* v) {
    huge = false;
    for (int i = 0; i < 3; ++i) {
      vec[i] = v[i];
      huge |= !(std::fabs(v[i]) <= 1e37);
    }
#if defined(__SSE2__)
    const __m128 sign_bit = _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(0x80000000u)));
    const __m128 fmin = _mm_set1_ps(FLT_MIN);
    __m128 f = _mm_movelh_ps(_mm_cvtpd_ps(_mm_loadu_pd(v)), _mm_cvtpd_ps(_mm_set_pd(1.0, v[2])));
    const __m128 small = _mm_cmplt_ps(_mm_andnot_ps(sign_bit, f), fmin);
    f = _mm_or_ps(_mm_and_ps(small, _mm_or_ps(_mm_and_ps(f, sign_bit), fmin)), _mm_andnot_ps(small, f));
    _mm_store_ps(inv, _mm_div_ps(_mm_set1_ps(1.0f), f));
#else
    for (int i = 0; i < 3; ++i) {
      const float f = static_cast<float>(v[i]);
      inv[i] = 1.0f / (std::fabs(f) < FLT_MIN ? std::copysign(FLT_MIN, f) : f);
    }
    inv[3] = 1;
#endif
  }
};

class Bvh4 {
 public:
  static constexpr int kMaxLeaf = 4;  // items per leaf (fits the 3-bit count of a leaf code)

  bool empty() const { return nodes_.empty(); }
  int node_count() const { return static_cast<int>(nodes_.size()); }

  // Builds over boxes[i] with masks[i] (non-zero). Returns the leaf order: the k-th item of the
  // tree is input item order[k]; leaf callbacks and Refit use tree order.
  std::vector<int> Build(const std::vector<Aabb>& boxes, const std::vector<uint16_t>& masks);
  // New boxes, in tree order, same topology. Returns the SAH cost (see built_cost).
  mjtNum Refit(const std::vector<Aabb>& boxes_in_tree_order);
  // SAH cost right after the last Build, relative to the root's area.
  mjtNum built_cost() const { return built_cost_; }

  // Visits, nearest first, every leaf whose box the ray enters at a distance <= best (in units
  // of |vec|), calling leaf(first, count) on its items [first, first + count) in tree order;
  // `leaf` may lower `best`. Subtrees entered beyond `best` are skipped.
  template <class Leaf>
  void Traverse(const TreeRay& ray, const mjtNum& best, Leaf&& leaf) const;

 private:
  struct alignas(64) Node {
    float lo[3][4];     // child boxes [axis][child], relative to centre_, rounded outwards
    float hi[3][4];
    int32_t child[4];   // >= 0: inner node; < 0: leaf, ~child = first << 3 | count
    int32_t mask[4];    // 0: no child in this slot
  };
  struct DoubleBoxes {  // the same boxes, exact (absolute coordinates), for refits and far rays
    mjtNum lo[3][4];
    mjtNum hi[3][4];
  };
  struct Entry {
    int32_t code;  // as Node::child
    float t;       // entry distance, rounded down
  };
  static constexpr int kStackSize = 320;

  void WriteFloatBoxes();
  template <bool kFar, class Leaf>
  void TraverseImpl(const TreeRay& ray, const mjtNum& best, Leaf&& leaf) const;

  std::vector<Node> nodes_;
  std::vector<DoubleBoxes> dboxes_;
  mjtNum centre_[3] = {0, 0, 0};
  mjtNum radius_ = 0;  // max half-extent of the root box plus 1 m
  mjtNum built_cost_ = 0;
};

// A float no smaller than x >= 0 (rounding to float moves a value by at most 2^-24 of it).
inline float RoundUpToFloat(mjtNum x) { return static_cast<float>(x * (1 + 0x1p-22)); }

template <class Leaf>
void Bvh4::Traverse(const TreeRay& ray, const mjtNum& best, Leaf&& leaf) const {
  if (nodes_.empty()) return;
  // The float boxes' margin covers origins within 2 * radius_ of the centre (see
  // WriteFloatBoxes); rays from farther away, or with huge direction components, use the exact
  // double boxes instead.
  bool far = ray.huge;
  for (int i = 0; i < 3; ++i) far |= !(std::fabs(ray.pnt[i] - centre_[i]) <= 2 * radius_);
  if (far) {
    TraverseImpl<true>(ray, best, leaf);
  } else {
    TraverseImpl<false>(ray, best, leaf);
  }
}

template <bool kFar, class Leaf>
void Bvh4::TraverseImpl(const TreeRay& ray, const mjtNum& best, Leaf&& leaf) const {
  Entry stack[kStackSize];
  int sp = 0;
  const Node* nodes = nodes_.data();
  float o[3];
  for (int i = 0; i < 3; ++i) o[i] = static_cast<float>(ray.pnt[i] - centre_[i]);
  const float* inv = ray.inv;
  mjtNum dinv[3] = {0, 0, 0};  // the far path's exact inverse, huge but finite for zero components
  if constexpr (kFar) {
    for (int i = 0; i < 3; ++i) {
      dinv[i] = 1 / (std::fabs(ray.vec[i]) < 1e-300 ? std::copysign(1e-300, ray.vec[i]) : ray.vec[i]);
    }
  }
#if defined(__SSE2__)
  const __m128 ox = _mm_set1_ps(o[0]), oy = _mm_set1_ps(o[1]), oz = _mm_set1_ps(o[2]);
  const __m128 ix = _mm_set1_ps(inv[0]), iy = _mm_set1_ps(inv[1]), iz = _mm_set1_ps(inv[2]);
  const __m128i q = _mm_set1_epi32(ray.qmask);
  const __m128 zero = _mm_setzero_ps();
  __m128 bf = _mm_set1_ps(RoundUpToFloat(best));  // refreshed after each leaf
#endif
  int32_t node = 0;
  for (;;) {
    const Node& n = nodes[node];
    alignas(16) float tn[4];  // entry distance per child: never more than the exact one
    int hits;
    if constexpr (!kFar) {
#if defined(__SSE2__)
      const __m128 tx0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.lo[0]), ox), ix);
      const __m128 tx1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.hi[0]), ox), ix);
      const __m128 ty0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.lo[1]), oy), iy);
      const __m128 ty1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.hi[1]), oy), iy);
      const __m128 tz0 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.lo[2]), oz), iz);
      const __m128 tz1 = _mm_mul_ps(_mm_sub_ps(_mm_load_ps(n.hi[2]), oz), iz);
      const __m128 t0 = _mm_max_ps(_mm_max_ps(_mm_min_ps(tx0, tx1), _mm_min_ps(ty0, ty1)),
                                   _mm_max_ps(_mm_min_ps(tz0, tz1), zero));
      const __m128 t1 = _mm_min_ps(_mm_min_ps(_mm_max_ps(tx0, tx1), _mm_max_ps(ty0, ty1)),
                                   _mm_min_ps(_mm_max_ps(tz0, tz1), bf));
      const __m128i masked = _mm_and_si128(_mm_load_si128(reinterpret_cast<const __m128i*>(n.mask)), q);
      const int empty = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(masked, _mm_setzero_si128())));
      hits = _mm_movemask_ps(_mm_cmple_ps(t0, t1)) & ~empty;
      _mm_store_ps(tn, t0);
#else
      const float bf = RoundUpToFloat(best);
      hits = 0;
      for (int c = 0; c < 4; ++c) {
        if (!(n.mask[c] & ray.qmask)) continue;
        float t0 = 0, t1 = bf;
        for (int a = 0; a < 3; ++a) {
          const float ta = (n.lo[a][c] - o[a]) * inv[a], tb = (n.hi[a][c] - o[a]) * inv[a];
          t0 = std::max(t0, std::min(ta, tb));
          t1 = std::min(t1, std::max(ta, tb));
        }
        tn[c] = t0;
        if (t0 <= t1) hits |= 1 << c;
      }
#endif
    } else {
      const DoubleBoxes& b = dboxes_[node];
      hits = 0;
      for (int c = 0; c < 4; ++c) {
        if (!(n.mask[c] & ray.qmask)) continue;
        mjtNum t0 = 0, t1 = best;
        for (int a = 0; a < 3; ++a) {
          const mjtNum ta = (b.lo[a][c] - ray.pnt[a]) * dinv[a], tb = (b.hi[a][c] - ray.pnt[a]) * dinv[a];
          t0 = std::max(t0, std::min(ta, tb));
          t1 = std::min(t1, std::max(ta, tb));
        }
        float f = static_cast<float>(t0);
        if (f > t0) f = std::nextafter(f, -INFINITY);
        tn[c] = f;
        if (t0 <= t1) hits |= 1 << c;
      }
    }
    if (hits) {
      // The nearest child met is entered (or its leaf tested) at once; the others are pushed so
      // that the nearest of them is on top.
      const int c0 = __builtin_ctz(hits);
      int rest = hits & (hits - 1);
      Entry nearest{n.child[c0], tn[c0]};
      if (rest) {
        const int c1 = __builtin_ctz(rest);
        rest &= rest - 1;
        Entry other{n.child[c1], tn[c1]};
        if (other.t < nearest.t) std::swap(other, nearest);
        if (!rest) {
          stack[sp++] = other;
        } else {
          // Three or four: sort the others (at most three) by insertion, farthest deepest.
          const int base = sp;
          stack[sp++] = other;
          for (; rest; rest &= rest - 1) {
            const int c = __builtin_ctz(rest);
            Entry x{n.child[c], tn[c]};
            if (x.t < nearest.t) std::swap(x, nearest);
            int k = sp++;
            while (k > base && stack[k - 1].t < x.t) {
              stack[k] = stack[k - 1];
              --k;
            }
            stack[k] = x;
          }
        }
      }
      if (nearest.code >= 0) {
        node = nearest.code;
        continue;
      }
      leaf(~nearest.code >> 3, ~nearest.code & 7);
#if defined(__SSE2__)
      bf = _mm_set1_ps(RoundUpToFloat(best));
#endif
    }
    // Pop: leaves are tested at once, inner nodes entered; anything entered beyond best is gone.
    for (;;) {
      if (sp == 0) return;
      const Entry e = stack[--sp];
      if (e.t > best) continue;
      if (e.code >= 0) {
        node = e.code;
        break;
      }
      leaf(~e.code >> 3, ~e.code & 7);
#if defined(__SSE2__)
      bf = _mm_set1_ps(RoundUpToFloat(best));
#endif
    }
  }
}

}  // namespace sws::sim::raycast_internal
