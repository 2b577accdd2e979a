#pragma once
/// Pointing's truncated phase aimed geometrically (beyond §5.2): with the shoulder centre s estimated, the hand is
/// stepped towards its own place on the shoulder–target line instead of towards the target, so the movement ends
/// with the arm line s → x̃ through the target even when J̃'s columns point a few degrees off; a movement a joint
/// limit holds in a local minimum is replanned once by a grid search of f̃ over the kept joints.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "nico/control/itga.hpp"
#include "nico/control/pointing.hpp"

namespace nico::control {

/// a = s + ‖x − s‖ (t − s)/‖t − s‖: the point of the ray from the shoulder s through the target t at the hand's
/// distance from s. Throws std::invalid_argument when t coincides with s.
Eigen::Vector3d aim_on_line(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand,
                            const Eigen::Vector3d& target);

/// The posture, θ with the `kept` joints set on a grid of `grid_deg` over their limits, whose f̃ makes the smallest
/// angle between s → f̃ and s → t; nullopt when the limits are not set and finite for every kept joint, when the grid
/// would exceed 10⁶ postures, or when no grid posture beats θ itself. Throws std::runtime_error on non-finite f̃.
std::optional<Eigen::VectorXd> best_aligned_posture(const ForwardFn& forward, const Eigen::VectorXd& theta,
                                                    const Eigen::Vector3d& target, const Eigen::Vector3d& shoulder,
                                                    const std::vector<Eigen::Index>& kept, const JointLimits& limits,
                                                    double grid_deg);

/// point_step's truncated step with truncation.shoulder_estimate set: `step` (α, κ(J), truncated already filled in)
/// gets θ after Δθ' = J'#Δx with Δx = a − x̃ bounded by reach.step_size (damped by reach.damping), or "aligned" when
/// ‖a − x̃‖ ≤ aim_tolerance, when ‖a − x̃‖ ≤ replan_mm has stopped shrinking (by a tenth over replan_steps steps: the
/// noise floor of a perceived hand) or when the commanded motion is below min_progress, or "singular". Stopped
/// shrinking above replan_mm, it replans once (best_aligned_posture); while that posture is pending (state.goal) the
/// kept joints move straight to it in joint space, at most step_size mm of f̃ a step.
ItgaStep aim_step(const ForwardFn& forward, const Eigen::MatrixXd& J, const Eigen::VectorXd& theta,
                  const Eigen::Vector3d& x, const Eigen::Vector3d& target, const ItgaOptions& reach,
                  const TruncationOptions& truncation, const std::vector<Eigen::Index>& kept, PointingState& state,
                  ItgaStep step);

}  // namespace nico::control
