// A 2D pose-and-landmark least-squares problem (full SLAM as a sparse nonlinear least squares,
// solved by Gauss-Newton with Levenberg damping on the normal equations): trike poses
// (x, y, theta) and point landmarks (x, y), tied by odometry between poses, position fixes of a
// point on the body (GPS antenna), priors on landmarks (anchors) and observations of landmarks
// in the body frame (lidar). Observations get a Huber weight so a wrong association pulls with
// a bounded force. Used by the map smoother (map_smoothing.h) that refines M_v1 into M_v2.
#pragma once

#include <Eigen/Sparse>
#include <vector>

#include "stack/common/rigid_transform.h"

namespace sws::mapping {

struct GraphSolveStats {
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;  // 0.5 sum of squared whitened (robust) residuals
  bool converged = false;
};

class PoseLandmarkGraph {
 public:
  int AddPose(const Rigid2d& initial);
  int AddLandmark(const Eigen::Vector2d& initial);
  int pose_count() const { return static_cast<int>(poses_.size()); }
  int landmark_count() const { return static_cast<int>(landmarks_.size()); }

  // relative = pose(from)^-1 * pose(to), covariance of (x, y, theta) in the from frame.
  void AddOdometry(int from, int to, const Rigid2d& relative, const Eigen::Matrix3d& covariance);
  // The map position of body_point (base frame of `pose`) is measured as map_xy.
  void AddPositionFix(int pose, const Eigen::Vector2d& body_point, const Eigen::Vector2d& map_xy,
                      const Eigen::Matrix2d& covariance);
  // huber_k as for observations: a wrong anchor pulls with a bounded force.
  void AddLandmarkPrior(int landmark, const Eigen::Vector2d& map_xy, const Eigen::Matrix2d& covariance,
                        double huber_k = 0.0);
  // The landmark is seen at body_xy in the base frame of `pose`. huber_k: whitened residual norm
  // beyond which the weight falls as k/|r| (<= 0: plain least squares). Returns its index.
  int AddObservation(int pose, int landmark, const Eigen::Vector2d& body_xy, const Eigen::Matrix2d& covariance,
                     double huber_k = 3.0);
  void ClearObservations() { observations_.clear(); }

  GraphSolveStats Optimize(int max_iterations = 20, double tolerance = 1e-6);

  const Rigid2d& Pose(int i) const { return poses_[static_cast<size_t>(i)]; }
  const Eigen::Vector2d& Landmark(int j) const { return landmarks_[static_cast<size_t>(j)]; }
  // Whitened residual norm of observation k at the current estimate (Mahalanobis distance).
  double ObservationDistance(int k) const;
  // Marginal covariances of the landmarks at the current estimate (from the inverse of the
  // Gauss-Newton information matrix; its landmark blocks only).
  std::vector<Eigen::Matrix2d> LandmarkCovariances() const;

 private:
  struct Odometry {
    int from, to;
    Rigid2d relative;
    Eigen::Matrix3d sqrt_information;
  };
  struct PositionFix {
    int pose;
    Eigen::Vector2d body_point, map_xy;
    Eigen::Matrix2d sqrt_information;
  };
  struct LandmarkPrior {
    int landmark;
    Eigen::Vector2d map_xy;
    Eigen::Matrix2d sqrt_information;
    double huber_k;
  };
  struct Observation {
    int pose, landmark;
    Eigen::Vector2d body_xy;
    Eigen::Matrix2d sqrt_information;
    double huber_k;
  };

  double Cost() const;
  void Linearize(std::vector<Eigen::Triplet<double>>* triplets, Eigen::VectorXd* gradient) const;
  int PoseIndex(int i) const { return 3 * i; }
  int LandmarkIndex(int j) const { return 3 * pose_count() + 2 * j; }

  std::vector<Rigid2d> poses_;
  std::vector<Eigen::Vector2d> landmarks_;
  std::vector<Odometry> odometry_;
  std::vector<PositionFix> fixes_;
  std::vector<LandmarkPrior> priors_;
  std::vector<Observation> observations_;
};

}  // namespace sws::mapping
