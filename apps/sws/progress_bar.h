// A one-line progress bar on stderr, drawn only when stdout is a terminal (so logs and pipes get
// clean output) and redrawn at most ten times a second.
#pragma once

#include <chrono>
#include <string>

namespace sws::app {

class ProgressBar {
 public:
  // `unit` labels the quantities ("m", "frames").
  ProgressBar(std::string label, std::string unit);
  ~ProgressBar();  // finishes the line
  void Update(double done, double total);

 private:
  std::string label_, unit_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace sws::app
