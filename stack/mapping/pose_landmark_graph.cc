#include "stack/mapping/pose_landmark_graph.h"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "stack/common/angle.h"

namespace sws::mapping {

namespace {

// S with S'S = covariance^-1, so that S r is the whitened residual.
template <int N>
Eigen::Matrix<double, N, N> SqrtInformation(const Eigen::Matrix<double, N, N>& covariance) {
  const Eigen::Matrix<double, N, N> information = covariance.inverse();
  return Eigen::LLT<Eigen::Matrix<double, N, N>>(information).matrixU();
}

// Derivatives of R(theta) and R(theta)' by theta.
Eigen::Matrix2d DRotation(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return (Eigen::Matrix2d() << -s, -c, c, -s).finished();
}
Eigen::Matrix2d DRotationTransposed(double theta) { return DRotation(theta).transpose(); }

// Huber weight for a whitened residual of norm r.
double HuberWeight(double r, double k) { return (k <= 0.0 || r <= k) ? 1.0 : k / r; }
double HuberCost(double r, double k) { return (k <= 0.0 || r <= k) ? 0.5 * r * r : k * r - 0.5 * k * k; }

// Adds w J_a' J_b blocks for one factor to the triplets (both orders for a != b).
void AddBlock(std::vector<Eigen::Triplet<double>>* t, int row, int col, const Eigen::MatrixXd& block) {
  for (int i = 0; i < block.rows(); ++i)
    for (int j = 0; j < block.cols(); ++j) t->emplace_back(row + i, col + j, block(i, j));
}

}  // namespace

int PoseLandmarkGraph::AddPose(const Rigid2d& initial) {
  poses_.push_back(initial);
  return pose_count() - 1;
}

int PoseLandmarkGraph::AddLandmark(const Eigen::Vector2d& initial) {
  landmarks_.push_back(initial);
  return landmark_count() - 1;
}

void PoseLandmarkGraph::AddOdometry(int from, int to, const Rigid2d& relative, const Eigen::Matrix3d& covariance) {
  odometry_.push_back({from, to, relative, SqrtInformation<3>(covariance)});
}

void PoseLandmarkGraph::AddPositionFix(int pose, const Eigen::Vector2d& body_point, const Eigen::Vector2d& map_xy,
                                       const Eigen::Matrix2d& covariance) {
  fixes_.push_back({pose, body_point, map_xy, SqrtInformation<2>(covariance)});
}

void PoseLandmarkGraph::AddLandmarkPrior(int landmark, const Eigen::Vector2d& map_xy, const Eigen::Matrix2d& covariance,
                                         double huber_k) {
  priors_.push_back({landmark, map_xy, SqrtInformation<2>(covariance), huber_k});
}

int PoseLandmarkGraph::AddObservation(int pose, int landmark, const Eigen::Vector2d& body_xy,
                                      const Eigen::Matrix2d& covariance, double huber_k) {
  observations_.push_back({pose, landmark, body_xy, SqrtInformation<2>(covariance), huber_k});
  return static_cast<int>(observations_.size()) - 1;
}

double PoseLandmarkGraph::ObservationDistance(int k) const {
  const Observation& o = observations_[static_cast<size_t>(k)];
  const Rigid2d& p = Pose(o.pose);
  return (o.sqrt_information * (p.inverse() * Landmark(o.landmark) - o.body_xy)).norm();
}

double PoseLandmarkGraph::Cost() const {
  double cost = 0.0;
  for (const Odometry& f : odometry_) {
    const Rigid2d& a = Pose(f.from);
    const Rigid2d& b = Pose(f.to);
    Eigen::Vector3d e;
    e.head<2>() = a.RotationMatrix().transpose() * (b.translation() - a.translation()) - f.relative.translation();
    e(2) = WrapAngle(b.rotation() - a.rotation() - f.relative.rotation());
    cost += 0.5 * (f.sqrt_information * e).squaredNorm();
  }
  for (const PositionFix& f : fixes_) cost += 0.5 * (f.sqrt_information * (Pose(f.pose) * f.body_point - f.map_xy)).squaredNorm();
  for (const LandmarkPrior& f : priors_)
    cost += HuberCost((f.sqrt_information * (Landmark(f.landmark) - f.map_xy)).norm(), f.huber_k);
  for (size_t k = 0; k < observations_.size(); ++k)
    cost += HuberCost(ObservationDistance(static_cast<int>(k)), observations_[k].huber_k);
  return cost;
}

void PoseLandmarkGraph::Linearize(std::vector<Eigen::Triplet<double>>* t, Eigen::VectorXd* g) const {
  t->clear();
  g->setZero(LandmarkIndex(landmark_count()));
  for (int i = 0; i < g->size(); ++i) t->emplace_back(i, i, 0.0);  // a fixed pattern with every diagonal
  for (const Odometry& f : odometry_) {
    const Rigid2d& a = Pose(f.from);
    const Rigid2d& b = Pose(f.to);
    const Eigen::Vector2d d = b.translation() - a.translation();
    Eigen::Vector3d e;
    e.head<2>() = a.RotationMatrix().transpose() * d - f.relative.translation();
    e(2) = WrapAngle(b.rotation() - a.rotation() - f.relative.rotation());
    Eigen::Matrix3d ja = Eigen::Matrix3d::Zero(), jb = Eigen::Matrix3d::Zero();
    ja.topLeftCorner<2, 2>() = -a.RotationMatrix().transpose();
    ja.block<2, 1>(0, 2) = DRotationTransposed(a.rotation()) * d;
    ja(2, 2) = -1.0;
    jb.topLeftCorner<2, 2>() = a.RotationMatrix().transpose();
    jb(2, 2) = 1.0;
    ja = f.sqrt_information * ja;
    jb = f.sqrt_information * jb;
    const Eigen::Vector3d r = f.sqrt_information * e;
    const int ia = PoseIndex(f.from), ib = PoseIndex(f.to);
    AddBlock(t, ia, ia, ja.transpose() * ja);
    AddBlock(t, ib, ib, jb.transpose() * jb);
    AddBlock(t, ia, ib, ja.transpose() * jb);
    AddBlock(t, ib, ia, jb.transpose() * ja);
    g->segment<3>(ia) += ja.transpose() * r;
    g->segment<3>(ib) += jb.transpose() * r;
  }
  for (const PositionFix& f : fixes_) {
    const Rigid2d& p = Pose(f.pose);
    Eigen::Matrix<double, 2, 3> j;
    j.leftCols<2>().setIdentity();
    j.col(2) = DRotation(p.rotation()) * f.body_point;
    j = f.sqrt_information * j;
    const Eigen::Vector2d r = f.sqrt_information * (p * f.body_point - f.map_xy);
    const int i = PoseIndex(f.pose);
    AddBlock(t, i, i, j.transpose() * j);
    g->segment<3>(i) += j.transpose() * r;
  }
  for (const LandmarkPrior& f : priors_) {
    const int i = LandmarkIndex(f.landmark);
    const Eigen::Vector2d r = f.sqrt_information * (Landmark(f.landmark) - f.map_xy);
    const double w = HuberWeight(r.norm(), f.huber_k);
    AddBlock(t, i, i, w * f.sqrt_information.transpose() * f.sqrt_information);
    g->segment<2>(i) += w * f.sqrt_information.transpose() * r;
  }
  for (const Observation& o : observations_) {
    const Rigid2d& p = Pose(o.pose);
    const Eigen::Vector2d d = Landmark(o.landmark) - p.translation();
    const Eigen::Matrix2d rt = p.RotationMatrix().transpose();
    Eigen::Matrix<double, 2, 3> jp;
    jp.leftCols<2>() = -rt;
    jp.col(2) = DRotationTransposed(p.rotation()) * d;
    jp = o.sqrt_information * jp;
    const Eigen::Matrix2d jl = o.sqrt_information * rt;
    const Eigen::Vector2d r = o.sqrt_information * (rt * d - o.body_xy);
    const double w = HuberWeight(r.norm(), o.huber_k);
    const int ip = PoseIndex(o.pose), il = LandmarkIndex(o.landmark);
    AddBlock(t, ip, ip, w * jp.transpose() * jp);
    AddBlock(t, il, il, w * jl.transpose() * jl);
    AddBlock(t, ip, il, w * jp.transpose() * jl);
    AddBlock(t, il, ip, w * jl.transpose() * jp);
    g->segment<3>(ip) += w * jp.transpose() * r;
    g->segment<2>(il) += w * jl.transpose() * r;
  }
}

GraphSolveStats PoseLandmarkGraph::Optimize(int max_iterations, double tolerance) {
  GraphSolveStats stats;
  const int n = LandmarkIndex(landmark_count());
  stats.initial_cost = stats.final_cost = Cost();
  if (n == 0) return stats;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd g;
  Eigen::SparseMatrix<double> h(n, n);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  double lambda = 1e-6;
  bool analyzed = false;
  for (int it = 0; it < max_iterations; ++it) {
    Linearize(&triplets, &g);
    h.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::VectorXd diagonal = h.diagonal();
    const std::vector<Rigid2d> poses = poses_;
    const std::vector<Eigen::Vector2d> landmarks = landmarks_;
    const double cost = stats.final_cost;
    bool accepted = false;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      Eigen::SparseMatrix<double> damped = h;
      for (int i = 0; i < n; ++i) damped.coeffRef(i, i) += lambda * std::max(diagonal(i), 1e-9) + 1e-12;
      if (!analyzed) {
        solver.analyzePattern(damped);
        analyzed = true;
      }
      solver.factorize(damped);
      if (solver.info() != Eigen::Success) {
        lambda *= 10.0;
        continue;
      }
      const Eigen::VectorXd dx = solver.solve(-g);
      for (int i = 0; i < pose_count(); ++i) {
        const Eigen::Vector3d d = dx.segment<3>(PoseIndex(i));
        poses_[static_cast<size_t>(i)] = Rigid2d(poses[static_cast<size_t>(i)].translation() + d.head<2>(),
                                                 poses[static_cast<size_t>(i)].rotation() + d(2));
      }
      for (int j = 0; j < landmark_count(); ++j) landmarks_[static_cast<size_t>(j)] = landmarks[static_cast<size_t>(j)] + dx.segment<2>(LandmarkIndex(j));
      const double new_cost = Cost();
      if (new_cost <= cost) {
        accepted = true;
        stats.final_cost = new_cost;
        lambda = std::max(1e-9, lambda / 10.0);
        ++stats.iterations;
        if (cost - new_cost <= tolerance * std::max(1.0, cost)) stats.converged = true;
      } else {
        poses_ = poses;
        landmarks_ = landmarks;
        lambda *= 10.0;
      }
    }
    if (!accepted || stats.converged) {
      stats.converged = stats.converged || !accepted;  // no step lowers the cost: a minimum
      break;
    }
  }
  return stats;
}

std::vector<Eigen::Matrix2d> PoseLandmarkGraph::LandmarkCovariances() const {
  const int n = LandmarkIndex(landmark_count());
  std::vector<Eigen::Matrix2d> out;
  if (landmark_count() == 0) return out;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd g;
  Linearize(&triplets, &g);
  for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, 1e-9);
  Eigen::SparseMatrix<double> h(n, n);
  h.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(h);
  Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(n, 2);
  for (int j = 0; j < landmark_count(); ++j) {
    const int i = LandmarkIndex(j);
    unit(i, 0) = unit(i + 1, 1) = 1.0;
    const Eigen::MatrixXd x = solver.solve(unit);
    unit(i, 0) = unit(i + 1, 1) = 0.0;
    const Eigen::Matrix2d c = x.block<2, 2>(i, 0);
    out.push_back(0.5 * (c + c.transpose()));
  }
  return out;
}

}  // namespace sws::mapping
