#pragma once
/// The head's rotation since a start pose, integrated from gyro samples only while the neck moves (thesis
/// §5.1): a passive rotation of the whole body, felt by the gyro while the neck is still, is left out.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace nico::control {

class GyroIntegrator {
 public:
  /// Starts at the identity at time `utime` [us].
  explicit GyroIntegrator(int64_t utime);

  /// Takes the sample `omega` [rad/s, sensor frame] reported at `utime` [us]: the mean rate since the
  /// previous sample, as IMUs with a decimating output filter (and nico::sim::Gyro) report it. While
  /// `integrate` (the neck is moving), the rotation advances by it over that interval; otherwise only the
  /// time is taken.
  /// Throws std::invalid_argument on a non-finite omega or a utime older than the previous one.
  void update(int64_t utime, const Eigen::Vector3d& omega, bool integrate);
  /// Restarts at the identity at `utime`.
  void reset(int64_t utime);

  /// R: sensor frame now -> sensor frame at the start (a vector v measured now is R v at the start).
  Eigen::Matrix3d rotation() const { return orientation_.toRotationMatrix(); }
  /// Time integrated so far [s].
  double integrated_seconds() const { return integrated_s_; }

 private:
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  int64_t previous_utime_;
  double integrated_s_ = 0.0;
};

}  // namespace nico::control
