#pragma once
/// Pseudo-inverse solves of the arm Jacobian (Eq. 4.7, 5.7, 5.9) and its condition number; never an explicit inverse.

#include <Eigen/Core>

namespace nico::control {

/// Δθ = J#Δx with J# = Jᵀ(JJᵀ + λ²I)⁻¹ (λ = damping; 0 is Eq. 5.7 exactly), by a Cholesky solve of JJᵀ + λ²I.
/// If that fails (JJᵀ singular and λ = 0) the minimum-norm least-squares solution of JΔθ = Δx is returned
/// (complete orthogonal decomposition), which is J#Δx in the limit; the result is always finite for finite input.
/// With λ = 0 and fewer columns than rows (JJᵀ singular) it is that least-squares solution directly.
/// A tiny λ (e.g. 1e-3 of the typical singular value) keeps steps bounded near a singular J at the cost of a
/// slightly shorter Δθ along the weakest direction.
Eigen::VectorXd pinv_solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& dx, double damping = 0.0);

/// Δθ' = (J'ᵀJ')⁻¹J'ᵀΔx (Eq. 5.9): the least-squares solution for a tall J' (e.g. 3×2), by a QR solve.
Eigen::VectorXd least_squares_solve(const Eigen::MatrixXd& Jp, const Eigen::VectorXd& dx);

/// (I − J#J) z: the part of z in the null space of J (the extension term of Eq. 4.6, up to its sign and gain).
Eigen::VectorXd null_space_project(const Eigen::MatrixXd& J, const Eigen::VectorXd& z, double damping = 0.0);

/// κ(J) = σmax/σmin over the min(rows, cols) singular values; +inf when σmin = 0 (or J is empty).
double condition_number(const Eigen::MatrixXd& J);

}  // namespace nico::control
