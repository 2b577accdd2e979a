#pragma once
/// The head's gyroscope: angular velocity from the model's gyro sensor plus a constant bias and
/// white noise, reported once per tick as the mean over the tick of the rate read at every physics
/// step (the decimating output filter of a real IMU), so integrating the reports loses little.

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <string>

namespace nico::sim {

class World;

struct GyroOptions {
  double noise_std = 0.0;                          ///< white noise per axis, one sigma [rad/s]
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< constant bias per axis [rad/s]
  std::string sensor = "head_gyro";                ///< name of the model's gyro sensor
};

/// One gyroscope measurement, head frame (the sensor site's axes).
struct ImuSample {
  int64_t utime = 0;                                           ///< [us]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

class Gyro {
 public:
  /// Throws std::out_of_range if the model has no gyro sensor of that name.
  Gyro(const World& world, GyroOptions options, uint64_t seed);

  /// Adds the current true rate to the running mean (called by the Simulator after each physics step).
  void accumulate();
  /// Reports the mean rate since the last report (the current rate if nothing was accumulated), plus
  /// bias and noise (called by the Simulator at the end of each tick).
  void sample(int64_t utime);
  /// The latest measurement.
  const ImuSample& latest() const { return latest_; }
  /// The sensor's reading without bias and noise [rad/s] (ground truth).
  Eigen::Vector3d true_angular_velocity() const;

  const GyroOptions& options() const { return options_; }
  void set_options(const GyroOptions& options);

 private:
  const World& world_;
  GyroOptions options_;
  int address_ = 0;
  std::mt19937_64 rng_;
  Eigen::Vector3d rate_sum_ = Eigen::Vector3d::Zero();
  int rate_count_ = 0;
  ImuSample latest_;
};

}  // namespace nico::sim
