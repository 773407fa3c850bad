#include "scenarios/landmark_subset.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "stack/common/error.h"
#include "stack/common/random.h"

namespace sws::scenarios {

std::vector<size_t> LandmarkSubset(const std::vector<Eigen::Vector2d>& landmarks,
                                   const std::vector<Eigen::Vector2d>& true_poles, double fraction, uint64_t seed,
                                   double match_m) {
  SWS_CHECK(fraction >= 0.0 && fraction <= 1.0, "LandmarkSubset needs a fraction in [0, 1]");
  std::map<std::string, int> uses;  // a second landmark on the same pole gets a name of its own
  std::vector<std::pair<uint64_t, size_t>> keys;
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const Eigen::Vector2d& p = landmarks[i];
    std::string name;
    double nearest = match_m;
    for (size_t k = 0; k < true_poles.size(); ++k) {
      const double d = (true_poles[k] - p).norm();
      if (d <= nearest) {
        nearest = d;
        name = fmt::format("pole {}", k);
      }
    }
    if (name.empty()) name = fmt::format("at {:.1f} {:.1f}", p.x(), p.y());
    name += fmt::format(" #{}", uses[name]++);
    keys.push_back({RandomStream(seed, "landmark_fraction/" + name).NextU64(), i});
  }
  std::sort(keys.begin(), keys.end());
  const size_t kept = static_cast<size_t>(std::lround(fraction * static_cast<double>(landmarks.size())));
  std::vector<size_t> subset;
  for (size_t k = 0; k < kept; ++k) subset.push_back(keys[k].second);
  return subset;
}

}  // namespace sws::scenarios
