/// Pseudo-inverse solves and condition number of Jacobians.

#include "nico/control/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <limits>

namespace nico::control {

Eigen::VectorXd pinv_solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& dx, double damping) {
  // Fewer joints than coordinates (joints pinned at their limits): JJᵀ is singular, and rounding can let its
  // Cholesky factor "succeed" with a step of tens of degrees. J⁺ is then the least-squares inverse.
  if (damping == 0.0 && J.cols() < J.rows()) return J.completeOrthogonalDecomposition().solve(dx);
  Eigen::MatrixXd JJt = J * J.transpose();
  JJt.diagonal().array() += damping * damping;
  const Eigen::LLT<Eigen::MatrixXd> llt(JJt);
  if (llt.info() == Eigen::Success) {
    const Eigen::VectorXd y = llt.solve(dx);
    if (y.allFinite()) {
      Eigen::VectorXd out = J.transpose() * y;
      if (out.allFinite()) return out;
    }
  }
  return J.completeOrthogonalDecomposition().solve(dx);
}

Eigen::VectorXd least_squares_solve(const Eigen::MatrixXd& Jp, const Eigen::VectorXd& dx) {
  return Jp.colPivHouseholderQr().solve(dx);
}

Eigen::VectorXd null_space_project(const Eigen::MatrixXd& J, const Eigen::VectorXd& z, double damping) {
  return z - pinv_solve(J, J * z, damping);
}

double condition_number(const Eigen::MatrixXd& J) {
  if (J.size() == 0) return std::numeric_limits<double>::infinity();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  const auto& s = svd.singularValues();
  const double smin = s(s.size() - 1);
  if (!(smin > 0.0)) return std::numeric_limits<double>::infinity();
  return s(0) / smin;
}

}  // namespace nico::control
