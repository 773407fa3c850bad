#include "stack/localization/health_window.h"

#include <algorithm>

namespace sws::localization {

void HealthWindow::Add(Entry entry) {
  entries_.push_back(std::move(entry));
  while (static_cast<int>(entries_.size()) > updates_) entries_.pop_front();
}

HealthWindow::Summary HealthWindow::Summarize() const {
  Summary s;
  int matched = 0;
  double nis_sum = 0.0;
  std::vector<int> expected, seen;  // distinct landmarks over the window
  for (const Entry& e : entries_) {
    s.observations += e.observations, matched += e.associated, nis_sum += e.nis_sum;
    expected.insert(expected.end(), e.expected.begin(), e.expected.end());
    seen.insert(seen.end(), e.seen.begin(), e.seen.end());
  }
  for (std::vector<int>* ids : {&expected, &seen}) {
    std::sort(ids->begin(), ids->end());
    ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  }
  s.expected = static_cast<int>(expected.size());
  int seen_expected = 0;
  for (int j : expected) seen_expected += std::binary_search(seen.begin(), seen.end(), j);
  s.associated_fraction = s.observations > 0 ? static_cast<double>(matched) / s.observations : 0.0;
  s.seen_fraction = s.expected > 0 ? static_cast<double>(seen_expected) / s.expected : 0.0;
  s.mean_nis = matched > 0 ? nis_sum / matched : 0.0;
  return s;
}

}  // namespace sws::localization
