#include "apps/sws/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sws::app {

ProgressBar::ProgressBar(std::string label, std::string unit)
    : label_(std::move(label)), unit_(std::move(unit)), enabled_(isatty(STDOUT_FILENO) && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()), last_draw_(start_ - std::chrono::seconds(1)) {}

ProgressBar::~ProgressBar() {
  if (drawn_) std::fputc('\n', stderr);
}

void ProgressBar::Update(double done, double total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  const double fraction = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  const int width = 30, filled = static_cast<int>(fraction * width);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = fraction > 0.01 ? elapsed * (1 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %.0f/%.0f %s  %.0f s left ", label_.c_str(), std::string(filled, '#').c_str(),
               std::string(width - filled, '-').c_str(), 100 * fraction, done, total, unit_.c_str(), eta);
  std::fflush(stderr);
  drawn_ = true;
}

}  // namespace sws::app
