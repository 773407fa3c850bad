// The particle filter's association health over its last updates (pole_particle_filter.h): what
// the most likely particle associated of what it observed, and which of the map landmarks it
// expected in view it saw, over a window of updates with observations. The filter turns the
// summary into its lost flag and its re-anchoring trigger.
#pragma once

#include <deque>
#include <vector>

namespace sws::localization {

class HealthWindow {
 public:
  // One update, as the most likely particle saw it.
  struct Entry {
    int observations = 0, associated = 0;
    std::vector<int> expected, seen;  // map landmarks in its view, and those it associated
    double nis_sum = 0.0;             // of its associations
  };
  struct Summary {
    int observations = 0;            // over the window
    int expected = 0;                // distinct landmarks expected over the window
    double associated_fraction = 0;  // of the observations
    double seen_fraction = 0;        // of the distinct landmarks expected, those seen at least once
    double mean_nis = 0;             // per association
    // Too few of the observations explained (at least min_observations of them, fewer than
    // min_associated explained) and too few of the landmarks expected seen (at least
    // min_expected of them, fewer than min_seen seen): pole_particle_filter.h's lost flag.
    bool map_unseen(double min_seen) const { return seen_fraction < min_seen; }
    bool lost(int min_observations, double min_associated, int min_expected, double min_seen) const {
      return observations >= min_observations && associated_fraction < min_associated && map_unseen(min_seen) &&
             expected >= min_expected;
    }
  };

  explicit HealthWindow(int updates) : updates_(updates) {}
  void Add(Entry entry);  // forgets the oldest beyond `updates`
  void Clear() { entries_.clear(); }
  Summary Summarize() const;

 private:
  int updates_;
  std::deque<Entry> entries_;
};

}  // namespace sws::localization
