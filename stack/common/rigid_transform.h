// Rigid transforms in 2D and 3D, named a_from_b: p_a = a_from_b * p_b, and
// a_from_c = a_from_b * b_from_c.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "stack/common/angle.h"

namespace sws {

// A 2D pose or transform: rotation by heading (rad) then translation (m).
class Rigid2d {
 public:
  Rigid2d() = default;
  Rigid2d(const Eigen::Vector2d& translation, double rotation_rad)
      : translation_(translation), rotation_(WrapAngle(rotation_rad)) {}
  Rigid2d(double x, double y, double rotation_rad) : Rigid2d(Eigen::Vector2d(x, y), rotation_rad) {}
  static Rigid2d Identity() { return {}; }

  const Eigen::Vector2d& translation() const { return translation_; }
  double rotation() const { return rotation_; }
  Eigen::Matrix2d RotationMatrix() const { return Eigen::Rotation2Dd(rotation_).toRotationMatrix(); }

  Rigid2d inverse() const {
    return Rigid2d(-(Eigen::Rotation2Dd(-rotation_) * translation_), -rotation_);
  }
  Rigid2d operator*(const Rigid2d& b) const {
    return Rigid2d(translation_ + Eigen::Rotation2Dd(rotation_) * b.translation_,
                   rotation_ + b.rotation_);
  }
  Eigen::Vector2d operator*(const Eigen::Vector2d& p) const {
    return translation_ + Eigen::Rotation2Dd(rotation_) * p;
  }

 private:
  Eigen::Vector2d translation_ = Eigen::Vector2d::Zero();
  double rotation_ = 0.0;
};

// A 3D pose or transform: unit quaternion rotation then translation (m).
class Rigid3d {
 public:
  Rigid3d() = default;
  // Normalizes `rotation` unless it is already unit to rounding (so a unit quaternion read back
  // from a log or a model keeps its exact coefficients).
  Rigid3d(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation)
      : translation_(translation),
        rotation_(std::abs(rotation.squaredNorm() - 1.0) <= 1e-15 ? rotation : rotation.normalized()) {}
  static Rigid3d Identity() { return {}; }
  static Rigid3d FromTranslation(const Eigen::Vector3d& t) {
    return Rigid3d(t, Eigen::Quaterniond::Identity());
  }
  // Rotation from roll (about x), pitch (about y), yaw (about z), applied as Rz * Ry * Rx.
  static Rigid3d FromRollPitchYaw(const Eigen::Vector3d& t, double roll, double pitch, double yaw) {
    return Rigid3d(t, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
  }

  const Eigen::Vector3d& translation() const { return translation_; }
  const Eigen::Quaterniond& rotation() const { return rotation_; }

  Rigid3d inverse() const {
    const Eigen::Quaterniond inv = rotation_.conjugate();
    return Rigid3d(-(inv * translation_), inv);
  }
  Rigid3d operator*(const Rigid3d& b) const {
    return Rigid3d(translation_ + rotation_ * b.translation_, rotation_ * b.rotation_);
  }
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const {
    return translation_ + rotation_ * p;
  }
  // Heading of the body x axis projected on the horizontal plane (rad).
  double Yaw() const {
    const Eigen::Vector3d x = rotation_ * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x());
  }

 private:
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
};

// The pose a fraction u of the way from a to b: the translation linearly, the rotation by slerp.
inline Rigid3d Interpolate(const Rigid3d& a, const Rigid3d& b, double u) {
  return Rigid3d(a.translation() + (b.translation() - a.translation()) * u, a.rotation().slerp(u, b.rotation()));
}

}  // namespace sws
