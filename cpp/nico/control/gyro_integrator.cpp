#include "nico/control/gyro_integrator.hpp"

#include <stdexcept>
#include <string>

namespace nico::control {

GyroIntegrator::GyroIntegrator(int64_t utime) : previous_utime_(utime) {}

void GyroIntegrator::reset(int64_t utime) {
  orientation_ = Eigen::Quaterniond::Identity();
  previous_utime_ = utime;
  integrated_s_ = 0.0;
}

void GyroIntegrator::update(int64_t utime, const Eigen::Vector3d& omega, bool integrate) {
  if (!omega.allFinite()) throw std::invalid_argument("gyro sample is not finite");
  if (utime < previous_utime_)
    throw std::invalid_argument("gyro sample at " + std::to_string(utime) + " us is older than the previous one at " +
                                std::to_string(previous_utime_) + " us");
  const double dt = 1e-6 * static_cast<double>(utime - previous_utime_);
  if (integrate && dt > 0.0) {
    // Body-frame rate: the increment multiplies on the right.
    const Eigen::Vector3d angle = omega * dt;
    const double norm = angle.norm();
    if (norm > 0.0)
      orientation_ = (orientation_ * Eigen::Quaterniond(Eigen::AngleAxisd(norm, angle / norm))).normalized();
    integrated_s_ += dt;
  }
  previous_utime_ = utime;
}

}  // namespace nico::control
