#pragma once
/// Neck-gyro compensation (thesis §5.1): the head's rotation since the posture the forward model was learned in,
/// integrated from the head gyro only while the neck moves, turns positions seen in the current eye frame into the
/// frame the model learned (Eq. 5.4: x' = R x). Back at the reference posture the rotation restarts at the identity.

#include <Eigen/Core>
#include <cstdint>
#include <optional>

#include "nico/control/gyro_integrator.hpp"

namespace nico::control {

/// When the head's rotation is applied to the target (thesis §5.1.4's two schemes).
enum class HeadCompensation : std::int8_t {
  kOff = 0,            ///< targets and the seen hand are used as given: no compensation
  kEveryTick = 1,      ///< the target and the seen hand, both in the current eye frame, rotated every tick (Eq. 5.4)
  kTargetWhenSet = 2,  ///< the target rotated into the model's frame once, when it is set, and kept there while the
                       ///< head moves on (§5.1.4's first scheme); the seen hand is rotated every tick
};

/// "OFF", "EVERY_TICK", "TARGET_WHEN_SET".
const char* to_string(HeadCompensation scheme);

struct HeadCompensationOptions {
  HeadCompensation scheme = HeadCompensation::kEveryTick;
  /// The eye frame's axes in the gyro's frame (v_gyro = E v_eye): the fixed geometry of the head.
  Eigen::Matrix3d eye_in_imu = Eigen::Matrix3d::Identity();
  /// The neck posture the model was learned in [deg]; empty: the first posture given is the reference.
  Eigen::VectorXd neck_reference_deg;
  /// A gyro interval is integrated when a neck joint moved more than this over it [deg] (encoder noise is below).
  double neck_moving_deg = 0.01;
  /// The head is back at the reference posture when the neck is still and no joint is further from it [deg].
  double reanchor_deg = 0.1;
};

class HeadCompensator {
 public:
  /// Throws std::invalid_argument unless eye_in_imu is a rotation and the thresholds are finite and >= 0.
  explicit HeadCompensator(HeadCompensationOptions options = {});

  /// Takes the gyro sample `rate_rad_s` (gyro frame, the mean over the interval since the previous sample) reported
  /// at `utime_us`, with the neck joints' measured angles `neck_deg` at that time. The interval is integrated when
  /// the neck moved over it; a still neck at the reference posture re-anchors (rotation = identity). Throws
  /// std::invalid_argument, changing nothing, on non-finite input, a neck posture of another size than the first,
  /// or a utime older than the previous one.
  void update(int64_t utime_us, const Eigen::Vector3d& rate_rad_s, const Eigen::VectorXd& neck_deg);
  /// Forgets the samples, as a new compensator would (the reference posture stays): the next sample starts the
  /// clock at the identity.
  void restart();

  /// R: the current eye frame -> the model's eye frame (identity with the scheme off or before two samples).
  Eigen::Matrix3d rotation() const;
  /// x' = R x [mm].
  Eigen::Vector3d to_model_frame(const Eigen::Vector3d& x_mm) const { return rotation() * x_mm; }
  /// The neck moved over the latest sample's interval.
  bool neck_moving() const { return neck_moving_; }
  /// Times the rotation restarted at the reference posture.
  int64_t reanchors() const { return reanchors_; }
  const HeadCompensationOptions& options() const { return options_; }

 private:
  HeadCompensationOptions options_;
  std::optional<GyroIntegrator> gyro_;       // from the first sample on
  std::optional<Eigen::VectorXd> neck_deg_;  // the previous sample's neck posture
  bool neck_moving_ = false;
  int64_t reanchors_ = 0;
};

}  // namespace nico::control
