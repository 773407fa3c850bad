#include "stack/mapping/route_generation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include <Eigen/Eigenvalues>

#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/common/segment_distance.h"

namespace sws::mapping {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Motion between samples below this is jitter while standing still (m).
constexpr double kMinMoveM = 0.02;

// The drive as a profile: xy, elevation and xy path length s from the start (m).
struct ProfilePoint {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double z = 0.0;
  double s = 0.0;
};
using Profile = std::vector<ProfilePoint>;

// Points every `spacing` of path length (the last one at the end of the drive).
Profile Resample(const PoseTrack& track, double spacing) {
  Profile kept;
  for (const PoseSample& p : track.samples()) {
    const Eigen::Vector2d xy = p.state.head<2>();
    if (!kept.empty() && (xy - kept.back().xy).norm() < kMinMoveM) continue;
    const double s = kept.empty() ? 0.0 : kept.back().s + (xy - kept.back().xy).norm();
    kept.push_back({xy, p.state(2), s});
  }
  Profile out;
  if (kept.size() < 2) return out;
  const double total = kept.back().s;
  const auto n = static_cast<size_t>(std::floor(total / spacing));
  size_t j = 0;
  for (size_t k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) * spacing;
    while (j + 2 < kept.size() && kept[j + 1].s < s) ++j;
    const ProfilePoint& a = kept[j];
    const ProfilePoint& b = kept[j + 1];
    const double t = std::clamp((s - a.s) / std::max(b.s - a.s, 1e-12), 0.0, 1.0);
    out.push_back({a.xy + t * (b.xy - a.xy), a.z + t * (b.z - a.z), s});
  }
  if (total - out.back().s > spacing / 2) out.push_back(kept.back());
  else if (out.size() > 1) out.back() = kept.back();
  return out;
}

double PolylineDistance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& line) {
  if (line.size() == 1) return (p - line[0]).norm();
  double best = kInf;
  for (size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, SegmentDistance(p, line[i], line[i + 1]));
  return best;
}

// Cuts a looping drive at its closest approach to the start after half its length and appends
// the start, so the last stretch closes the loop. False (profile untouched) when not a loop.
bool CloseLoop(Profile& p, const RouteGenerationConfig& config) {
  const double total = p.back().s;
  if (total < 3 * config.waypoint_spacing_m) return false;
  size_t best = 0;
  double best_d = kInf;
  for (size_t i = 0; i < p.size(); ++i) {
    const double d = (p[i].xy - p[0].xy).norm();
    if (p[i].s >= total / 2 && d <= config.loop_closure_radius_m && d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (best == 0) return false;
  double area2 = 0.0;  // shoelace, twice the signed area
  for (size_t i = 0; i <= best; ++i) {
    const Eigen::Vector2d& a = p[i].xy;
    const Eigen::Vector2d& b = p[i == best ? 0 : i + 1].xy;
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  if (std::abs(area2) / 2 < config.loop_closure_radius_m * p[best].s) return false;
  p.resize(best + 1);
  while (p.size() > 2 && (p.back().xy - p[0].xy).norm() < config.sample_spacing_m / 2) p.pop_back();
  ProfilePoint start = p[0];
  start.s = p.back().s + (p.back().xy - p[0].xy).norm();
  p.push_back(start);
  return true;
}

// Takes out the rider's swerves (around a pedestrian, a bench): each point's x and y become the
// medians over the points within window_m / 2 of path length on either side. A swerve shorter
// than half the window is outvoted; a corner keeps its place (on an L, half the window on
// either leg shares the corner's x or y). Closed profiles (last point = first) wrap around.
void RemoveSwerves(Profile& p, double window_m, double spacing_m, bool closed) {
  const int n = static_cast<int>(closed ? p.size() - 1 : p.size());
  const int r = static_cast<int>(std::lround(window_m / 2 / spacing_m));
  if (r < 1 || n < 3) return;
  std::vector<Eigen::Vector2d> smoothed(static_cast<size_t>(n));
  std::vector<double> xs, ys;
  for (int i = 0; i < n; ++i) {
    const int reach = closed ? std::min(r, (n - 1) / 2) : std::min({r, i, n - 1 - i});
    xs.clear();
    ys.clear();
    for (int j = i - reach; j <= i + reach; ++j) {
      const Eigen::Vector2d& q = p[static_cast<size_t>((j % n + n) % n)].xy;
      xs.push_back(q.x());
      ys.push_back(q.y());
    }
    const auto mid = xs.size() / 2;
    std::nth_element(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(mid), xs.end());
    std::nth_element(ys.begin(), ys.begin() + static_cast<std::ptrdiff_t>(mid), ys.end());
    smoothed[static_cast<size_t>(i)] = {xs[mid], ys[mid]};
  }
  for (int i = 0; i < n; ++i) p[static_cast<size_t>(i)].xy = smoothed[static_cast<size_t>(i)];
  if (closed) p.back().xy = p.front().xy;
}

// Restores the street corners the rider rounded: where the drive turns by at least
// corner_min_turn_rad within corner_arc_m, the straight legs before and after the arc (each
// corner_leg_m long) are fitted with lines and the arc is replaced by the two legs meeting at
// their intersection (when it lies within corner_max_shift_m of the arc). A sidewalk corner is a
// corner; a tricycle cannot turn on the spot, a wheelchair can.
void SharpenCorners(Profile& p, const RouteGenerationConfig& c, bool closed) {
  const int n = static_cast<int>(closed ? p.size() - 1 : p.size());
  const int arc = static_cast<int>(std::lround(c.corner_arc_m / 2 / c.sample_spacing_m));
  const int leg = static_cast<int>(std::lround(c.corner_leg_m / c.sample_spacing_m));
  if (arc < 1 || n < 2 * (arc + leg) + 1) return;
  const auto at = [&](int i) -> Eigen::Vector2d& { return p[static_cast<size_t>(closed ? (i % n + n) % n : i)].xy; };
  const auto heading = [&](int a, int b) {
    const Eigen::Vector2d d = at(b) - at(a);
    return std::atan2(d.y(), d.x());
  };
  const auto turn_at = [&](int i) { return std::abs(WrapAngle(heading(i, i + arc) - heading(i - arc, i))); };
  // A line through the points [a, b]: a point on it and its direction.
  const auto fit = [&](int a, int b) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i = a; i <= b; ++i) mean += at(i);
    mean /= (b - a + 1);
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (int i = a; i <= b; ++i) cov += (at(i) - mean) * (at(i) - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    Eigen::Vector2d dir = eig.eigenvectors().col(1);
    if (dir.dot(at(b) - at(a)) < 0) dir = -dir;
    return std::pair(mean, dir);
  };
  const int first = closed ? 0 : arc + leg, last = closed ? n - 1 : n - 1 - arc - leg;
  std::vector<int> corners;
  for (int i = first; i <= last; ++i) {
    const double t = turn_at(i);
    if (t < c.corner_min_turn_rad) continue;
    bool peak = true;  // the sharpest point of its turn
    for (int j = i - arc; j <= i + arc && peak; ++j) {
      if (j == i || (!closed && (j < first || j > last))) continue;
      const double u = turn_at(j);
      peak = u < t || (u == t && j > i);
    }
    if (peak) corners.push_back(i);
  }
  for (int i : corners) {
    const auto [pa, da] = fit(i - arc - leg, i - arc);
    const auto [pb, db] = fit(i + arc, i + arc + leg);
    const double cross = da.x() * db.y() - da.y() * db.x();
    if (std::abs(cross) < std::sin(c.corner_min_turn_rad)) continue;
    const double u = ((pb - pa).x() * db.y() - (pb - pa).y() * db.x()) / cross;  // pa + u da = corner
    const Eigen::Vector2d corner = pa + u * da;
    if ((corner - at(i)).norm() > c.corner_max_shift_m) continue;
    const Eigen::Vector2d from = at(i - arc), to = at(i + arc);
    for (int j = i - arc + 1; j < i + arc; ++j) {
      const double f = static_cast<double>(j - (i - arc)) / (2 * arc);
      at(j) = f <= 0.5 ? Eigen::Vector2d(from + (corner - from) * (2 * f)) : Eigen::Vector2d(corner + (to - corner) * (2 * f - 1));
    }
  }
  if (closed) p.back().xy = p.front().xy;
}

// Maximum (or minimum) of v over [k - r, k + r] for every k, in O(n) (monotone queue).
std::vector<double> SlidingExtreme(const std::vector<double>& v, size_t r, bool maximum) {
  std::vector<double> out(v.size());
  std::deque<size_t> queue;  // indices whose values are monotone from the front
  size_t next = 0;
  for (size_t k = 0; k < v.size(); ++k) {
    const size_t hi = std::min(v.size() - 1, k + r);
    for (; next <= hi; ++next) {
      while (!queue.empty() && (maximum ? v[next] >= v[queue.back()] : v[next] <= v[queue.back()])) queue.pop_back();
      queue.push_back(next);
    }
    const size_t lo = k >= r ? k - r : 0;
    while (queue.front() < lo) queue.pop_front();
    out[k] = v[queue.front()];
  }
  return out;
}

// Nearest profile index to path length s.
size_t IndexAt(const Profile& p, double s) {
  const auto it = std::lower_bound(p.begin(), p.end(), s, [](const ProfilePoint& q, double v) { return q.s < v; });
  if (it == p.end()) return p.size() - 1;
  const auto i = static_cast<size_t>(it - p.begin());
  return (i > 0 && s - p[i - 1].s < p[i].s - s) ? i - 1 : i;
}

// Dips of the elevation profile shaped like a crossing: a ramp down, a stretch of street, a
// ramp up. The fill of the profile's morphological closing (a flat element longer than any
// crossing) is the depth below the lower of the two sides; monotone stretches (grades, and the
// kinks where a grade levels off at a corner) have none.
std::vector<RouteCrossing> SuggestCrossings(const Profile& p, const RouteGenerationConfig& c) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  std::vector<double> z(p.size());
  for (size_t i = 0; i < p.size(); ++i) z[i] = p[i].z;
  const auto r = static_cast<size_t>(std::ceil((c.crossing_max_length_m / 2 + c.ramp_max_width_m) / c.sample_spacing_m));
  const std::vector<double> closing = SlidingExtreme(SlidingExtreme(z, r, true), r, false);
  std::vector<double> fill(p.size());
  for (size_t i = 0; i < p.size(); ++i) fill[i] = closing[i] - z[i];

  std::vector<RouteCrossing> out;
  const double threshold = c.crossing_min_depth_m / 2;
  for (std::ptrdiff_t k = 0; k < n;) {
    if (fill[k] <= threshold) {
      ++k;
      continue;
    }
    const std::ptrdiff_t a = k;
    while (k < n && fill[k] > threshold) ++k;
    const std::ptrdiff_t b = k - 1;
    if (a == 0 || k == n) continue;  // the drive starts or ends in it: one wall only
    const double depth = *std::max_element(fill.begin() + a, fill.begin() + b + 1);
    if (depth < c.crossing_min_depth_m || depth > c.crossing_max_depth_m) continue;
    // Path length where the fill first (down ramp) or last (up ramp) reaches `level`.
    const auto down = [&](double level) {
      std::ptrdiff_t i = a;
      while (i > 0 && fill[i] >= level) --i;
      while (fill[i] < level) ++i;
      if (i == 0) return p[0].s;
      const double t = (level - fill[i - 1]) / (fill[i] - fill[i - 1]);
      return p[i - 1].s + t * (p[i].s - p[i - 1].s);
    };
    const auto up = [&](double level) {
      std::ptrdiff_t i = b;
      while (i + 1 < n && fill[i] >= level) ++i;
      while (fill[i] < level) --i;
      if (i == n - 1) return p[n - 1].s;
      const double t = (fill[i] - level) / (fill[i] - fill[i + 1]);
      return p[i].s + t * (p[i + 1].s - p[i].s);
    };
    if (down(0.75 * depth) - down(0.25 * depth) > c.ramp_max_width_m) continue;
    if (up(0.25 * depth) - up(0.75 * depth) > c.ramp_max_width_m) continue;
    // The landings: level stretches just outside both walls, clear of their feet.
    const auto rise = [&](double s0, double s1) {
      double lo = kInf, hi = -kInf;
      for (size_t i = IndexAt(p, s0); i < p.size() && p[i].s <= s1; ++i) {
        if (p[i].s < s0) continue;
        lo = std::min(lo, p[i].z);
        hi = std::max(hi, p[i].z);
      }
      return hi >= lo ? hi - lo : kInf;
    };
    constexpr double kLandingGapM = 0.5;
    if (rise(p[a].s - kLandingGapM - c.landing_length_m, p[a].s - kLandingGapM) > c.landing_max_rise_m) continue;
    if (rise(p[b].s + kLandingGapM, p[b].s + kLandingGapM + c.landing_length_m) > c.landing_max_rise_m) continue;
    RouteCrossing x;
    x.source = "suggested";
    x.start_s_m = std::max(0.0, down(0.5 * depth) + c.attitude_lead_m - c.curb_ramp_length_m / 2);
    x.end_s_m = std::min(p.back().s, up(0.5 * depth) + c.attitude_lead_m + c.curb_ramp_length_m / 2);
    x.depth_m = depth;
    const double length = x.end_s_m - x.start_s_m;
    if (length < c.crossing_min_length_m || length > c.crossing_max_length_m) continue;
    if (!out.empty() && x.start_s_m < out.back().end_s_m) continue;  // dips closer than their ramps
    out.push_back(x);
  }
  return out;
}

// The profile index nearest to xy; InputError when further than annotation_snap_m.
size_t Snap(const Profile& p, const Eigen::Vector2d& xy, const RouteGenerationConfig& c, const std::string& what) {
  size_t best = 0;
  for (size_t i = 1; i < p.size(); ++i)
    if ((p[i].xy - xy).squaredNorm() < (p[best].xy - xy).squaredNorm()) best = i;
  const double d = (p[best].xy - xy).norm();
  if (d > c.annotation_snap_m)
    throw InputError(fmt::format("{} ({:.2f}, {:.2f}) is {:.1f} m from the drive (more than route.annotation_snap_m = {} m)",
                                 what, xy.x(), xy.y(), d, c.annotation_snap_m));
  return best;
}

void ApplyCrossingAnnotations(const Profile& p, const RouteAnnotations& annotations, const RouteGenerationConfig& c,
                              RouteNetwork& net) {
  std::vector<RouteCrossing>& crossings = net.crossings;
  for (const CrossingRemoval& r : annotations.removals) {
    size_t best = crossings.size();
    double best_d = kInf;
    for (size_t i = 0; i < crossings.size(); ++i) {
      const double d = SegmentDistance(r.at_m, crossings[i].start_m, crossings[i].end_m);
      if (crossings[i].source == "suggested" && d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (best == crossings.size() || best_d > r.radius_m)
      throw InputError(fmt::format("{}: no suggested crossing within radius_m = {} m of ({:.2f}, {:.2f}){}", r.where,
                                   r.radius_m, r.at_m.x(), r.at_m.y(),
                                   best == crossings.size() ? std::string(" (none left)") : fmt::format(" (the nearest is {:.1f} m away)", best_d)));
    crossings.erase(crossings.begin() + static_cast<std::ptrdiff_t>(best));
    ++net.removed_crossings;
  }
  for (const CrossingAnnotation& a : annotations.crossings) {
    size_t i0 = Snap(p, a.from_m, c, a.where + ": from");
    size_t i1 = Snap(p, a.to_m, c, a.where + ": to");
    if (i0 > i1) std::swap(i0, i1);
    if (p[i1].s - p[i0].s < 0.5)
      throw InputError(a.where + ": from and to snap to the same place on the drive (less than 0.5 m apart)");
    RouteCrossing x;
    x.source = "annotated";
    x.name = a.name;
    x.start_s_m = p[i0].s;
    x.end_s_m = p[i1].s;
    x.stop = a.stop;
    x.speed_limit_mps = std::isnan(a.speed_limit_mps) ? c.crossing_speed_mps : a.speed_limit_mps;
    x.street = a.street;
    for (auto it = crossings.begin(); it != crossings.end();) {
      if (it->start_s_m < x.end_s_m && it->end_s_m > x.start_s_m) {
        if (it->source == "annotated")
          throw InputError(fmt::format("{}: overlaps the annotated crossing '{}'", a.where, it->name));
        it = crossings.erase(it);
        ++net.removed_crossings;
      } else {
        ++it;
      }
    }
    crossings.push_back(x);
    ++net.annotated_crossings;
  }
  std::sort(crossings.begin(), crossings.end(), [](const RouteCrossing& x, const RouteCrossing& y) { return x.start_s_m < y.start_s_m; });
}

// Douglas-Peucker: adds to `keep` the indices strictly inside (a, b) needed so that every point
// of the profile between a and b lies within tolerance of the polyline through the kept ones.
void Simplify(const Profile& p, size_t a, size_t b, double tolerance, std::vector<size_t>& keep) {
  std::vector<std::pair<size_t, size_t>> pending{{a, b}};
  while (!pending.empty()) {
    const auto [i, j] = pending.back();
    pending.pop_back();
    double worst = -1.0;
    size_t m = i;
    for (size_t k = i + 1; k < j; ++k) {
      const double d = SegmentDistance(p[k].xy, p[i].xy, p[j].xy);
      if (d > worst) {
        worst = d;
        m = k;
      }
    }
    if (worst > tolerance) {
      keep.push_back(m);
      pending.push_back({i, m});
      pending.push_back({m, j});
    }
  }
}

}  // namespace

double EdgeWeightS(const RouteEdge& edge, double stop_wait_s) {
  SWS_CHECK(edge.speed_limit_mps > 0, "edge without a speed limit");
  return edge.length_m / edge.speed_limit_mps + (edge.stop ? stop_wait_s : 0.0);
}

RouteNetwork GenerateRoute(const PoseTrack& track, const RouteGenerationConfig& config, const RouteAnnotations& annotations) {
  RouteNetwork net;
  Profile p = Resample(track, config.sample_spacing_m);
  if (p.size() < 2) return net;
  net.closed_loop = CloseLoop(p, config);
  RemoveSwerves(p, config.swerve_window_m, config.sample_spacing_m, net.closed_loop);
  SharpenCorners(p, config, net.closed_loop);
  net.drive_length_m = p.back().s;

  if (config.suggest_crossings) net.crossings = SuggestCrossings(p, config);
  for (RouteCrossing& x : net.crossings) {
    x.speed_limit_mps = config.crossing_speed_mps;
    x.start_m = p[IndexAt(p, x.start_s_m)].xy;
    x.end_m = p[IndexAt(p, x.end_s_m)].xy;
  }
  net.suggested_crossings = static_cast<int>(net.crossings.size());
  ApplyCrossingAnnotations(p, annotations, config, net);

  // Waypoints: profile indices in drive order, and for each stretch to the next one the
  // crossing it is (-1: sidewalk). A crossing is one stretch, curb to curb; sidewalk between
  // crossings is split at the Douglas-Peucker corners, then evenly at most the spacing apart.
  std::vector<size_t> waypoints{0};
  std::vector<int> stretch_crossing;
  const auto sidewalk = [&](size_t a, size_t b) {
    if (b <= a) return;
    std::vector<size_t> corners{a, b};
    Simplify(p, a, b, config.max_deviation_m, corners);
    std::sort(corners.begin(), corners.end());
    for (size_t k = 0; k + 1 < corners.size(); ++k) {
      const double s0 = p[corners[k]].s, length = p[corners[k + 1]].s - s0;
      const int steps = std::max(1, static_cast<int>(std::ceil(length / config.waypoint_spacing_m - 1e-9)));
      for (int m = 1; m <= steps; ++m) {
        const size_t i = m == steps ? corners[k + 1] : IndexAt(p, s0 + length * m / steps);
        if (i <= waypoints.back()) continue;
        waypoints.push_back(i);
        stretch_crossing.push_back(-1);
      }
    }
  };
  size_t cursor = 0;
  for (size_t k = 0; k < net.crossings.size(); ++k) {
    RouteCrossing& x = net.crossings[k];
    const size_t i0 = std::max(cursor, IndexAt(p, x.start_s_m)), i1 = IndexAt(p, x.end_s_m);
    SWS_CHECK(i1 > i0, "crossings overlap or are empty");
    sidewalk(cursor, i0);
    waypoints.push_back(i1);
    stretch_crossing.push_back(static_cast<int>(k));
    x.start_s_m = p[i0].s;
    x.end_s_m = p[i1].s;
    x.start_m = p[i0].xy;
    x.end_m = p[i1].xy;
    cursor = i1;
  }
  sidewalk(cursor, p.size() - 1);
  if (net.closed_loop && waypoints.size() < 4) net.closed_loop = false;  // too short to go round

  // Nodes; a loop's last waypoint is its first.
  std::vector<int> node_of(waypoints.size());
  for (size_t m = 0; m < waypoints.size(); ++m) {
    if (net.closed_loop && m + 1 == waypoints.size()) {
      node_of[m] = 0;
      continue;
    }
    const ProfilePoint& q = p[waypoints[m]];
    node_of[m] = static_cast<int>(net.nodes.size());
    net.nodes.push_back({node_of[m], q.xy, q.z});
  }
  for (size_t m = 0; m + 1 < waypoints.size(); ++m) {
    const RouteNode& a = net.nodes[node_of[m]];
    const RouteNode& b = net.nodes[node_of[m + 1]];
    RouteEdge e;
    e.length_m = std::hypot((b.position_m - a.position_m).norm(), b.elevation_m - a.elevation_m);
    if (stretch_crossing[m] >= 0) {
      const RouteCrossing& x = net.crossings[stretch_crossing[m]];
      e.stop = x.stop;
      e.speed_limit_mps = x.speed_limit_mps;
      e.street = x.street;
    } else {
      e.speed_limit_mps = config.sidewalk_speed_mps;
    }
    e.from = a.id;
    e.to = b.id;
    net.edges.push_back(e);
    std::swap(e.from, e.to);
    net.edges.push_back(e);
  }

  std::vector<bool> annotated(net.edges.size(), false);
  for (const StretchAnnotation& s : annotations.stretches) {
    int touched = 0;
    double nearest = kInf;
    for (size_t i = 0; i < net.edges.size(); ++i) {
      RouteEdge& e = net.edges[i];
      const Eigen::Vector2d mid = (net.nodes[e.from].position_m + net.nodes[e.to].position_m) / 2;
      const double d = PolylineDistance(mid, s.points_m);
      nearest = std::min(nearest, d);
      if (d > s.radius_m) continue;
      if (!std::isnan(s.speed_limit_mps)) e.speed_limit_mps = s.speed_limit_mps;
      e.stop = e.stop || s.stop;
      e.closed = e.closed || s.closed;
      if (!s.street.empty()) e.street = s.street;
      annotated[i] = true;
      ++touched;
    }
    if (touched == 0)
      throw InputError(fmt::format("{}: touches no edge of the route (the nearest edge midpoint is {:.1f} m away, radius_m = {} m)",
                                   s.where, nearest, s.radius_m));
  }
  net.annotated_edges = static_cast<int>(std::count(annotated.begin(), annotated.end(), true));
  for (RouteEdge& e : net.edges) e.weight_s = EdgeWeightS(e, config.stop_wait_s);
  return net;
}

}  // namespace sws::mapping
