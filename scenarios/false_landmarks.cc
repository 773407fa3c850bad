#include "scenarios/false_landmarks.h"

#include <algorithm>
#include <cmath>

#include "stack/common/random.h"

namespace sws::scenarios {

mapping::LandmarkMap WithFalseLandmarks(const mapping::LandmarkMap& map, const worlds::World& world, double fraction,
                                        uint64_t seed) {
  using worlds::DistractorType;
  std::vector<Eigen::Vector2d> candidates;
  for (const worlds::Distractor& d : world.distractors) {
    const bool pole_like = d.type == DistractorType::kFacadeCorner || d.type == DistractorType::kWindowSupport ||
                           d.type == DistractorType::kDoorSupport || d.type == DistractorType::kFencePost;
    const bool free = std::none_of(map.begin(), map.end(), [&](const mapping::Landmark& l) {
      return (l.position_m - d.position).norm() < 0.5;
    });
    if (pole_like && free) candidates.push_back(d.position);
  }
  RandomStream random(seed, "false_landmarks");
  for (size_t i = candidates.size(); i > 1; --i)
    std::swap(candidates[i - 1], candidates[static_cast<size_t>(random.UniformInt(0, static_cast<int64_t>(i) - 1))]);
  const size_t wanted = static_cast<size_t>(std::lround(fraction * static_cast<double>(map.size())));
  mapping::LandmarkMap out = map;
  int next_id = 0;
  for (const mapping::Landmark& l : map) next_id = std::max(next_id, l.id + 1);
  // As certain as the map's median landmark, so nothing marks them out.
  std::vector<double> variances;
  for (const mapping::Landmark& l : map) variances.push_back(0.5 * l.covariance_m2.trace());
  std::sort(variances.begin(), variances.end());
  const double variance = variances.empty() ? 0.0 : variances[variances.size() / 2];
  for (size_t i = 0; i < std::min(wanted, candidates.size()); ++i) {
    mapping::Landmark l;
    l.id = next_id++;
    l.position_m = candidates[i];
    l.covariance_m2 = Eigen::Matrix2d::Identity() * variance;
    l.signature_m = random.Uniform(0.04, 0.12);
    l.signature_sigma_m = 0.05;
    out.push_back(l);
  }
  return out;
}

}  // namespace sws::scenarios
