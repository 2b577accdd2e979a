/// Orthogonal Least Squares centre selection.
///
/// Candidate matrix P (N×N): P(i, j) = g(x_i; c = x_j). Modified Gram–Schmidt with pivoting by error-reduction
/// ratio: the chosen column q is swept out of every remaining candidate (a rank-1 update, one column at a time in
/// mgs_kernel.cpp, deferred on most steps: ols_step.hpp), so the candidates stay orthogonal to the chosen set.
/// Columns live in "slots": slots [0, m) hold the chosen columns in order, [m, active_end) the live candidates, the
/// rest the dropped ones. A(i, j) = q_iᵀp_j/q_iᵀq_i for i < j is the unit upper-triangular factor (P_chosen = Q A),
/// B(i, :) = q_iᵀr/q_iᵀq_i the targets' coefficients, so the weights are A⁻¹B.
///
/// The sweep is bound by L2 bandwidth, so when a second core is free the live candidates are split between the caller
/// and a helper thread (pair_team.hpp), each sweeping and scoring its slice (ols_step.hpp) in its own core's cache.
/// Every candidate's arithmetic is the same on either thread and ties go to the lowest sample index, so the centres,
/// their order and the weights do not depend on the split.

#include "nico/learning/ols.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include "nico/learning/kernel.hpp"
#include "nico/learning/least_squares.hpp"
#include "nico/learning/mgs_kernel.hpp"
#include "nico/learning/ols_step.hpp"
#include "nico/learning/pair_team.hpp"
#include "nico/learning/validate.hpp"

namespace nico::learning {

std::string to_string(OlsCriterion criterion) { return criterion == OlsCriterion::Newrb ? "newrb" : "rmse"; }

OlsCriterion parse_ols_criterion(const std::string& name) {
  if (name == "rmse") return OlsCriterion::Rmse;
  if (name == "newrb") return OlsCriterion::Newrb;
  throw std::invalid_argument("criterion must be \"rmse\" or \"newrb\", got \"" + name + "\"");
}

namespace {

/// Training sets up to this size keep their N×N matrices in per-thread scratch (3·8·N² bytes, 96 MiB at most).
constexpr Eigen::Index kScratchSamples = 2048;

struct Scratch {
  std::vector<double> p, p_raw, a;
};
thread_local Scratch scratch;

/// A pointer to `count` doubles in buf, aligned to 64 bytes (a cache line, one AVX-512 vector): the sweep's
/// vector loads and stores then never straddle two lines whenever N is a multiple of 8.
double* aligned_doubles(std::vector<double>& buf, std::size_t count) {
  constexpr std::size_t kSlack = 64 / sizeof(double);
  if (buf.size() < count + kSlack) buf.resize(count + kSlack);
  const auto address = reinterpret_cast<std::uintptr_t>(buf.data());
  return buf.data() + ((64 - address % 64) % 64) / sizeof(double);
}

/// Two threads sweep the candidates when the training set has at least this many samples and OLS may take at least
/// kTwoThreadSteps steps (smaller fits take less time than starting a thread), and a step only when it touches at
/// least kTwoThreadWork entries; each thread claims kChunkColumns candidates at a time.
constexpr Eigen::Index kTwoThreadSamples = 128, kTwoThreadSteps = 16, kTwoThreadWork = 16384, kChunkColumns = 32;

/// The unit upper-triangular factor in slot order, t(i, l) = α_i of the candidate chosen at step l (row-major m×m,
/// below the diagonal untouched), from the α rows (in the slot order of their step) by replaying the slot swaps.
void gather_factor(Eigen::Index m, Eigen::Index n, const std::vector<std::int64_t>& chosen,
                   const std::vector<std::pair<Eigen::Index, Eigen::Index>>& swaps,
                   const std::vector<std::size_t>& swaps_before, const double* alpha_rows,
                   const std::vector<std::size_t>& alpha_offset, double* t) {
  std::vector<std::int64_t> at(static_cast<std::size_t>(n));  // slot -> sample, as the swaps are replayed
  std::vector<Eigen::Index> slot_of(static_cast<std::size_t>(n));
  std::iota(at.begin(), at.end(), std::int64_t{0});
  std::iota(slot_of.begin(), slot_of.end(), Eigen::Index{0});
  std::size_t s = 0;
  for (Eigen::Index i = 0; i < m; ++i) {
    for (; s < swaps_before[static_cast<std::size_t>(i)]; ++s) {
      const auto [a, b] = swaps[s];
      std::swap(at[static_cast<std::size_t>(a)], at[static_cast<std::size_t>(b)]);
      slot_of[static_cast<std::size_t>(at[static_cast<std::size_t>(a)])] = a;
      slot_of[static_cast<std::size_t>(at[static_cast<std::size_t>(b)])] = b;
    }
    const double* row = alpha_rows + alpha_offset[static_cast<std::size_t>(i)] - (i + 1);
    for (Eigen::Index l = i + 1; l < m; ++l)
      t[i * m + l] = row[slot_of[static_cast<std::size_t>(chosen[static_cast<std::size_t>(l)])]];
  }
}

/// The stopping test after m centres with training RMSE `rmse`.
bool below_margin(double rmse, std::int64_t m, OlsCriterion criterion, double k, double margin) {
  if (criterion == OlsCriterion::Newrb) return m >= 1 && rmse * rmse / k < margin;
  return rmse < margin;
}

}  // namespace

std::vector<std::int64_t> sizes_for_margins(const std::vector<double>& training_curve,
                                            const std::vector<double>& margins, OlsCriterion criterion,
                                            std::int64_t output_dim) {
  if (output_dim < 1) throw std::invalid_argument("sizes_for_margins: output_dim must be >= 1");
  std::vector<std::int64_t> sizes;
  sizes.reserve(margins.size());
  for (double margin : margins) {
    require_non_negative("sizes_for_margins: margin", margin);
    std::int64_t size = -1;
    for (std::size_t m = 0; m < training_curve.size(); ++m)
      if (below_margin(training_curve[m], static_cast<std::int64_t>(m), criterion, static_cast<double>(output_dim),
                       margin)) {
        size = static_cast<std::int64_t>(m);
        break;
      }
    sizes.push_back(size);
  }
  return sizes;
}

Rbfn fit_ols(const RowsRef& X, const RowsRef& Y, const OlsOptions& opt) {
  const std::string who = "fit_ols";
  require_training_data(who, X, Y);
  require_positive(who + ": spread", opt.spread);
  require_non_negative(who + ": margin", opt.margin);
  require_non_negative(who + ": ridge", opt.ridge);
  if (opt.max_centers < -1)
    throw std::invalid_argument(who + ": max_centers must be >= 0 (or None for no limit), got " +
                                std::to_string(opt.max_centers));
  if (!(opt.min_residual > 0.0 && opt.min_residual < 1.0))
    throw std::invalid_argument(who + ": min_residual must lie in (0, 1)");
  if (X.rows() > kMaxOlsSamples)
    throw std::invalid_argument(who + ": " + std::to_string(X.rows()) + " samples is more than OLS's limit of " +
                                std::to_string(kMaxOlsSamples) + " (it holds two N×N matrices)");

  const Eigen::Index n = X.rows(), k = Y.cols();
  const bool newrb = opt.criterion == OlsCriterion::Newrb;
  const Eigen::Index max_m = opt.max_centers < 0 ? n : std::min<Eigen::Index>(opt.max_centers, n);

  // The candidate matrix, and a raw copy (the chosen columns are needed at the end) while it is cheap. Small ones
  // live in per-thread scratch kept between calls: fresh megabytes cost more in page faults than the copy.
  const bool keep_raw = n <= kScratchSamples;
  std::vector<double> local_p, local_raw;
  std::vector<double>& p_buf = keep_raw ? scratch.p : local_p;
  std::vector<double>& raw_buf = keep_raw ? scratch.p_raw : local_raw;
  const auto nn = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  Eigen::Map<Eigen::MatrixXd> P(aligned_doubles(p_buf, nn), n, n);  // column j: the candidate centred at x_j
  {
    const Eigen::MatrixXd coords = X;  // coordinate-major for the kernel
    const double beta = gaussian_scale(opt.spread);
    gaussian_gram(coords.data(), n, X.cols(), beta * beta, P.data());
  }
  Eigen::Map<Eigen::MatrixXd> P_raw(keep_raw ? aligned_doubles(raw_buf, nn) : nullptr, keep_raw ? n : 0,
                                    keep_raw ? n : 0);
  if (keep_raw) P_raw = P;
  const Eigen::RowVectorXd y_mean = Y.colwise().mean();
  Eigen::MatrixXd R(n, k);  // the targets' residual after the chosen regressors
  Eigen::VectorXd u;        // newrb: the constant regressor, orthogonalised against the chosen columns
  if (newrb) {
    R = Y;
    u = Eigen::VectorXd::Ones(n);
  } else {
    R = Y.rowwise() - y_mean;
  }
  // One pass over the candidates: raw norms (the scale of "residual ~ 0"), then for the default criterion the
  // bias goes first (orthogonalising against 1 is centring), then the norms ν_j = ‖p̃_j‖² and S(:, j) = p̃_jᵀr.
  Eigen::VectorXd ref(n), nu(n);
  Eigen::RowVectorXd p_mean(n);
  Eigen::MatrixXd S(k, n);  // downdated per step
  prepare_candidates(P.data(), n, n, !newrb, R.data(), k, ref.data(), p_mean.data(), nu.data(), S.data());
  const Eigen::VectorXd yy = Y.colwise().squaredNorm().transpose();
  const double y_energy = Y.squaredNorm();

  std::vector<std::int64_t> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), std::int64_t{0});
  // α of every step, in slot order: step i's row holds α_i of the slots [i+1, active_end) at that step (the sweep
  // writes it in place, sequentially). Slot swaps are logged, so the factor can be gathered at the end by replaying
  // them; nothing is scattered by sample during the loop.
  std::vector<double> local_a;
  std::vector<double>& a_buf = keep_raw ? scratch.a : local_a;
  const auto an = static_cast<std::size_t>(max_m) * static_cast<std::size_t>(n);
  double* alpha_rows = aligned_doubles(a_buf, an);
  std::vector<std::size_t> alpha_offset;  // row i starts at alpha_rows + alpha_offset[i]
  alpha_offset.reserve(static_cast<std::size_t>(max_m));
  std::vector<std::pair<Eigen::Index, Eigen::Index>> swaps;
  std::vector<std::size_t> swaps_before;  // swaps_before[i]: swaps logged before step i's sweep
  swaps_before.reserve(static_cast<std::size_t>(max_m));
  Eigen::MatrixXd pending(kMaxDeferred, n);  // column j: the α of the sweeps not yet applied to slot j
  Eigen::VectorXd nu_exact = nu;
  int deferred = 0;  // how many of the last chosen columns have not been swept out of the candidates yet
  Eigen::MatrixXd B(max_m, k);
  Eigen::VectorXd a_u = Eigen::VectorXd::Zero(max_m);
  Eigen::Index m = 0, active_end = n;

  auto swap_slots = [&](Eigen::Index a, Eigen::Index b) {
    if (a == b) return;
    P.col(a).swap(P.col(b));
    std::swap(nu[a], nu[b]);
    std::swap(nu_exact[a], nu_exact[b]);
    pending.col(a).swap(pending.col(b));
    std::swap(ref[a], ref[b]);
    S.col(a).swap(S.col(b));
    std::swap(perm[static_cast<std::size_t>(a)], perm[static_cast<std::size_t>(b)]);
    swaps.emplace_back(a, b);
  };
  // The residual energy of the least-squares fit on the chosen columns plus the bias.
  auto residual_energy = [&]() {
    if (!newrb) return R.squaredNorm();
    const double nu_u = u.squaredNorm();
    if (!(nu_u > opt.min_residual * static_cast<double>(n))) return R.squaredNorm();  // 1 already spanned
    return (R - u * ((u.transpose() * R) / nu_u)).squaredNorm();
  };

  // Each step's sweep and scoring of the live candidates, in two slices when a second core is free (the caller and
  // one helper thread; the same arithmetic per candidate whichever thread runs it).
  CandidateSlots slots;
  slots.columns = P.data();
  slots.rows = n;
  slots.nu = nu.data();
  slots.ref = ref.data();
  slots.S = S.data();
  slots.k = k;
  slots.sample = perm.data();
  slots.min_residual = opt.min_residual;
  slots.yy = newrb ? yy.data() : nullptr;
  slots.pending = pending.data();
  slots.nu_exact = nu_exact.data();
  struct Scan {
    const CandidateSlots* slots;
    const SweepStep* step;
    Pick best[2];
  } scan{&slots, nullptr, {}};
  auto scan_chunk = [](void* context, std::ptrdiff_t begin, std::ptrdiff_t end, int thread) {
    auto* s = static_cast<Scan*>(context);
    s->best[thread].merge(scan_candidates(*s->slots, s->step, begin, end));
  };
  const bool two_threads =
      opt.threads != 1 && n >= kTwoThreadSamples && max_m >= kTwoThreadSteps && second_cpu_available();
  PairTeam team(two_threads);
  auto scan_slots = [&](Eigen::Index begin, Eigen::Index end, const SweepStep* step) {
    scan.step = step;
    scan.best[0] = scan.best[1] = Pick{};
    const Eigen::Index work = (end - begin) * n;
    if (team.has_helper() && work >= kTwoThreadWork) {
      if (team.run(begin, begin + (end - begin) / 2, end, kChunkColumns, scan_chunk, &scan))
        scan.best[0].merge(scan.best[1]);
    } else {
      scan_chunk(&scan, begin, end, 0);
    }
    return scan.best[0];
  };

  std::vector<double> curve;
  std::string reason;
  const double kd = static_cast<double>(k);
  Pick next = scan_slots(0, n, nullptr);
  Eigen::RowVectorXd c(k);
  for (;;) {
    const double energy = std::max(residual_energy(), 0.0);
    curve.push_back(std::sqrt(energy / static_cast<double>(n)));
    if (below_margin(curve.back(), m, opt.criterion, kd, opt.margin)) {
      reason = "margin";
      break;
    }
    if (m >= max_m) {
      reason = "max_centers";
      break;
    }
    if (energy <= 1e-28 * y_energy) {
      reason = "exact_fit";
      break;
    }
    if (next.dropped) {  // move the linearly dependent candidates out of the live slots for good
      for (Eigen::Index j = m; j < active_end;) {
        if (is_dependent(slots, j)) {
          swap_slots(j, --active_end);
          if (next.slot == active_end) next.slot = j;
          continue;
        }
        ++j;
      }
    }
    if (next.slot < 0) {
      reason = "candidates_exhausted";
      break;
    }
    swap_slots(m, next.slot);
    // The pick is swept by the deferred columns now, one at a time with fresh α (modified Gram–Schmidt), so that q
    // is orthogonal to the chosen columns to working precision; its norm comes out exact.
    for (Eigen::Index i = m - deferred; i < m; ++i) {
      double a = 0.0;
      mgs_sweep(P.col(m).data(), n, n, 1, P.col(i).data(), 1.0 / nu[i], &a, &nu[m]);
    }
    const double nu_q = nu[m];
    c.noalias() = P.col(m).transpose() * R;  // qᵀr (modified Gram–Schmidt on the targets too)
    B.row(m) = c / nu_q;
    R.noalias() -= P.col(m) * B.row(m);
    alpha_offset.push_back(m == 0 ? 0 : alpha_offset.back() + static_cast<std::size_t>(n - m));
    swaps_before.push_back(swaps.size());
    if (newrb) {
      a_u[m] = P.col(m).dot(u) / nu_q;
      u -= a_u[m] * P.col(m);
    }
    ++m;
    double* alpha = alpha_rows + alpha_offset.back();
    const SweepStep step{P.col(m - 1).data(), nu_q, 1.0 / nu_q, c.data(), alpha, m, deferred, deferred < kMaxDeferred};
    next = scan_slots(m, active_end, &step);  // writes the norms and α_{m−1} in place, in slot order
    deferred = step.defer ? deferred + 1 : 0;
  }
  team.finish();
  RowMatrixXd centers(m, X.cols());
  for (Eigen::Index i = 0; i < m; ++i) centers.row(i) = X.row(perm[static_cast<std::size_t>(i)]);

  TrainingInfo info;
  info.method = "ols";
  info.criterion = to_string(opt.criterion);
  info.margin = opt.margin;
  info.max_centers = opt.max_centers;
  info.ridge = opt.ridge;
  info.num_samples = n;
  info.stop_reason = reason;
  info.reached_margin = reason == "margin";
  info.training_curve = curve;
  info.selected.assign(perm.begin(), perm.begin() + m);

  // H: the raw activations of the chosen centres, N×M. It goes into P's buffer, which is no longer needed (fresh
  // allocations of this size are page faults, a large part of the fit past ~250 centres).
  Eigen::Map<Eigen::MatrixXd> H(P.data(), n, m);
  if (keep_raw) {
    for (Eigen::Index i = 0; i < m; ++i) H.col(i) = P_raw.col(perm[static_cast<std::size_t>(i)]);
  } else {
    H = gaussian_activations(X, centers, opt.spread);
  }
  OutputLayer layer;
  if (opt.ridge > 0.0) {
    layer = solve_output_layer(H, Y, opt.ridge);
  } else {
    // Back-substitution through the Gram–Schmidt factor: P_chosen = Q A, so Y ≈ Q B (+ bias) gives W = A⁻¹B.
    // The unit upper-triangular factor in slot order (below the diagonal: unused), in P_raw's buffer once H holds
    // the columns it was needed for.
    RowMatrixXd local_t;
    if (!keep_raw) local_t.resize(m, m);
    Eigen::Map<RowMatrixXd> A_chosen(keep_raw ? P_raw.data() : local_t.data(), m, m);
    gather_factor(m, n, perm, swaps, swaps_before, alpha_rows, alpha_offset, A_chosen.data());
    const auto T = A_chosen.triangularView<Eigen::UnitUpper>();
    if (newrb) {
      const double nu_u = u.squaredNorm();
      Eigen::RowVectorXd b = Eigen::RowVectorXd::Zero(k);
      if (nu_u > opt.min_residual * static_cast<double>(n)) b = (u.transpose() * R) / nu_u;
      layer.weights = T.solve(B.topRows(m) - a_u.head(m) * b);  // 1 = Q a_u + ũ
      layer.bias = b.transpose();
    } else {
      layer.weights = T.solve(B.topRows(m));
      Eigen::RowVectorXd chosen_mean(m);
      for (Eigen::Index i = 0; i < m; ++i) chosen_mean[i] = p_mean[perm[static_cast<std::size_t>(i)]];
      layer.bias = (y_mean - chosen_mean * layer.weights).transpose();
    }
  }
  // The training RMSE of the network itself (not of the decomposition).
  auto fitted_rmse = [&](const OutputLayer& l) {
    if (!l.weights.allFinite() || !l.bias.allFinite()) return std::numeric_limits<double>::infinity();
    Eigen::MatrixXd res = Y;
    res.rowwise() -= l.bias.transpose();
    res.noalias() -= H * l.weights;
    return std::sqrt(res.squaredNorm() / static_cast<double>(n));
  };
  double rmse = fitted_rmse(layer);
  // The factor can be ill-conditioned near min_residual; if back-substitution lost accuracy against the curve,
  // refit the same centres by the rank-revealing solver and keep the better one.
  const double scale = std::sqrt(y_energy / static_cast<double>(n));
  if (opt.ridge == 0.0 && !(rmse <= curve.back() * (1.0 + 1e-6) + 1e-9 * scale)) {
    OutputLayer refit = solve_output_layer(H, Y, 0.0);
    const double refit_rmse = fitted_rmse(refit);
    if (refit_rmse < rmse) {
      layer = std::move(refit);
      rmse = refit_rmse;
    }
  }
  if (!std::isfinite(rmse)) throw std::runtime_error(who + ": the least-squares output weights are not finite");
  info.training_rmse = rmse;
  return Rbfn(std::move(centers), std::move(layer.weights), std::move(layer.bias), opt.spread, std::move(info));
}

}  // namespace nico::learning
