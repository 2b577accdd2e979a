#pragma once
/// The streaming form of ITGA (Table 4.1) and pointing (§5.2): one iteration per control tick, from the joint
/// state the robot reports, for a 10 Hz loop, with neck-gyro compensation (§5.1) once head gyro samples are given.
/// θ in degrees, x in mm.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nico/control/head_compensation.hpp"
#include "nico/control/itga.hpp"
#include "nico/control/pointing.hpp"
#include "nico/control/presets.hpp"
#include "nico/learning/rbfn.hpp"

namespace nico::control {

/// The controller's state (reach_status_t reports it coarser: see nico::nodes::status_state).
enum class ReachState : std::int8_t {
  kIdle = 0,          ///< no target
  kReaching = 1,      ///< stepping towards the target
  kPointing = 2,      ///< driving the shoulder only (J'); stays so, without moving, once aligned
  kConverged = 3,     ///< the target was reached (α = 1, or the tolerance met); holding
  kNotConverged = 4,  ///< max_steps passed, J' singular, or the model failed; holding
  kRejected = 5,      ///< the last target was rejected (NaN/inf); idle, holding
};

/// "IDLE", "REACHING", "POINTING", "CONVERGED", "NOT_CONVERGED", "REJECTED".
const char* to_string(ReachState state);

/// §4.3's two resolutions in one reach: it starts blind on ReachControllerOptions::itga (the coarse phase; a
/// perceived hand is not used) until f̃ predicts the hand within switch_mm of the target, or the coarse phase ran
/// out of steps, then goes on with these settings, the perceived hand replacing f̃(θ), towards the target as seen
/// at the finer resolution (set_target's second argument).
struct FinePhaseOptions {
  double switch_mm = 50.0;                       ///< the coarse phase's end [mm] (its tolerance)
  ItgaOptions itga = presets::feedback_phase();  ///< the fine phase's steps; no limits given: the coarse ones
};

/// Settings of a ReachController.
struct ReachControllerOptions {
  ItgaOptions itga;  ///< step size, step cap, damping, tolerance, joint limits, null-space term
  /// Set: point at targets out of reach, as point() does (the null-space term is then not used, as there).
  std::optional<TruncationOptions> pointing;
  /// How gyro samples (take_imu) rotate the target and the seen hand into the model's frame; without samples the
  /// rotation is the identity.
  HeadCompensationOptions head;
  /// Set: every reach runs §4.3's coarse then fine phase (not with pointing).
  std::optional<FinePhaseOptions> fine;
};

/// Settings under which the controller's ticks follow point()'s path with `point` (pointing on).
ReachControllerOptions controller_options(const PointOptions& point);

/// The outcome of one tick.
struct ReachTick {
  ReachState state = ReachState::kIdle;
  Eigen::VectorXd command;             ///< θ to command [deg]: this tick's step, else the held command (may be empty)
  bool moved = false;                  ///< a new command was computed this tick
  int steps = 0;                       ///< iterations since the target was set
  Eigen::Vector3d target{0, 0, 0};     ///< the target in the model's frame this tick [mm] (0 without a target)
  Eigen::Vector3d predicted{0, 0, 0};  ///< f̃(command), the model's frame [mm] (f̃(θ) while idle)
  double distance = 0.0;               ///< ‖target − predicted‖ [mm] (0 without a target)
  double condition_number = 0.0;       ///< κ of the Jacobian used (J' when pointing)
  bool visual_feedback = false;        ///< the perceived hand replaced f̃(θ) as x̃ this tick (Eq. 4.13)
  bool fine_phase = false;             ///< the reach is in its fine phase: the next tick uses a perceived hand
  std::string error;                   ///< why input was ignored this tick (empty when none was)
};

class ReachController {
 public:
  /// A controller over f̃ and J̃ for d joints; throws std::invalid_argument on bad options.
  ReachController(ForwardFn forward, JacobianFn jacobian, Eigen::Index num_joints, ReachControllerOptions options = {});
  /// The same with a learned model (d inputs, 3 outputs), kept by the controller.
  explicit ReachController(learning::Rbfn model, ReachControllerOptions options = {});
  ReachController(std::shared_ptr<const learning::Rbfn> model, ReachControllerOptions options);

  /// Starts a reach to x (mm, the current eye frame: the model's frame until the head turns); with a fine phase,
  /// `fine_target_mm` is the target as seen at the finer resolution, reached in that phase (default: x). A
  /// non-finite target throws std::invalid_argument and leaves the controller idle in state kRejected (no motion
  /// until the next good target).
  void set_target(const Eigen::Vector3d& target_mm, const std::optional<Eigen::Vector3d>& fine_target_mm = {});
  /// Drops the target: idle, holding.
  void clear_target();
  /// As a new controller with these options: no target, and the gyro samples so far forgotten (HeadCompensator::
  /// restart), so that the head's rotation is integrated from the next sample on.
  void restart();

  /// Takes a head gyro sample (the mean rate [rad/s, gyro frame] since the previous sample, reported at utime
  /// [us]) with the neck joints' measured angles [deg] then (see HeadCompensator). A non-finite sample, a neck
  /// posture of another size or a utime older than the previous one is ignored; the next tick reports why in its
  /// error, and this returns it (empty when the sample was taken).
  std::string take_imu(int64_t utime_us, const Eigen::Vector3d& rate_rad_s, const Eigen::VectorXd& neck_deg);

  /// One iteration of Table 4.1 from the measured θ (deg): x̃ = R · perceived_hand (mm, current eye frame) if given
  /// and finite, else f̃(θ), with R the head's rotation into the model's frame; θ_new = clamp(θ + J#Δx) (or the
  /// pointing step) towards the target in the model's frame. Only while kReaching/kPointing; other states hold.
  /// A non-finite or mis-sized θ holds the last command and reports the error; never emits NaN. With a tolerance
  /// or confirm_arrival, whether a step arrived is decided on the next tick's x̃: that tick holds (converged) or
  /// steps on.
  ReachTick tick(const Eigen::VectorXd& theta_deg, const std::optional<Eigen::Vector3d>& perceived_hand = {});

  ReachState state() const { return state_; }
  /// The target as set (the eye frame of its time).
  const std::optional<Eigen::Vector3d>& target() const { return target_; }
  /// The fine phase's target as set (none: the target itself).
  const std::optional<Eigen::Vector3d>& fine_target() const { return fine_target_; }
  /// R: the current eye frame -> the model's frame, from the gyro samples so far.
  Eigen::Matrix3d head_rotation() const { return head_.rotation(); }
  const HeadCompensator& head() const { return head_; }
  Eigen::Index num_joints() const { return d_; }
  const ReachControllerOptions& options() const { return options_; }

 private:
  /// tick() without the gyro sample errors it reports.
  ReachTick iterate(const Eigen::VectorXd& theta_deg, const std::optional<Eigen::Vector3d>& perceived_hand);
  /// The target in the model's frame this tick (by options.head.scheme).
  Eigen::Vector3d model_target() const;
  /// The steps' settings now: the coarse phase's (options.itga, ending at fine->switch_mm) or the fine phase's.
  const ItgaOptions& phase_options() const { return fine_phase_ ? options_.fine->itga : coarse_; }
  /// From the coarse to the fine phase: its target, its own step count; holding this tick.
  ReachTick start_fine_phase();
  /// The current phase's steps begin: none taken yet, reaching.
  void start_steps();
  /// The last report with nothing new commanded, in the current state.
  ReachTick hold(std::string error);
  /// Ends the movement in a holding state.
  void finish(ReachState state);
  /// Whether a reach ends on the x̃ observed after its step (tolerance, confirm_arrival), i.e. on the next tick:
  /// the controller learns where the hand went only from the next joint state and perceived hand.
  bool decides_on_observation() const;

  ForwardFn forward_;
  JacobianFn jacobian_;
  Eigen::Index d_;
  ReachControllerOptions options_;
  std::vector<Eigen::Index> kept_;  // pointing: the columns kept when truncating
  ReachState state_ = ReachState::kIdle;
  std::optional<Eigen::Vector3d> target_;
  std::optional<Eigen::Vector3d> fine_target_;  // the fine phase's target, as set
  ItgaOptions coarse_;                          // options.itga, with the fine phase's switch as its tolerance
  bool fine_phase_ = false;
  Eigen::Vector3d target_when_set_ = Eigen::Vector3d::Zero();  // R · target when it was set (kTargetWhenSet)
  HeadCompensator head_;
  std::string imu_error_;  // why the latest gyro sample since the last tick was ignored
  bool moving_ = false;    // ticks iterate (reaching or pointing, not yet finished)
  int steps_ = 0;
  std::optional<double> alpha_to_confirm_;  // the last step's α, while whether it arrived awaits the next tick
  PointingState pointing_state_;            // pointing's latch and stall window
  ReachTick last_;                          // the latest tick's report; its command is the one held
};

}  // namespace nico::control
