#pragma once
/// Orthogonal Least Squares centre selection (Chen, Cowan & Grant 1991; thesis §4.2.2).

#include <cstdint>
#include <string>
#include <vector>

#include "nico/learning/rbfn.hpp"
#include "nico/learning/types.hpp"

namespace nico::learning {

/// Which selection rule and stopping test OLS uses.
enum class OlsCriterion {
  /// Default. The bias is the constant regressor, taken first (so every candidate and Y are centred); the
  /// multi-output error-reduction ratio Σ_j (wᵀy_j)²/(wᵀw·Σ_j y_jᵀy_j) picks the next centre; stop when the
  /// training RMSE = sqrt(mean_i ‖y_i − f(x_i)‖²) < margin (margin in the units of Y, e.g. mm).
  Rmse,
  /// MATLAB newrb: candidates are not orthogonalised against the bias; the pick maximises Σ_j e_j² with
  /// e_j = (wᵀy_j)²/(wᵀw·y_jᵀy_j); at least one centre; stop when the per-element MSE = mean over all N·k entries
  /// of (y − f)² < margin (the goal, in units of Y²). The bias enters the final least-squares fit, as in newrb.
  Newrb,
};

/// "rmse" or "newrb".
std::string to_string(OlsCriterion criterion);
/// Parses "rmse" or "newrb"; throws std::invalid_argument otherwise.
OlsCriterion parse_ols_criterion(const std::string& name);

/// Options of fit_ols.
struct OlsOptions {
  double spread = 1.0;            ///< common spread of the Gaussians (> 0), in the units of X
  double margin = 0.0;            ///< stop once the criterion falls below it (>= 0; 0: run to max_centers)
  std::int64_t max_centers = -1;  ///< cap on the number of centres (-1: all N samples)
  OlsCriterion criterion = OlsCriterion::Rmse;
  double ridge = 0.0;  ///< ridge λ of the final output weights (0: plain least squares)
  /// A candidate whose orthogonalised squared norm falls below min_residual·(its raw squared norm) is dropped as
  /// linearly dependent on the chosen ones (duplicate inputs, numerically spanned columns).
  double min_residual = 1e-10;
  /// 0: sweep the candidates on two threads when a second CPU is free and the fit is large enough; 1: on the calling
  /// thread only. The result is the same either way, bit for bit.
  int threads = 0;
};

/// The largest training set fit_ols accepts: it holds two N×N matrices (4 GiB at this N).
inline constexpr std::int64_t kMaxOlsSamples = 16384;

/// Trains an RBFN on X (N×d) → Y (N×k) by OLS forward selection, every training input being a candidate centre.
/// After each added centre the training RMSE of the least-squares network (selected centres + bias) is recorded
/// in info().training_curve (from the orthogonal decomposition, without refitting). Training stops at the margin,
/// at max_centers, when no independent candidate is left ("candidates_exhausted") or when Y is fitted exactly;
/// info().stop_reason and info().reached_margin say which. Output weights by least squares (Eq. 4.3), solved from
/// the same decomposition by back-substitution, or by QR with the ridge term. Throws std::invalid_argument on bad
/// input (non-finite values, shape mismatch, spread <= 0, no samples, margin < 0).
Rbfn fit_ols(const RowsRef& X, const RowsRef& Y, const OlsOptions& options);

/// The hidden-layer size OLS stops at for each margin, read off one training curve (OLS picks the same centres
/// whatever the margin, so this equals retraining with each margin): the smallest m whose curve value passes the
/// criterion's test, or -1 where the curve never gets below the margin.
std::vector<std::int64_t> sizes_for_margins(const std::vector<double>& training_curve,
                                            const std::vector<double>& margins, OlsCriterion criterion,
                                            std::int64_t output_dim);

}  // namespace nico::learning
