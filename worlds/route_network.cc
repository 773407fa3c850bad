#include "worlds/route_network.h"

#include <cmath>
#include <limits>
#include <map>
#include <queue>

#include "worlds/street_layout.h"

namespace sws::worlds {
namespace {

class RouteBuilder {
 public:
  RouteBuilder(World& world) : world_(world), spec_(world.spec.route) {}

  // A node at xy, shared with any node already within 1 mm.
  int Node(const Eigen::Vector2d& xy) {
    const std::pair<int64_t, int64_t> key(std::llround(xy.x() * 1000), std::llround(xy.y() * 1000));
    if (auto it = index_.find(key); it != index_.end()) return it->second;
    const int id = static_cast<int>(world_.route.nodes.size());
    world_.route.nodes.push_back({id, xy, world_.SurfaceElevation(xy)});
    index_.emplace(key, id);
    return id;
  }

  // Waypoints every waypoint_spacing_m (or closer) from a to b, edges both ways.
  void Path(const Eigen::Vector2d& a, const Eigen::Vector2d& b, bool crossing, const std::string& street) {
    const double len = (b - a).norm();
    if (len < 1e-6) return;
    const int steps = crossing ? 1 : std::max(1, static_cast<int>(std::ceil(len / spec_.waypoint_spacing_m - 1e-9)));
    int prev = Node(a);
    for (int k = 1; k <= steps; ++k) {
      const int next = Node(a + (b - a) * (static_cast<double>(k) / steps));
      Edge(prev, next, crossing, street);
      Edge(next, prev, crossing, street);
      prev = next;
    }
  }

 private:
  void Edge(int from, int to, bool crossing, const std::string& street) {
    const RouteNode& a = world_.route.nodes[from];
    const RouteNode& b = world_.route.nodes[to];
    RouteEdge e;
    e.from = from;
    e.to = to;
    e.length_m = std::hypot((b.position - a.position).norm(), b.elevation_m - a.elevation_m);
    e.speed_limit_mps = crossing ? spec_.crossing_speed_mps : spec_.sidewalk_speed_mps;
    e.stop = crossing;
    e.weight_s = e.length_m / e.speed_limit_mps + (crossing ? spec_.stop_wait_s : 0.0);
    e.street = street;
    world_.route.edges.push_back(e);
  }

  World& world_;
  const RouteSpec& spec_;
  std::map<std::pair<int64_t, int64_t>, int> index_;
};

// Nearest curb side's street name for a sidewalk point.
std::string StreetAt(const World& world, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  std::string name;
  for (const CurbSide& c : world.curb_sides) {
    const Eigen::Vector2d d = c.Direction();
    const double t = std::clamp((p - c.start).dot(d), 0.0, c.Length());
    const double dist = (c.start + d * t - p).norm();
    if (dist < best) {
      best = dist;
      name = c.street;
    }
  }
  return world.spec.loop.polygon_m.empty() ? name : "park path";
}

// Sidewalk pieces between crossings along one straight polyline segment from a to b.
void SegmentWithCrossings(RouteBuilder& builder, const World& world, const Eigen::Vector2d& a,
                          const Eigen::Vector2d& b, const std::vector<Crossing>& crossings) {
  const Eigen::Vector2d dir = (b - a).normalized();
  const double len = (b - a).norm();
  std::vector<std::pair<double, const Crossing*>> on_segment;
  for (const Crossing& c : crossings) {
    const double s0 = (c.from_curb - a).dot(dir), s1 = (c.to_curb - a).dot(dir);
    const double off0 = (c.from_curb - a - dir * s0).norm(), off1 = (c.to_curb - a - dir * s1).norm();
    if (off0 < 1e-6 && off1 < 1e-6 && std::min(s0, s1) > -1e-6 && std::max(s0, s1) < len + 1e-6) {
      on_segment.push_back({std::min(s0, s1), &c});
    }
  }
  std::sort(on_segment.begin(), on_segment.end(), [](auto& x, auto& y) { return x.first < y.first; });
  double s = 0.0;
  for (const auto& [start, c] : on_segment) {
    const double end = std::max((c->from_curb - a).dot(dir), (c->to_curb - a).dot(dir));
    const Eigen::Vector2d p0 = a + dir * s, p1 = a + dir * start, p2 = a + dir * end;
    builder.Path(p0, p1, false, StreetAt(world, (p0 + p1) / 2));
    builder.Path(p1, p2, true, c->street);
    s = end;
  }
  const Eigen::Vector2d p0 = a + dir * s;
  builder.Path(p0, b, false, StreetAt(world, (p0 + b) / 2));
}

}  // namespace

void BuildRouteNetwork(World& world) {
  RouteBuilder builder(world);
  const size_t n = world.loop.size();
  if (world.spec.route.coverage == "loop") {
    for (size_t k = 0; k < n; ++k) SegmentWithCrossings(builder, world, world.loop[k], world.loop[(k + 1) % n], world.crossings);
  } else {
    const std::vector<Crossing> crosswalks = GridCrosswalks(world);
    const double off = world.spec.loop.offset_from_curb_m;
    for (const Block& b : world.blocks) {
      const Eigen::Vector2d lo = b.curb_box.min() + Eigen::Vector2d(off, off), hi = b.curb_box.max() - Eigen::Vector2d(off, off);
      const Eigen::Vector2d ring[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
      for (int k = 0; k < 4; ++k) builder.Path(ring[k], ring[(k + 1) % 4], false, StreetAt(world, (ring[k] + ring[(k + 1) % 4]) / 2));
    }
    for (const Crossing& c : crosswalks) {
      const Eigen::Vector2d d = (c.to_curb - c.from_curb).normalized();
      builder.Path(c.from_curb - d * off, c.from_curb, false, StreetAt(world, c.from_curb));
      builder.Path(c.from_curb, c.to_curb, true, c.street);
      builder.Path(c.to_curb, c.to_curb + d * off, false, StreetAt(world, c.to_curb));
    }
  }

  // Destinations snap to the nearest node.
  for (size_t i = 0; i < world.spec.destinations.size(); ++i) {
    const DestinationSpec& d = world.spec.destinations[i];
    const Eigen::Vector2d p = world.LoopPoint(d.loop_fraction * world.loop_length_m);
    int best = 0;
    for (const RouteNode& node : world.route.nodes) {
      if ((node.position - p).squaredNorm() < (world.route.nodes[best].position - p).squaredNorm()) best = node.id;
    }
    world.route.destinations.push_back({static_cast<int>(i) + 1, d.name, best, world.route.nodes[best].position});
  }

  // Closures: loop edges on the shorter arc between the two destinations.
  for (const ClosureSpec& c : world.spec.closures) {
    double s0 = world.spec.destinations[c.between[0] - 1].loop_fraction * world.loop_length_m;
    double s1 = world.spec.destinations[c.between[1] - 1].loop_fraction * world.loop_length_m;
    if (s0 > s1) std::swap(s0, s1);
    const bool wrap = s1 - s0 > world.loop_length_m / 2;  // the short way passes the loop's start
    for (RouteEdge& e : world.route.edges) {
      const Eigen::Vector2d mid = (world.route.nodes[e.from].position + world.route.nodes[e.to].position) / 2;
      const auto [s, dist] = world.NearestOnLoop(mid);
      if (dist > 0.05) continue;
      if (wrap ? (s <= s0 || s >= s1) : (s >= s0 && s <= s1)) e.closed = true;
    }
  }
}

std::optional<std::vector<int>> ShortestPath(const RouteNetwork& route, int start, int goal) {
  const size_t n = route.nodes.size();
  std::vector<std::vector<const RouteEdge*>> out(n);
  for (const RouteEdge& e : route.edges) {
    if (!e.closed) out[e.from].push_back(&e);
  }
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  dist[start] = 0;
  queue.push({0.0, start});
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    if (u == goal) break;
    for (const RouteEdge* e : out[u]) {
      if (d + e->weight_s < dist[e->to]) {
        dist[e->to] = d + e->weight_s;
        prev[e->to] = u;
        queue.push({dist[e->to], e->to});
      }
    }
  }
  if (!std::isfinite(dist[goal])) return std::nullopt;
  std::vector<int> path;
  for (int v = goal; v != -1; v = prev[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace sws::worlds
