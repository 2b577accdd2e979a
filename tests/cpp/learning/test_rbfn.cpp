/// Rbfn: the basis, predict (one point and batches) and the analytic Jacobian against central differences.

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "fixtures.hpp"
#include "nico/learning/rbfn.hpp"

namespace nico::learning {
namespace {

Rbfn random_net(Eigen::Index m, Eigen::Index d, Eigen::Index k, double spread, unsigned seed) {
  const RowMatrixXd C = test::uniform(m, d, -90, 90, seed);
  const RowMatrixXd W = test::uniform(m, k, -50, 50, seed + 1);
  const RowMatrixXd b = test::uniform(k, 1, -10, 10, seed + 2);
  return Rbfn(C, W, b.col(0), spread);
}

TEST(Rbfn, BasisIsHalfAtTheSpread) {
  RowMatrixXd C(1, 2);
  C << 1.0, 2.0;
  RowMatrixXd W(1, 1);
  W << 1.0;
  const Rbfn net(C, W, Eigen::VectorXd::Zero(1), 3.0);
  EXPECT_DOUBLE_EQ(net.predict(Eigen::Vector2d(1.0, 2.0))[0], 1.0);
  EXPECT_NEAR(net.predict(Eigen::Vector2d(4.0, 2.0))[0], std::exp(-0.8326 * 0.8326), 1e-15);
  EXPECT_NEAR(net.predict(Eigen::Vector2d(4.0, 2.0))[0], 0.5, 1e-4);
}

TEST(Rbfn, PredictMatchesTheFormula) {
  const Rbfn net = random_net(7, 3, 2, 60.0, 1);
  const Eigen::Vector3d x(10.0, -20.0, 5.0);
  Eigen::Vector2d expected = net.bias();
  for (Eigen::Index m = 0; m < 7; ++m) {
    const double r = (x - net.centers().row(m).transpose()).norm();
    expected += net.weights().row(m).transpose() * std::exp(-std::pow(r * 0.8326 / 60.0, 2));
  }
  EXPECT_LT((net.predict(x) - expected).norm(), 1e-12 * expected.norm());
}

TEST(Rbfn, BatchEqualsOnePointAtATime) {
  const Rbfn net = random_net(150, 6, 3, 130.0, 2);
  const RowMatrixXd X = test::uniform(50, 6, -90, 90, 3);
  const RowMatrixXd F = net.predict_batch(X);
  for (Eigen::Index i = 0; i < X.rows(); ++i)
    EXPECT_LT((F.row(i).transpose() - net.predict(X.row(i).transpose())).norm(), 1e-9);
}

TEST(Rbfn, JacobianMatchesCentralDifferences) {
  for (unsigned seed = 0; seed < 5; ++seed) {
    const Rbfn net = random_net(40, 6, 3, 130.0, 10 + seed);
    const Eigen::VectorXd x = test::uniform(1, 6, -90, 90, 100 + seed).row(0).transpose();
    const Eigen::MatrixXd J = net.jacobian(x);
    ASSERT_EQ(J.rows(), 3);
    ASSERT_EQ(J.cols(), 6);
    Eigen::MatrixXd Jn(3, 6);
    const double h = 1e-3;
    for (int j = 0; j < 6; ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      Jn.col(j) = (net.predict(xp) - net.predict(xm)) / (2 * h);
    }
    EXPECT_LT((J - Jn).norm(), 1e-6 * J.norm()) << "seed " << seed;
  }
}

TEST(Rbfn, PredictWithJacobianAgrees) {
  const Rbfn net = random_net(30, 4, 2, 50.0, 7);
  const Eigen::Vector4d x(1, 2, 3, 4);
  Eigen::VectorXd f;
  Eigen::MatrixXd J;
  net.predict_with_jacobian(x, f, J);
  EXPECT_LT((f - net.predict(x)).norm(), 1e-12);
  EXPECT_LT((J - net.jacobian(x)).norm(), 1e-12);
}

TEST(Rbfn, NoCentresIsTheBias) {
  const Rbfn net(RowMatrixXd(0, 2), RowMatrixXd(0, 3), Eigen::Vector3d(1, 2, 3), 1.0);
  EXPECT_EQ(net.predict(Eigen::Vector2d(5, 5)), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(net.jacobian(Eigen::Vector2d(5, 5)), Eigen::MatrixXd::Zero(3, 2));
  EXPECT_EQ(net.predict_batch(RowMatrixXd::Zero(4, 2)).rows(), 4);
}

TEST(Rbfn, RejectsBadParameters) {
  RowMatrixXd C = RowMatrixXd::Zero(2, 2), W = RowMatrixXd::Zero(2, 1);
  EXPECT_THROW(Rbfn(C, W, Eigen::VectorXd::Zero(1), 0.0), std::invalid_argument);
  EXPECT_THROW(Rbfn(C, W, Eigen::VectorXd::Zero(1), -1.0), std::invalid_argument);
  EXPECT_THROW(Rbfn(C, W, Eigen::VectorXd::Zero(1), NAN), std::invalid_argument);
  EXPECT_THROW(Rbfn(C, W, Eigen::VectorXd::Zero(2), 1.0), std::invalid_argument);
  EXPECT_THROW(Rbfn(C, RowMatrixXd::Zero(3, 1), Eigen::VectorXd::Zero(1), 1.0), std::invalid_argument);
  C(1, 1) = INFINITY;
  EXPECT_THROW(Rbfn(C, W, Eigen::VectorXd::Zero(1), 1.0), std::invalid_argument);
  const Rbfn net(RowMatrixXd::Zero(2, 2), W, Eigen::VectorXd::Zero(1), 1.0);
  EXPECT_THROW(net.predict(Eigen::Vector3d(1, 2, 3)), std::invalid_argument);
  EXPECT_THROW(net.predict_batch(RowMatrixXd::Zero(3, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace nico::learning

#include "nico/learning/mgs_kernel.hpp"

namespace nico::learning {
namespace {

TEST(Kernel, VectorExpMatchesStdExp) {
  std::vector<double> d2, out;
  for (int i = 0; i < 20000; ++i) d2.push_back(i * i * 1e-5 + (i % 7) * 1e-3);  // 0 … 4000 after scaling
  d2.push_back(-1.0);                                                           // clamped to 0 → 1
  d2.push_back(1e300);                                                          // underflows to 0
  out.resize(d2.size());
  const double beta2 = 0.173;
  gaussian_of_squared_distances(d2.data(), static_cast<std::ptrdiff_t>(d2.size()), beta2, out.data());
  double worst = 0.0;
  for (std::size_t i = 0; i + 2 < d2.size(); ++i) {
    const double ref = std::exp(-beta2 * d2[i]);
    if (ref < 1e-300) continue;
    worst = std::max(worst, std::abs(out[i] - ref) / ref);
  }
  EXPECT_LT(worst, 5e-16);
  EXPECT_EQ(out[d2.size() - 2], 1.0);
  EXPECT_EQ(out[d2.size() - 1], 0.0);
}

TEST(Kernel, GramIsSymmetricAndExact) {
  const RowMatrixXd X = test::uniform(37, 5, -3, 3, 77);
  std::vector<double> coords(37 * 5), out(37 * 37);
  for (int i = 0; i < 37; ++i)
    for (int l = 0; l < 5; ++l) coords[l * 37 + i] = X(i, l);
  gaussian_gram(coords.data(), 37, 5, 0.4, out.data());
  for (int i = 0; i < 37; ++i)
    for (int j = 0; j < 37; ++j) {
      const double a = 0.4 * (X.row(i) - X.row(j)).squaredNorm();
      const double ref = std::exp(-a);
      EXPECT_NEAR(out[j * 37 + i], ref, 4e-16 * ref * (1.0 + a));  // a's own rounding is amplified by a
      EXPECT_EQ(out[j * 37 + i], out[i * 37 + j]);
    }
}

// The sweep and the first pass work on blocks of columns; every column's result must be the one it gets alone
// (bit for bit: OLS's choices must not depend on where a candidate sits), and match a plain loop to rounding.
TEST(Kernel, SweepAndPrepareAreColumnwise) {
  for (const std::ptrdiff_t rows : {37, 40}) {
    for (const std::ptrdiff_t cols : {0, 1, 2, 3, 4, 5, 6, 7, 9, 13}) {
      const std::ptrdiff_t stride = rows + 3;
      const RowMatrixXd src = test::uniform(cols + 1, stride, -1, 1, 5 + static_cast<unsigned>(cols));
      std::vector<double> block(static_cast<std::size_t>(stride * (cols + 1)));
      for (std::ptrdiff_t j = 0; j <= cols; ++j)
        for (std::ptrdiff_t i = 0; i < stride; ++i) block[static_cast<std::size_t>(j * stride + i)] = src(j, i);
      std::vector<double> q(block.begin() + cols * stride, block.begin() + cols * stride + rows);
      const double q2 = std::inner_product(q.begin(), q.end(), q.begin(), 0.0);
      std::vector<double> plain = block, alpha(static_cast<std::size_t>(cols) + 1), norm2(alpha.size());
      mgs_sweep(block.data(), rows, stride, cols, q.data(), 1.0 / q2, alpha.data(), norm2.data());
      for (std::ptrdiff_t j = 0; j < cols; ++j) {
        std::vector<double> one(plain.begin() + j * stride, plain.begin() + j * stride + rows);
        double a1 = 0.0, n1 = 0.0;
        mgs_sweep(one.data(), rows, rows, 1, q.data(), 1.0 / q2, &a1, &n1);
        EXPECT_EQ(alpha[static_cast<std::size_t>(j)], a1);
        EXPECT_EQ(norm2[static_cast<std::size_t>(j)], n1);
        double dot = 0.0, nrm = 0.0;
        for (std::ptrdiff_t i = 0; i < rows; ++i) dot += q[static_cast<std::size_t>(i)] * plain[j * stride + i];
        const double a = dot / q2;
        EXPECT_NEAR(alpha[static_cast<std::size_t>(j)], a, 1e-13 * (1.0 + std::abs(a)));
        for (std::ptrdiff_t i = 0; i < rows; ++i) {
          const double x = plain[j * stride + i] - a * q[static_cast<std::size_t>(i)];
          EXPECT_EQ(block[static_cast<std::size_t>(j * stride + i)], one[static_cast<std::size_t>(i)]);
          EXPECT_NEAR(block[static_cast<std::size_t>(j * stride + i)], x, 1e-13);
          nrm += x * x;
        }
        EXPECT_NEAR(norm2[static_cast<std::size_t>(j)], nrm, 1e-12 * (1.0 + nrm));
        for (std::ptrdiff_t i = rows; i < stride; ++i)  // the padding between columns is left alone
          EXPECT_EQ(block[static_cast<std::size_t>(j * stride + i)], plain[static_cast<std::size_t>(j * stride + i)]);
      }
      // The first pass: contiguous columns (stride = rows), k = 2 targets, centred.
      std::vector<double> cand(static_cast<std::size_t>(rows * cols)), r(static_cast<std::size_t>(rows * 2));
      for (std::ptrdiff_t j = 0; j < cols; ++j)
        for (std::ptrdiff_t i = 0; i < rows; ++i) cand[static_cast<std::size_t>(j * rows + i)] = src(j, i);
      for (std::ptrdiff_t i = 0; i < 2 * rows; ++i) r[static_cast<std::size_t>(i)] = std::sin(0.3 * i);
      const std::vector<double> cand0 = cand;
      std::vector<double> ref(static_cast<std::size_t>(cols) + 1), mean(ref.size()), nu(ref.size()), S(2 * ref.size());
      prepare_candidates(cand.data(), rows, cols, true, r.data(), 2, ref.data(), mean.data(), nu.data(), S.data());
      for (std::ptrdiff_t j = 0; j < cols; ++j) {
        std::vector<double> one(cand0.begin() + j * rows, cand0.begin() + (j + 1) * rows);
        double ref1 = 0.0, mean1 = 0.0, nu1 = 0.0, S1[2] = {0.0, 0.0};
        prepare_candidates(one.data(), rows, 1, true, r.data(), 2, &ref1, &mean1, &nu1, S1);
        const auto u = static_cast<std::size_t>(j);
        EXPECT_EQ(ref[u], ref1);
        EXPECT_EQ(mean[u], mean1);
        EXPECT_EQ(nu[u], nu1);
        EXPECT_EQ(S[2 * u], S1[0]);
        EXPECT_EQ(S[2 * u + 1], S1[1]);
        double sum = 0.0;
        for (std::ptrdiff_t i = 0; i < rows; ++i) sum += cand0[static_cast<std::size_t>(j * rows + i)];
        EXPECT_NEAR(mean[u], sum / static_cast<double>(rows), 1e-15);
        for (std::ptrdiff_t i = 0; i < rows; ++i)
          EXPECT_EQ(cand[static_cast<std::size_t>(j * rows + i)], one[static_cast<std::size_t>(i)]);
      }
    }
  }
}

// A sweep with deferred sweeps subtracts them first, as a plain loop would (to rounding), and again gives every
// column the result it gets alone; mgs_dots gives the α of a sweep without deferred ones, bit for bit.
TEST(Kernel, DeferredSweepsAndDotsAreColumnwise) {
  constexpr int kMax = DeferredSweeps::kMax;
  for (const std::ptrdiff_t rows : {37, 40}) {
    for (int count = 0; count <= kMax; ++count) {
      for (const std::ptrdiff_t cols : {1, 2, 3, 5, 9}) {
        const std::ptrdiff_t stride = rows + 3;
        const auto seed = static_cast<unsigned>(100 + 10 * count + cols);
        const RowMatrixXd src = test::uniform(cols, stride, -1, 1, seed);
        const RowMatrixXd qsrc = test::uniform(count + 1, rows, -1, 1, seed + 1);
        const RowMatrixXd csrc = test::uniform(cols, kMax, -0.5, 0.5, seed + 2);
        const std::vector<double> plain(src.data(), src.data() + src.size());    // column j at j·stride
        const std::vector<double> qs(qsrc.data(), qsrc.data() + qsrc.size());    // q_0 … q_{count−1}, then q
        const std::vector<double> coef(csrc.data(), csrc.data() + csrc.size());  // kMax per column
        const double* q = qs.data() + count * rows;
        const double q2 = std::inner_product(q, q + rows, q, 0.0);
        std::vector<double> block = plain, dots(static_cast<std::size_t>(cols)), alpha(dots.size()), norm2(dots.size());
        mgs_dots(block.data(), rows, stride, cols, q, 1.0 / q2, dots.data());
        EXPECT_EQ(block, plain);
        mgs_sweep(block.data(), rows, stride, cols, q, 1.0 / q2, alpha.data(), norm2.data(),
                  DeferredSweeps{qs.data(), count, coef.data(), kMax});
        for (std::ptrdiff_t j = 0; j < cols; ++j) {
          const auto u = static_cast<std::size_t>(j);
          const auto at = [&](std::ptrdiff_t i) { return static_cast<std::size_t>(j * stride + i); };
          std::vector<double> one(plain.begin() + j * stride, plain.begin() + j * stride + rows);
          double a1 = 0.0, n1 = 0.0;
          mgs_sweep(one.data(), rows, rows, 1, q, 1.0 / q2, &a1, &n1,
                    DeferredSweeps{qs.data(), count, coef.data() + j * kMax, kMax});
          EXPECT_EQ(alpha[u], a1);
          EXPECT_EQ(norm2[u], n1);
          if (count == 0) EXPECT_EQ(dots[u], alpha[u]);
          std::vector<double> x(plain.begin() + j * stride, plain.begin() + j * stride + rows);
          for (int l = 0; l < count; ++l)
            for (std::ptrdiff_t i = 0; i < rows; ++i)
              x[static_cast<std::size_t>(i)] -= coef[u * kMax + static_cast<std::size_t>(l)] * qs[l * rows + i];
          const double a = std::inner_product(x.begin(), x.end(), q, 0.0) / q2;
          EXPECT_NEAR(alpha[u], a, 1e-13 * (1.0 + std::abs(a)));
          double nrm = 0.0;
          for (std::ptrdiff_t i = 0; i < rows; ++i) {
            const double xi = x[static_cast<std::size_t>(i)] - a * q[i];
            EXPECT_EQ(block[at(i)], one[static_cast<std::size_t>(i)]);
            EXPECT_NEAR(block[at(i)], xi, 1e-13);
            nrm += xi * xi;
          }
          EXPECT_NEAR(norm2[u], nrm, 1e-12 * (1.0 + nrm));
          for (std::ptrdiff_t i = rows; i < stride; ++i) EXPECT_EQ(block[at(i)], plain[at(i)]);  // padding untouched
        }
      }
    }
  }
}

}  // namespace
}  // namespace nico::learning
