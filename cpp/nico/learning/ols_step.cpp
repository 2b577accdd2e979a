/// One step of OLS over a slice of the live candidates.

#include "nico/learning/ols_step.hpp"

#include <Eigen/Core>

#include "nico/learning/mgs_kernel.hpp"

namespace nico::learning {

void Pick::merge(const Pick& other) {
  dropped = dropped || other.dropped;
  if (other.slot < 0) return;
  if (slot < 0 || other.score > score || (other.score == score && other.sample < sample)) {
    score = other.score;
    slot = other.slot;
    sample = other.sample;
  }
}

namespace {

/// ‖s‖² of k values, summed as Eigen's squaredNorm sums them (for k <= 3: the
/// first pair, then the third).
template <int K>
inline double squared_norm(const double* s, std::ptrdiff_t k) {
  if constexpr (K == 1) return s[0] * s[0];
  if constexpr (K == 2) return s[0] * s[0] + s[1] * s[1];
  if constexpr (K == 3) return (s[0] * s[0] + s[1] * s[1]) + s[2] * s[2];
  return Eigen::Map<const Eigen::VectorXd>(s, k).squaredNorm();
}

/// The scoring loop for K outputs (0: any number, k).
template <int K>
void score_slice(const CandidateSlots& c, const SweepStep* step, std::ptrdiff_t begin, std::ptrdiff_t end, Pick& best) {
  const std::ptrdiff_t k = K > 0 ? K : c.k;
  for (std::ptrdiff_t j = begin; j < end; ++j) {
    if (is_dependent(c, j)) {
      best.dropped = true;
      continue;
    }
    double* s = c.S + j * k;
    if (step) {
      const double a = step->alpha[j - step->first];
      for (std::ptrdiff_t l = 0; l < k; ++l) s[l] -= step->c[l] * a;
    }
    double score = 0.0;
    if (c.yy) {
      for (std::ptrdiff_t l = 0; l < k; ++l)
        if (c.yy[l] > 0.0) {
          const double e = s[l] * s[l] / (c.nu[j] * c.yy[l]);
          score += e * e;
        }
    } else {
      score = squared_norm<K>(s, k) / c.nu[j];
    }
    if (score > best.score || (score == best.score && c.sample[j] < best.sample)) {
      best.score = score;
      best.slot = j;
      best.sample = c.sample[j];
    }
  }
}

}  // namespace

Pick scan_candidates(const CandidateSlots& c, const SweepStep* step, std::ptrdiff_t begin, std::ptrdiff_t end) {
  Pick best;
  if (begin >= end) return best;
  if (step)
    mgs_sweep(c.columns + begin * c.rows, c.rows, c.rows, end - begin, step->q, step->inv_nu,
              step->alpha + (begin - step->first), c.nu + begin);
  switch (c.k) {
    case 1:
      score_slice<1>(c, step, begin, end, best);
      break;
    case 2:
      score_slice<2>(c, step, begin, end, best);
      break;
    case 3:
      score_slice<3>(c, step, begin, end, best);
      break;
    default:
      score_slice<0>(c, step, begin, end, best);
  }
  return best;
}

}  // namespace nico::learning
