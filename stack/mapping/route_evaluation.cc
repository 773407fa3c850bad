#include "stack/mapping/route_evaluation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <tuple>

#include "stack/common/rounding.h"
#include "stack/common/segment_distance.h"

namespace sws::mapping {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSampleStepM = 0.25;  // along edges, for the Hausdorff distance
constexpr double kWeightToleranceS = 1e-3;  // files round lengths and weights to 1e-4

struct Segment {
  Eigen::Vector2d a, b;
};

double SegmentDistance(const Eigen::Vector2d& p, const Segment& s) { return sws::SegmentDistance(p, s.a, s.b); }

// Each stretch once (the edges from the lower node id; a lone one-way edge too).
std::vector<Segment> Stretches(const RouteNetwork& r) {
  std::set<std::pair<int, int>> seen;
  std::vector<Segment> out;
  for (const RouteEdge& e : r.edges) {
    if (!seen.insert({std::min(e.from, e.to), std::max(e.from, e.to)}).second) continue;
    out.push_back({r.nodes[e.from].position_m, r.nodes[e.to].position_m});
  }
  return out;
}

// Largest distance from points along `from` (every kSampleStepM, and its nodes) to `to`.
double DirectedHausdorff(const RouteNetwork& from, const std::vector<Segment>& to) {
  if (to.empty()) return from.nodes.empty() ? 0.0 : kInf;
  const auto nearest = [&](const Eigen::Vector2d& p) {
    double best = kInf;
    for (const Segment& s : to) best = std::min(best, SegmentDistance(p, s));
    return best;
  };
  double worst = 0.0;
  for (const RouteNode& n : from.nodes) worst = std::max(worst, nearest(n.position_m));
  for (const Segment& s : Stretches(from)) {
    const int steps = static_cast<int>(std::ceil((s.b - s.a).norm() / kSampleStepM));
    for (int k = 1; k < steps; ++k) worst = std::max(worst, nearest(s.a + (s.b - s.a) * (static_cast<double>(k) / steps)));
  }
  return worst;
}

std::vector<std::pair<int, int>> Crossings(const RouteNetwork& r) {
  std::set<std::pair<int, int>> out;
  for (const RouteEdge& e : r.edges)
    if (e.stop) out.insert({std::min(e.from, e.to), std::max(e.from, e.to)});
  return {out.begin(), out.end()};
}

double Length(const RouteNetwork& r) {
  std::set<std::pair<int, int>> seen;
  double sum = 0.0;
  for (const RouteEdge& e : r.edges)
    if (seen.insert({std::min(e.from, e.to), std::max(e.from, e.to)}).second) sum += e.length_m;
  return sum;
}

// Whether weights are length / speed (+ one common stop wait); the wait, -1 without stop edges.
std::pair<bool, double> StopWait(const RouteNetwork& r) {
  std::vector<double> waits;
  bool ok = true;
  for (const RouteEdge& e : r.edges) {
    const double extra = e.weight_s - e.length_m / e.speed_limit_mps;
    if (e.stop) waits.push_back(extra);
    else ok = ok && std::abs(extra) <= kWeightToleranceS;
  }
  if (waits.empty()) return {ok, -1.0};
  std::sort(waits.begin(), waits.end());
  const double wait = waits[waits.size() / 2];
  for (double w : waits) ok = ok && std::abs(w - wait) <= kWeightToleranceS;
  return {ok && wait >= -kWeightToleranceS, wait};
}

}  // namespace

bool IsStronglyConnected(const RouteNetwork& route) {
  const size_t n = route.nodes.size();
  if (n == 0) return false;
  const auto reaches_all = [&](bool forward) {
    std::vector<std::vector<int>> next(n);
    for (const RouteEdge& e : route.edges) next[forward ? e.from : e.to].push_back(forward ? e.to : e.from);
    std::vector<bool> seen(n, false);
    std::vector<int> stack{0};
    seen[0] = true;
    size_t count = 1;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int v : next[u])
        if (!seen[v]) {
          seen[v] = true;
          ++count;
          stack.push_back(v);
        }
    }
    return count == n;
  };
  return reaches_all(true) && reaches_all(false);
}

RouteScore ScoreRoute(const RouteNetwork& route, const RouteNetwork& truth, const RouteScoreConfig& config) {
  RouteScore s;
  s.config = config;
  const double tol = config.distance_tolerance_m;
  const auto count = [](const RouteNetwork& r, bool RouteEdge::*flag) {
    return static_cast<int>(std::count_if(r.edges.begin(), r.edges.end(), [&](const RouteEdge& e) { return e.*flag; }));
  };
  s.nodes = static_cast<int>(route.nodes.size());
  s.edges = static_cast<int>(route.edges.size());
  s.stop_edges = count(route, &RouteEdge::stop);
  s.closed_edges = count(route, &RouteEdge::closed);
  s.truth_nodes = static_cast<int>(truth.nodes.size());
  s.truth_edges = static_cast<int>(truth.edges.size());
  s.truth_stop_edges = count(truth, &RouteEdge::stop);
  s.truth_closed_edges = count(truth, &RouteEdge::closed);

  s.truth_to_route_max_m = DirectedHausdorff(truth, Stretches(route));
  s.route_to_truth_max_m = DirectedHausdorff(route, Stretches(truth));
  s.hausdorff_m = std::max(s.truth_to_route_max_m, s.route_to_truth_max_m);

  // Crossings: closest pairs first, each at most once.
  const std::vector<std::pair<int, int>> ours = Crossings(route), theirs = Crossings(truth);
  s.crossings = static_cast<int>(ours.size());
  s.truth_crossings = static_cast<int>(theirs.size());
  struct Pair {
    double error;
    size_t truth, ours;
  };
  std::vector<Pair> pairs;
  for (size_t t = 0; t < theirs.size(); ++t) {
    const Eigen::Vector2d& A = truth.nodes[theirs[t].first].position_m;
    const Eigen::Vector2d& B = truth.nodes[theirs[t].second].position_m;
    CrossingScore detail;
    detail.truth_from = theirs[t].first;
    detail.truth_to = theirs[t].second;
    for (size_t g = 0; g < ours.size(); ++g) {
      const Eigen::Vector2d& a = route.nodes[ours[g].first].position_m;
      const Eigen::Vector2d& b = route.nodes[ours[g].second].position_m;
      const double e = std::min(std::max((a - A).norm(), (b - B).norm()), std::max((a - B).norm(), (b - A).norm()));
      pairs.push_back({e, t, g});
      if (detail.error_m < 0 || e < detail.error_m) {
        detail.error_m = e;
        detail.from = ours[g].first;
        detail.to = ours[g].second;
      }
    }
    s.crossing_details.push_back(detail);
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
    return x.error != y.error ? x.error < y.error : std::pair(x.truth, x.ours) < std::pair(y.truth, y.ours);
  });
  std::vector<bool> truth_used(theirs.size(), false), ours_used(ours.size(), false);
  for (const Pair& p : pairs) {
    if (p.error > tol || truth_used[p.truth] || ours_used[p.ours]) continue;
    truth_used[p.truth] = ours_used[p.ours] = true;
    CrossingScore& d = s.crossing_details[p.truth];
    d.found = true;
    d.error_m = p.error;
    d.from = ours[p.ours].first;
    d.to = ours[p.ours].second;
    ++s.crossings_found;
    s.crossing_max_error_m = std::max(s.crossing_max_error_m, p.error);
  }
  s.crossings_missed = s.truth_crossings - s.crossings_found;
  s.crossings_extra = s.crossings - s.crossings_found;

  s.length_m = Length(route);
  s.truth_length_m = Length(truth);
  s.length_error_fraction = s.truth_length_m > 0 ? std::abs(s.length_m - s.truth_length_m) / s.truth_length_m : kInf;

  s.strongly_connected = IsStronglyConnected(route);
  s.truth_strongly_connected = IsStronglyConnected(truth);

  for (const RouteEdge& e : route.edges) {
    const Eigen::Vector2d a = route.nodes[e.from].position_m, b = route.nodes[e.to].position_m;
    const Eigen::Vector2d mid = (a + b) / 2;
    const RouteEdge* nearest = nullptr;
    double best = kInf;
    for (const RouteEdge& t : truth.edges) {
      const Segment seg{truth.nodes[t.from].position_m, truth.nodes[t.to].position_m};
      if ((seg.b - seg.a).dot(b - a) <= 0) continue;  // the other way
      const double d = SegmentDistance(mid, seg);
      if (d < best) {
        best = d;
        nearest = &t;
      }
    }
    if (!nearest || nearest->stop != e.stop || std::abs(nearest->speed_limit_mps - e.speed_limit_mps) > 1e-6) ++s.semantic_mismatches;
  }

  std::tie(s.weights_consistent, s.stop_wait_s) = StopWait(route);
  std::tie(std::ignore, s.truth_stop_wait_s) = StopWait(truth);

  auto& f = s.failures;
  if (route.nodes.empty()) f.push_back("the route is empty");
  if (!(s.hausdorff_m <= tol)) f.push_back(fmt::format("hausdorff_m {:.3f} > {} m", s.hausdorff_m, tol));
  if (s.crossings_missed > 0) f.push_back(fmt::format("{} of {} truth crossings not found within {} m", s.crossings_missed, s.truth_crossings, tol));
  if (s.crossings_extra > 0) f.push_back(fmt::format("{} crossings that the truth does not have", s.crossings_extra));
  if (!(s.length_error_fraction <= config.length_tolerance_fraction))
    f.push_back(fmt::format("length {:.1f} m vs truth {:.1f} m: {:.2f} % off (> {} %)", s.length_m, s.truth_length_m,
                            100 * s.length_error_fraction, 100 * config.length_tolerance_fraction));
  if (!s.strongly_connected) f.push_back("not strongly connected");
  if (s.semantic_mismatches > 0) f.push_back(fmt::format("{} edges differ from the truth in stop or speed limit", s.semantic_mismatches));
  if (!s.weights_consistent) f.push_back("weights are not length / speed limit + one stop wait");
  if (s.stop_wait_s >= 0 && s.truth_stop_wait_s >= 0 && std::abs(s.stop_wait_s - s.truth_stop_wait_s) > kWeightToleranceS)
    f.push_back(fmt::format("stop wait {} s vs truth {} s", s.stop_wait_s, s.truth_stop_wait_s));
  s.matches_truth = f.empty();
  return s;
}

io::Json ToJson(const RouteScore& s) {
  io::Json crossings = io::Json::array();
  for (const CrossingScore& c : s.crossing_details)
    crossings.push_back({{"truth_from", c.truth_from}, {"truth_to", c.truth_to}, {"from", c.from}, {"to", c.to},
                         {"error_m", RoundTo(c.error_m, 1e-4)}, {"found", c.found}});
  const auto finite = [](double v) { return std::isfinite(v) ? io::Json(RoundTo(v, 1e-4)) : io::Json(); };
  return {{"matches_truth", s.matches_truth},
          {"failures", s.failures},
          {"distance_tolerance_m", s.config.distance_tolerance_m},
          {"length_tolerance_fraction", s.config.length_tolerance_fraction},
          {"nodes", s.nodes},
          {"edges", s.edges},
          {"stop_edges", s.stop_edges},
          {"closed_edges", s.closed_edges},
          {"truth_nodes", s.truth_nodes},
          {"truth_edges", s.truth_edges},
          {"truth_stop_edges", s.truth_stop_edges},
          {"truth_closed_edges", s.truth_closed_edges},
          {"hausdorff_m", finite(s.hausdorff_m)},
          {"truth_to_route_max_m", finite(s.truth_to_route_max_m)},
          {"route_to_truth_max_m", finite(s.route_to_truth_max_m)},
          {"crossings", s.crossings},
          {"truth_crossings", s.truth_crossings},
          {"crossings_found", s.crossings_found},
          {"crossings_missed", s.crossings_missed},
          {"crossings_extra", s.crossings_extra},
          {"crossing_max_error_m", RoundTo(s.crossing_max_error_m, 1e-4)},
          {"crossing_details", crossings},
          {"length_m", RoundTo(s.length_m, 1e-4)},
          {"truth_length_m", RoundTo(s.truth_length_m, 1e-4)},
          {"length_error_fraction", finite(s.length_error_fraction)},
          {"strongly_connected", s.strongly_connected},
          {"truth_strongly_connected", s.truth_strongly_connected},
          {"semantic_mismatches", s.semantic_mismatches},
          {"weights_consistent", s.weights_consistent},
          {"stop_wait_s", RoundTo(s.stop_wait_s, 1e-4)},
          {"truth_stop_wait_s", RoundTo(s.truth_stop_wait_s, 1e-4)}};
}

}  // namespace sws::mapping
