#pragma once
/// The two hot loops of OLS on plain pointers, so that CPU-specific clones (AVX-512, AVX2, baseline) hold no Eigen.

#include <cstddef>

namespace nico::learning {

/// Sweeps not yet applied to a set of columns: `count` chosen columns q_l = q + l·rows (l < count, contiguous) and
/// column j's coefficients on them, coef[j·coef_stride + l].
struct DeferredSweeps {
  static constexpr int kMax = 4;  ///< the most one sweep applies (count <= kMax)
  const double* q = nullptr;
  int count = 0;
  const double* coef = nullptr;
  std::ptrdiff_t coef_stride = 0;
};

/// One modified Gram–Schmidt sweep: for each of `cols` columns p (length `rows`, column j at columns + j·stride):
/// first p ← p − Σ_l coef_l·q_l over the deferred sweeps (in their order), then alpha[j] = (q·p)·inv_nu,
/// p ← p − alpha[j]·q, norm2[j] = ‖p‖² (the new norm, exact rather than downdated).
void mgs_sweep(double* columns, std::ptrdiff_t rows, std::ptrdiff_t stride, std::ptrdiff_t cols, const double* q,
               double inv_nu, double* alpha, double* norm2, const DeferredSweeps& deferred = {});

/// The first half of a sweep alone: alpha[j] = (q·p_j)·inv_nu for `cols` columns (as in mgs_sweep), which stay
/// unchanged.
void mgs_dots(const double* columns, std::ptrdiff_t rows, std::ptrdiff_t stride, std::ptrdiff_t cols, const double* q,
              double inv_nu, double* alpha);

/// The symmetric Gaussian matrix of n points with themselves: out(i, j) = exp(-beta2·‖x_i − x_j‖²), column-major
/// n×n. xt holds the points coordinate-major (xt[l·n + i] = coordinate l of point i), d coordinates; the distances
/// are summed directly (no ‖x‖² + ‖c‖² − 2xᵀc cancellation) and each pair is evaluated once.
void gaussian_gram(const double* xt, std::ptrdiff_t n, std::ptrdiff_t d, double beta2, double* out);

/// out[i] = exp(-beta2·max(d2[i], 0)) for n values; within 2 ulp of std::exp (values below 1e-307 become 0).
void gaussian_of_squared_distances(const double* d2, std::ptrdiff_t n, double beta2, double* out);

/// OLS's first pass over the n×cols candidates (column-major, stride rows): ref[j] = ‖p_j‖²; if `centre`,
/// mean[j] = mean of p_j and p_j ← p_j − mean[j] (the bias taken first), else mean[j] = 0; nu[j] = ‖p_j‖² after
/// that; S[j·k + l] = p_jᵀr_l for the k columns of r (column-major, rows×k).
void prepare_candidates(double* columns, std::ptrdiff_t rows, std::ptrdiff_t cols, bool centre, const double* r,
                        std::ptrdiff_t k, double* ref, double* mean, double* nu, double* S);

}  // namespace nico::learning
