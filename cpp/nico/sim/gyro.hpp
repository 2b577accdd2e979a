#pragma once
/// The head's gyroscope: a MEMS rate gyro (by default the Analog Devices ADXRS150's datasheet values, see
/// models/nico/README.md) reading the model's gyro sensor through a per-axis scale-factor error, a constant bias,
/// a drifting bias (first-order Gauss-Markov) and white rate noise of a given density. It reports once per tick
/// the mean over the tick of the rate read at every physics step (the decimating output filter of a real IMU), so
/// integrating the reports loses little beyond the sensor's own errors.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace nico::sim {

class World;

/// Analog Devices ADXRS150, ±150 °/s yaw-rate gyro (its data sheet; sources in models/nico/README.md), in SI units.
namespace adxrs150 {
constexpr double kRadPerDeg = M_PI / 180.0;
/// Rate noise density 0.05 °/s/√Hz (datasheet, typical at 25 °C) [rad/s/√Hz].
constexpr double kNoiseDensity = 0.05 * kRadPerDeg;
/// Sensitivity 12.5 mV/(°/s) typical; each part's within about ±8 % of it (the data sheet's min/max, as recalled) [1].
constexpr double kScaleError = 0.08;
/// In-run bias instability: not in the datasheet; 0.01 °/s (36 °/h), the floor of Allan-deviation measurements
/// of this generation of MEMS rate gyros [rad/s].
constexpr double kBiasInstability = 0.01 * kRadPerDeg;
/// Correlation time of the drifting bias [s]: slow against a neck movement.
constexpr double kBiasCorrelationSeconds = 100.0;
}  // namespace adxrs150

struct GyroOptions {
  /// White rate noise per axis, density of the one-sided spectrum as datasheets quote it [rad/s/√Hz]: a report
  /// averaged over T seconds has σ = density / √(2 T).
  double noise_density = adxrs150::kNoiseDensity;
  /// Each axis reads (1 + e) times the true rate, e drawn once, uniformly within ±scale_error [1].
  double scale_error = adxrs150::kScaleError;
  /// Stationary σ of the drifting bias per axis (first-order Gauss-Markov) [rad/s].
  double bias_instability = adxrs150::kBiasInstability;
  double bias_correlation_s = adxrs150::kBiasCorrelationSeconds;  ///< its correlation time [s], > 0
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< constant bias per axis (what power-on zeroing left) [rad/s]
  std::string sensor;  ///< the model's gyro sensor; empty: the robot description's head.gyro_sensor

  /// No noise, bias or scale error: the reports are the true mean rates (for tests that need ground truth).
  static GyroOptions ideal();
};

/// One gyroscope measurement, head frame (the sensor site's axes).
struct ImuSample {
  int64_t utime = 0;                                           ///< [us]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< [rad/s]
};

class Gyro {
 public:
  /// Throws std::out_of_range if the model has no gyro sensor of that name, std::invalid_argument on bad options.
  Gyro(const World& world, GyroOptions options, uint64_t seed);

  /// Adds the current true rate to the running mean (called by the Simulator after each physics step).
  void accumulate();
  /// Reports the mean rate since the last report (the current rate if nothing was accumulated) through the
  /// sensor's errors (called by the Simulator at the end of each tick).
  void sample(int64_t utime);
  /// The latest measurement.
  const ImuSample& latest() const { return latest_; }
  /// The sensor's reading without errors [rad/s] (ground truth).
  Eigen::Vector3d true_angular_velocity() const;
  /// This part's scale factor per axis, 1 + e [1].
  const Eigen::Vector3d& scale_factors() const { return scale_; }
  /// The bias in the latest report: constant plus drifting [rad/s].
  Eigen::Vector3d bias_now() const { return options_.bias + drift_; }

  const GyroOptions& options() const { return options_; }
  /// New options; the scale factors and the drifting bias are drawn anew.
  void set_options(const GyroOptions& options);

 private:
  const World& world_;
  GyroOptions options_;
  int address_ = 0;
  std::mt19937_64 rng_;
  Eigen::Vector3d scale_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d drift_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate_sum_ = Eigen::Vector3d::Zero();
  int rate_count_ = 0;
  ImuSample latest_;
};

}  // namespace nico::sim
