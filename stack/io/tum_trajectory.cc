#include "stack/io/tum_trajectory.h"

#include <fmt/format.h>

namespace sws::io {

std::string TumTrajectory(const std::vector<StampedPose>& poses, const std::string& what) {
  std::string out = "# timestamp_s x_m y_m z_m qx qy qz qw (" + what + ")\n";
  for (const StampedPose& p : poses) {
    const Eigen::Vector3d& t = p.pose.translation();
    const Eigen::Quaterniond& q = p.pose.rotation();
    out += fmt::format("{:.6f} {:.4f} {:.4f} {:.4f} {:.9f} {:.9f} {:.9f} {:.9f}\n", p.stamp.seconds(), t.x(), t.y(), t.z(), q.x(),
                       q.y(), q.z(), q.w());
  }
  return out;
}

}  // namespace sws::io
