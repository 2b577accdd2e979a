#include "nico/control/head_compensation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nico::control {

const char* to_string(HeadCompensation scheme) {
  switch (scheme) {
    case HeadCompensation::kOff:
      return "OFF";
    case HeadCompensation::kEveryTick:
      return "EVERY_TICK";
    case HeadCompensation::kTargetWhenSet:
      return "TARGET_WHEN_SET";
  }
  return "?";
}

HeadCompensator::HeadCompensator(HeadCompensationOptions options) : options_(std::move(options)) {
  const Eigen::Matrix3d& e = options_.eye_in_imu;
  if (!e.allFinite() || !(e.transpose() * e).isIdentity(1e-9) || !(e.determinant() > 0.0))
    throw std::invalid_argument("head compensation: eye_in_imu must be a rotation matrix");
  if (!options_.neck_reference_deg.allFinite())
    throw std::invalid_argument("head compensation: the neck reference posture must be finite");
  if (!(options_.neck_moving_deg >= 0.0) || !(options_.reanchor_deg >= 0.0) || !std::isfinite(options_.reanchor_deg) ||
      !std::isfinite(options_.neck_moving_deg))
    throw std::invalid_argument("head compensation: neck_moving_deg and reanchor_deg must be finite and >= 0");
}

void HeadCompensator::update(int64_t utime_us, const Eigen::Vector3d& rate_rad_s, const Eigen::VectorXd& neck_deg) {
  if (!rate_rad_s.allFinite()) throw std::invalid_argument("gyro sample is not finite: ignored");
  if (!neck_deg.allFinite()) throw std::invalid_argument("neck posture is not finite: gyro sample ignored");
  const Eigen::VectorXd& reference = options_.neck_reference_deg;
  const Eigen::Index joints = neck_deg_ ? neck_deg_->size() : reference.size() > 0 ? reference.size() : neck_deg.size();
  if (neck_deg.size() != joints || joints == 0)
    throw std::invalid_argument("neck posture has " + std::to_string(neck_deg.size()) + " joints, not " +
                                std::to_string(joints) + ": gyro sample ignored");
  if (!gyro_) {  // the first sample starts the clock; the neck's motion before it is unknown
    gyro_.emplace(utime_us);
    neck_deg_ = neck_deg;
    if (reference.size() == 0) options_.neck_reference_deg = neck_deg;
    return;
  }
  const bool moving = (neck_deg - *neck_deg_).cwiseAbs().maxCoeff() > options_.neck_moving_deg;
  gyro_->update(utime_us, rate_rad_s, moving);  // throws on a utime older than the previous, before any change
  neck_deg_ = neck_deg;
  neck_moving_ = moving;
  if (!moving && (neck_deg - options_.neck_reference_deg).cwiseAbs().maxCoeff() <= options_.reanchor_deg &&
      !gyro_->rotation().isIdentity(0.0)) {
    gyro_->reset(utime_us);
    ++reanchors_;
  }
}

void HeadCompensator::restart() {
  gyro_.reset();
  neck_deg_.reset();
  neck_moving_ = false;
}

Eigen::Matrix3d HeadCompensator::rotation() const {
  if (options_.scheme == HeadCompensation::kOff || !gyro_) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d& e = options_.eye_in_imu;
  return e.transpose() * gyro_->rotation() * e;
}

}  // namespace nico::control
