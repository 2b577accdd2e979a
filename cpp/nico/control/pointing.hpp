#pragma once
/// Pointing from failed reaches (thesis §5.2, Eq. 5.6–5.9): ITGA that drops the elbow columns of J near the
/// singularity.

#include <Eigen/Core>
#include <vector>

#include "nico/control/itga.hpp"

namespace nico::control {

/// When and how pointing truncates the Jacobian (shared by point() and the ReachController).
struct TruncationOptions {
  /// When κ(J) exceeds it the elbow columns are dropped and only the other joints are driven by J'#.
  double kappa_threshold = 30.0;
  std::vector<int> elbow_columns = {2, 3};  ///< 0-based columns of θ3, θ4 (the elbow joints)
  bool latch = true;                        ///< once truncated, stay truncated (the elbow stays frozen, as on Nico)
  /// Stop ("aligned") when the commanded task-space motion ‖J'Δθ'‖ falls below it (mm): Δx has become
  /// perpendicular to what the shoulder can do, i.e. the arm lies on the shoulder–target line.
  double min_progress = 1e-3;
  double singular_kappa = 1e10;  ///< J' counts as singular (stop "singular") when κ(J') exceeds it
};

/// Parameters of one pointing movement.
struct PointOptions : TruncationOptions {
  double step_size = 10.0;  ///< mm, the bound on ‖Δx‖ per step
  int max_steps = 1000;     ///< iteration cap
  double damping = 0.0;     ///< λ of the full-J pseudo-inverse (as in ItgaOptions)
  JointLimits limits;       ///< per-joint clamp, degrees
};

/// ITGA with the §5.2 extension: while κ(J) ≤ threshold, Δθ = J#Δx; above it, Δθ' = (J'ᵀJ')⁻¹J'ᵀΔx on the
/// remaining (shoulder) joints with the elbow frozen. Stops when α = 1 ("converged": the target was reachable),
/// when progress stops ("aligned"), when J' is singular ("singular") or at max_steps. Same errors as itga.
ReachResult point(const ForwardFn& forward, const JacobianFn& jacobian, const Eigen::VectorXd& theta_start,
                  const Eigen::Vector3d& target, const PointOptions& options = {}, const FeedbackFn& feedback = {});

/// The columns pointing keeps when it truncates J of d joints: all but the elbow columns. Throws
/// std::invalid_argument for bad truncation options (column out of range, none left, threshold ≤ 1, ...).
std::vector<Eigen::Index> kept_columns(const TruncationOptions& truncation, Eigen::Index d);

/// One pointing iteration (the loop body of point()): α and Δx as in itga_step; while κ(J) ≤ threshold (and
/// not latched) the reaching update of `reach` (its step size, damping, limits, null space); above it
/// Δθ' = (J'ᵀJ')⁻¹J'ᵀΔx on the `kept` columns, or stop "aligned"/"singular" without moving. `truncated` is the
/// latch state, carried from step to step.
ItgaStep point_step(const JacobianFn& jacobian, const Eigen::VectorXd& theta, const Eigen::Vector3d& x,
                    const Eigen::Vector3d& target, const ItgaOptions& reach, const TruncationOptions& truncation,
                    const std::vector<Eigen::Index>& kept, bool& truncated);

/// The angle in degrees between the arm line (shoulder → hand) and the shoulder → target line; throws
/// std::invalid_argument on non-finite points or when hand or target coincides with the shoulder.
double pointing_angle_deg(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand, const Eigen::Vector3d& target);

}  // namespace nico::control
