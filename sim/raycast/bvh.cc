#include "sim/raycast/bvh.h"

#include <array>
#include <cfloat>
#include <string>

#include "stack/common/error.h"

namespace sws::sim::raycast_internal {
namespace {

// Binned SAH. Costs are relative: a slab test of one box against an item's exact intersection.
constexpr int kBins = 32;
constexpr mjtNum kTraversalCost = 1.0;
constexpr mjtNum kIntersectCost = 1.5;
constexpr int kSahMaxDepth = 48;  // deeper, split at the object median, so depth stays bounded

struct BinNode {
  Aabb box;
  int index = 0;  // inner: first of two adjacent children; leaf: first item (tree order)
  int count = 0;  // 0: inner
  uint16_t mask = 0;
};

struct Builder {
  const std::vector<Aabb>& boxes;
  const std::vector<uint16_t>& masks;
  std::vector<mjtNum> centroids;
  std::vector<int> order;
  std::vector<BinNode> nodes;
  int max_depth = 0;

  void Node(int node, int begin, int end, int depth) {
    max_depth = std::max(max_depth, depth);
    Aabb bounds, cbounds;
    uint16_t mask = 0;
    for (int i = begin; i < end; ++i) {
      bounds.Grow(boxes[order[i]]);
      cbounds.Grow(&centroids[3 * order[i]]);
      mask |= masks[order[i]];
    }
    const int n = end - begin;
    nodes[node].box = bounds;
    nodes[node].mask = mask;
    auto make_leaf = [&] {
      nodes[node].index = begin;
      nodes[node].count = n;
    };
    if (n == 1) return make_leaf();

    int best_axis = -1, best_bin = -1;
    mjtNum best_cost = INFINITY;
    struct Bin {
      Aabb box;
      int count = 0;
    };
    for (int axis = 0; axis < 3; ++axis) {
      const mjtNum lo = cbounds.lo[axis], extent = cbounds.hi[axis] - cbounds.lo[axis];
      if (!(extent > 0)) continue;
      std::array<Bin, kBins> bins{};
      const mjtNum scale = kBins / extent;
      for (int i = begin; i < end; ++i) {
        const int b = std::min(kBins - 1, static_cast<int>((centroids[3 * order[i] + axis] - lo) * scale));
        bins[b].box.Grow(boxes[order[i]]);
        ++bins[b].count;
      }
      std::array<mjtNum, kBins> right_area{};
      std::array<int, kBins> right_count{};
      Aabb acc;
      int cnt = 0;
      for (int b = kBins - 1; b > 0; --b) {
        acc.Grow(bins[b].box);
        cnt += bins[b].count;
        right_area[b] = acc.Area();
        right_count[b] = cnt;
      }
      acc = Aabb{};
      cnt = 0;
      for (int b = 0; b < kBins - 1; ++b) {
        acc.Grow(bins[b].box);
        cnt += bins[b].count;
        if (cnt == 0 || right_count[b + 1] == 0) continue;
        const mjtNum cost = acc.Area() * cnt + right_area[b + 1] * right_count[b + 1];
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_bin = b;
        }
      }
    }

    int mid = -1;
    if (depth < kSahMaxDepth && best_axis >= 0) {
      const mjtNum area = bounds.Area();
      const mjtNum split_cost = kTraversalCost + (area > 0 ? best_cost / area : 0) * kIntersectCost;
      if (n <= Bvh4::kMaxLeaf && kIntersectCost * n <= split_cost) return make_leaf();
      const mjtNum lo = cbounds.lo[best_axis];
      const mjtNum scale = kBins / (cbounds.hi[best_axis] - lo);
      auto it = std::partition(order.begin() + begin, order.begin() + end, [&](int i) {
        return std::min(kBins - 1, static_cast<int>((centroids[3 * i + best_axis] - lo) * scale)) <= best_bin;
      });
      mid = static_cast<int>(it - order.begin());
      if (mid == begin || mid == end) mid = -1;
    }
    if (mid < 0) {
      if (n <= Bvh4::kMaxLeaf) return make_leaf();
      // Object median on the widest centroid axis (coincident centroids, or too deep for SAH).
      int axis = 0;
      for (int a = 1; a < 3; ++a) {
        if (cbounds.hi[a] - cbounds.lo[a] > cbounds.hi[axis] - cbounds.lo[axis]) axis = a;
      }
      mid = begin + n / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
        const mjtNum ca = centroids[3 * a + axis], cb = centroids[3 * b + axis];
        return ca < cb || (ca == cb && a < b);
      });
    }
    const int left = static_cast<int>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[node].index = left;
    nodes[node].count = 0;
    Node(left, begin, mid, depth + 1);
    Node(left + 1, mid, end, depth + 1);
  }
};

}  // namespace

std::vector<int> Bvh4::Build(const std::vector<Aabb>& boxes, const std::vector<uint16_t>& masks) {
  nodes_.clear();
  dboxes_.clear();
  built_cost_ = 0;
  const int n = static_cast<int>(boxes.size());
  SWS_CHECK(masks.size() == boxes.size(), "Bvh4::Build: one mask per box");
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  if (n == 0) return order;

  Builder b{boxes, masks, std::vector<mjtNum>(3 * n), std::move(order), {}, 0};
  for (int i = 0; i < n; ++i) {
    SWS_CHECK(masks[i] != 0, "Bvh4::Build: an item mask is 0");
    for (int a = 0; a < 3; ++a) b.centroids[3 * i + a] = 0.5 * (boxes[i].lo[a] + boxes[i].hi[a]);
  }
  b.nodes.reserve(2 * n);
  b.nodes.emplace_back();
  b.Node(0, 0, n, 0);
  SWS_CHECK(3 * b.max_depth + 4 <= kStackSize, "Bvh4::Build: tree too deep (" + std::to_string(b.max_depth) + ")");

  // Collapse to 4 children per node: repeatedly open the largest inner child. Children get
  // larger indices than their parents (refits run in reverse).
  struct Collapser {
    const std::vector<BinNode>& bin;
    std::vector<Node>& nodes;
    std::vector<DoubleBoxes>& dboxes;
    int Make(int root_bin) {
      int kids[4];
      int nk = 0;
      if (bin[root_bin].count) {
        kids[nk++] = root_bin;  // a single leaf: a root with one child
      } else {
        kids[nk++] = bin[root_bin].index;
        kids[nk++] = bin[root_bin].index + 1;
        while (nk < 4) {
          int open = -1;
          for (int k = 0; k < nk; ++k) {
            if (bin[kids[k]].count == 0 && (open < 0 || bin[kids[k]].box.Area() > bin[kids[open]].box.Area())) open = k;
          }
          if (open < 0) break;
          const int first = bin[kids[open]].index;
          kids[open] = first;
          kids[nk++] = first + 1;
        }
      }
      const int me = static_cast<int>(nodes.size());
      nodes.emplace_back();
      dboxes.emplace_back();
      Node nd{};
      DoubleBoxes db{};
      for (int k = 0; k < 4; ++k) {
        if (k >= nk) {
          nd.child[k] = 0;
          nd.mask[k] = 0;
          continue;
        }
        const BinNode& c = bin[kids[k]];
        for (int a = 0; a < 3; ++a) {
          db.lo[a][k] = c.box.lo[a];
          db.hi[a][k] = c.box.hi[a];
        }
        nd.mask[k] = c.mask;
        nd.child[k] = c.count ? ~(c.index << 3 | c.count) : Make(kids[k]);
      }
      nodes[me] = nd;
      dboxes[me] = db;
      return me;
    }
  };
  nodes_.reserve(b.nodes.size() / 2 + 1);
  Collapser{b.nodes, nodes_, dboxes_}.Make(0);
  WriteFloatBoxes();
  std::vector<Aabb> sorted(n);
  for (int i = 0; i < n; ++i) sorted[i] = boxes[b.order[i]];
  built_cost_ = Refit(sorted);
  return b.order;
}

mjtNum Bvh4::Refit(const std::vector<Aabb>& boxes) {
  mjtNum cost = 0;
  for (int i = static_cast<int>(nodes_.size()) - 1; i >= 0; --i) {
    const Node& n = nodes_[i];
    DoubleBoxes& db = dboxes_[i];
    for (int k = 0; k < 4; ++k) {
      if (!n.mask[k]) continue;
      Aabb box;
      if (n.child[k] < 0) {
        const int code = ~n.child[k], first = code >> 3, count = code & 7;
        for (int j = first; j < first + count; ++j) box.Grow(boxes[j]);
        cost += box.Area() * kIntersectCost * count;
      } else {
        const Node& c = nodes_[n.child[k]];
        const DoubleBoxes& cb = dboxes_[n.child[k]];
        for (int j = 0; j < 4; ++j) {
          if (!c.mask[j]) continue;
          for (int a = 0; a < 3; ++a) {
            box.lo[a] = std::min(box.lo[a], cb.lo[a][j]);
            box.hi[a] = std::max(box.hi[a], cb.hi[a][j]);
          }
        }
        cost += box.Area() * kTraversalCost;
      }
      for (int a = 0; a < 3; ++a) {
        db.lo[a][k] = box.lo[a];
        db.hi[a][k] = box.hi[a];
      }
    }
  }
  WriteFloatBoxes();
  Aabb root;
  for (int k = 0; k < 4; ++k) {
    if (!nodes_[0].mask[k]) continue;
    for (int a = 0; a < 3; ++a) {
      root.lo[a] = std::min(root.lo[a], dboxes_[0].lo[a][k]);
      root.hi[a] = std::max(root.hi[a], dboxes_[0].hi[a][k]);
    }
  }
  const mjtNum area = root.Area();
  return area > 0 ? cost / area : 0;
}

// Float boxes relative to the centre, rounded outwards, widened by `margin`. With u = 2^-24, the
// float slab test of a ray whose origin o' (relative to the centre) has |o'| <= 2R, against a box
// whose corners are within R of the centre, makes four roundings per axis (origin, direction,
// subtraction, product, plus the inverse), which move an entry or exit distance by at most the
// ray's travel through u * (5 |o'| + 4 |corner|) <= 14 u R. A margin of 64 u R covers that with
// room to spare (about 2 mm for a 500 m world), so every box point is still inside its float box.
void Bvh4::WriteFloatBoxes() {
  if (nodes_.empty()) return;
  Aabb root;
  for (int k = 0; k < 4; ++k) {
    if (!nodes_[0].mask[k]) continue;
    for (int a = 0; a < 3; ++a) {
      root.lo[a] = std::min(root.lo[a], dboxes_[0].lo[a][k]);
      root.hi[a] = std::max(root.hi[a], dboxes_[0].hi[a][k]);
    }
  }
  radius_ = 0;
  for (int a = 0; a < 3; ++a) {
    centre_[a] = 0.5 * (root.lo[a] + root.hi[a]);
    radius_ = std::max(radius_, 0.5 * (root.hi[a] - root.lo[a]));
  }
  radius_ += 1.0;
  const mjtNum margin = 64 * std::ldexp(1.0, -24) * radius_;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    Node& n = nodes_[i];
    const DoubleBoxes& db = dboxes_[i];
    for (int k = 0; k < 4; ++k) {
      for (int a = 0; a < 3; ++a) {
        if (!n.mask[k]) {
          n.lo[a][k] = 0;
          n.hi[a][k] = 0;
          continue;
        }
        const mjtNum lo = db.lo[a][k] - centre_[a] - margin, hi = db.hi[a][k] - centre_[a] + margin;
        float flo = static_cast<float>(lo), fhi = static_cast<float>(hi);
        if (static_cast<mjtNum>(flo) > lo) flo = std::nextafter(flo, -INFINITY);
        if (static_cast<mjtNum>(fhi) < hi) fhi = std::nextafter(fhi, INFINITY);
        n.lo[a][k] = flo;
        n.hi[a][k] = fhi;
      }
    }
  }
}

}  // namespace sws::sim::raycast_internal
