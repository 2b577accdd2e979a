/// ReachController: Table 4.1 one iteration per tick, sharing itga_step / point_step with itga() and point().

#include "nico/control/reach_controller.hpp"

#include <stdexcept>
#include <utility>

namespace nico::control {

using detail::predict;

namespace {

/// Throws std::invalid_argument unless one phase's step settings hold for d joints.
void check_phase(const ItgaOptions& o, Eigen::Index d, const std::string& phase) {
  detail::check_settings(o.step_size, o.max_steps, o.limits, d);
  if (!(o.damping >= 0.0) || !(o.tolerance >= 0.0) || !(o.max_joint_step >= 0.0))
    throw std::invalid_argument("reach controller: " + phase + "damping, tolerance and max_joint_step must be >= 0");
}

}  // namespace

const char* to_string(ReachState state) {
  switch (state) {
    case ReachState::kIdle:
      return "IDLE";
    case ReachState::kReaching:
      return "REACHING";
    case ReachState::kPointing:
      return "POINTING";
    case ReachState::kConverged:
      return "CONVERGED";
    case ReachState::kNotConverged:
      return "NOT_CONVERGED";
    case ReachState::kRejected:
      return "REJECTED";
  }
  return "?";
}

ReachControllerOptions controller_options(const PointOptions& point) {
  return {reach_options(point), static_cast<const TruncationOptions&>(point)};
}

ReachController::ReachController(ForwardFn forward, JacobianFn jacobian, Eigen::Index num_joints,
                                 ReachControllerOptions options)
    : forward_(std::move(forward)),
      jacobian_(std::move(jacobian)),
      d_(num_joints),
      options_(std::move(options)),
      head_(options_.head) {
  if (!forward_ || !jacobian_) throw std::invalid_argument("reach controller: forward and jacobian must be callable");
  if (d_ < 1) throw std::invalid_argument("reach controller: num_joints must be >= 1");
  const ItgaOptions& o = options_.itga;
  check_phase(o, d_, "");
  if (options_.pointing) {
    if (o.null_space) throw std::invalid_argument("reach controller: the null-space term is not used with pointing");
    kept_ = kept_columns(*options_.pointing, d_);
  }
  coarse_ = o;
  if (options_.fine) {
    if (options_.pointing) throw std::invalid_argument("reach controller: pointing has no fine phase");
    ItgaOptions& f = options_.fine->itga;
    if (f.limits.lower.size() == 0 && f.limits.upper.size() == 0) f.limits = o.limits;
    check_phase(f, d_, "the fine phase's ");
    if (!(options_.fine->switch_mm > 0.0)) throw std::invalid_argument("reach controller: switch_mm must be > 0");
    coarse_.tolerance = options_.fine->switch_mm;
  }
}

ReachController::ReachController(learning::Rbfn model, ReachControllerOptions options)
    : ReachController(std::make_shared<const learning::Rbfn>(std::move(model)), std::move(options)) {}

ReachController::ReachController(std::shared_ptr<const learning::Rbfn> model, ReachControllerOptions options)
    : ReachController([model](const Eigen::VectorXd& q) { return Eigen::Vector3d(model->predict(q)); },
                      [model](const Eigen::VectorXd& q) { return model->jacobian(q); }, model->input_dim(),
                      std::move(options)) {
  if (model->output_dim() != 3)
    throw std::invalid_argument("reach controller: the model must predict 3 coordinates, not " +
                                std::to_string(model->output_dim()));
}

void ReachController::set_target(const Eigen::Vector3d& target_mm,
                                 const std::optional<Eigen::Vector3d>& fine_target_mm) {
  if (!target_mm.allFinite() || (fine_target_mm && !fine_target_mm->allFinite())) {
    target_.reset();
    moving_ = false;
    state_ = ReachState::kRejected;
    throw std::invalid_argument("reach controller: the target contains NaN or inf");
  }
  target_ = target_mm;
  fine_target_ = fine_target_mm;
  fine_phase_ = false;
  target_when_set_ = head_.to_model_frame(target_mm);
  moving_ = true;
  pointing_state_ = {};
  start_steps();
}

void ReachController::start_steps() {
  steps_ = 0;
  // α = 0: no step yet, so the first tick checks only the tolerance, as itga() does before its first step
  alpha_to_confirm_.reset();
  if (decides_on_observation()) alpha_to_confirm_ = 0.0;
  state_ = ReachState::kReaching;
}

std::string ReachController::take_imu(int64_t utime_us, const Eigen::Vector3d& rate_rad_s,
                                      const Eigen::VectorXd& neck_deg) {
  try {
    head_.update(utime_us, rate_rad_s, neck_deg);
    return "";
  } catch (const std::invalid_argument& e) {
    imu_error_ = e.what();
    return imu_error_;
  }
}

Eigen::Vector3d ReachController::model_target() const {
  if (options_.head.scheme == HeadCompensation::kTargetWhenSet) return target_when_set_;
  return head_.to_model_frame(*target_);
}

bool ReachController::decides_on_observation() const {
  return !options_.pointing && arrival_needs_observation(phase_options());
}

ReachTick ReachController::start_fine_phase() {
  fine_phase_ = true;
  if (fine_target_) {
    target_ = fine_target_;
    target_when_set_ = head_.to_model_frame(*target_);
  }
  start_steps();
  return hold("");
}

void ReachController::clear_target() {
  target_.reset();
  alpha_to_confirm_.reset();
  moving_ = false;
  state_ = ReachState::kIdle;
}

void ReachController::restart() {
  clear_target();
  fine_target_.reset();
  fine_phase_ = false;  // what a tick reports until the next target (set_target resets the rest)
  imu_error_.clear();
  steps_ = 0;
  last_ = {};
  head_.restart();
}

void ReachController::finish(ReachState state) {
  moving_ = false;
  state_ = state;
}

ReachTick ReachController::hold(std::string error) {
  last_.moved = false;
  last_.visual_feedback = false;
  last_.state = state_;
  last_.steps = steps_;
  last_.fine_phase = fine_phase_;
  last_.error = std::move(error);
  return last_;
}

ReachTick ReachController::tick(const Eigen::VectorXd& theta_deg,
                                const std::optional<Eigen::Vector3d>& perceived_hand) {
  ReachTick t = iterate(theta_deg, perceived_hand);
  if (!imu_error_.empty()) {
    t.error = t.error.empty() ? imu_error_ : imu_error_ + "; " + t.error;
    last_.error = t.error;
    imu_error_.clear();
  }
  return t;
}

ReachTick ReachController::iterate(const Eigen::VectorXd& theta_deg,
                                   const std::optional<Eigen::Vector3d>& perceived_hand) {
  if (theta_deg.size() != d_)
    return hold("joint state has " + std::to_string(theta_deg.size()) + " entries, not " + std::to_string(d_) +
                ": holding");
  if (!theta_deg.allFinite()) return hold("joint state contains NaN or inf: holding");
  try {
    if (!moving_) {
      if (!target_) {  // idle: report where the model puts the hand
        last_.predicted = predict(forward_, theta_deg);
        last_.target.setZero();
        last_.distance = 0.0;
      }
      return hold("");
    }
    const bool coarse = options_.fine.has_value() && !fine_phase_;  // blind: a perceived hand is not used
    const bool seen = !coarse && perceived_hand && perceived_hand->allFinite();
    const Eigen::Vector3d x = seen ? head_.to_model_frame(*perceived_hand) : predict(forward_, theta_deg);
    const Eigen::Vector3d target = model_target();
    const ItgaOptions& o = phase_options();
    if (alpha_to_confirm_) {  // whether the last step arrived, decided on this observation as itga() does
      const double alpha = *alpha_to_confirm_;
      alpha_to_confirm_.reset();
      if (itga_done(o, alpha, (target - x).norm())) {
        if (coarse) return start_fine_phase();
        finish(ReachState::kConverged);
        return hold("");
      }
      if (steps_ >= o.max_steps) {
        if (coarse) return start_fine_phase();
        finish(ReachState::kNotConverged);
        return hold("");
      }
    }
    const ItgaStep step = options_.pointing ? point_step(forward_, jacobian_, theta_deg, x, target, o,
                                                         *options_.pointing, kept_, pointing_state_)
                                            : itga_step(jacobian_, theta_deg, x, target, o);
    last_.condition_number = step.condition_number;
    if (step.stop == StopReason::kAligned) {  // pointing along the shoulder–target line: done, without a step
      finish(ReachState::kPointing);
      return hold("");
    }
    if (step.stop) {
      finish(ReachState::kNotConverged);
      return hold(std::string("pointing: ") + to_string(*step.stop) + " truncated Jacobian");
    }
    const Eigen::Vector3d predicted = predict(forward_, step.theta);  // may throw: the step is then not taken
    ++steps_;
    last_.command = step.theta;
    last_.target = target;
    last_.predicted = predicted;
    last_.distance = (target - predicted).norm();
    if (decides_on_observation()) {
      alpha_to_confirm_ = step.alpha;
      state_ = ReachState::kReaching;
    } else if (step.alpha == 1.0) {  // Table 4.1's stop (the tolerance and confirm_arrival wait for a tick)
      finish(ReachState::kConverged);
    } else if (steps_ >= o.max_steps) {
      finish(ReachState::kNotConverged);
    } else {
      state_ = step.truncated ? ReachState::kPointing : ReachState::kReaching;
    }
    const bool bad_hand = !coarse && perceived_hand && !seen;
    ReachTick t = hold(bad_hand ? "perceived hand contains NaN or inf: ignored" : "");
    t.moved = true;
    t.visual_feedback = seen;
    return t;
  } catch (const std::runtime_error& e) {  // the model gave NaN or a misshaped J: end the reach, holding
    finish(ReachState::kNotConverged);
    return hold(e.what());
  }
}

}  // namespace nico::control
