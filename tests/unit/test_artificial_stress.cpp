// The artificial stress of Gray et al. (2001) from the closed-form principal
// stresses and one eigenvector, against Eigen's iterative (QR) eigen-solver
// on random, repeated-eigenvalue and sign-boundary stresses.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "sph/artificial_stress.hpp"

using namespace erosion::sph;

namespace {

// R from the full eigen-decomposition: -k sigma^a n n^T over the tensile sigma^a.
void reference(const double* s, double k, double* R) {
  Eigen::Matrix3d S;
  S << s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(S);
  Eigen::Vector3d d = es.eigenvalues();
  for (int a = 0; a < 3; ++a) d[a] = d[a] > 0 ? -k * d[a] : 0.0;
  const Eigen::Matrix3d Rm = es.eigenvectors() * d.asDiagonal() * es.eigenvectors().transpose();
  const double r[6] = {Rm(0, 0), Rm(1, 1), Rm(2, 2), Rm(0, 1), Rm(1, 2), Rm(2, 0)};
  std::copy(r, r + 6, R);
}

// sigma = Q diag(l) Q^T with a random rotation Q.
void rotated(const double l[3], std::mt19937& rng, double* s) {
  std::normal_distribution<double> g;
  Eigen::Matrix3d A;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) A(a, b) = g(rng);
  const Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(A).householderQ();
  const Eigen::Matrix3d S = Q * Eigen::Vector3d(l[0], l[1], l[2]).asDiagonal() * Q.transpose();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) s[3 * a + b] = 0.5 * (S(a, b) + S(b, a));
}

double worst_error(const double* s, double k) {
  double R[6], Rr[6];
  artificial_stress(s, k, R);
  reference(s, k, Rr);
  double scale = 0, err = 0;
  for (int c = 0; c < 9; ++c) scale = std::max(scale, std::fabs(s[c]));
  for (int c = 0; c < 6; ++c) err = std::max(err, std::fabs(R[c] - Rr[c]));
  return scale > 0 ? err / (k * scale) : err;
}

}  // namespace

TEST_CASE("Artificial stress: closed-form principal stresses and one eigenvector agree with Eigen's solver", "[sph]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double k = 0.3 / (4430.0 * 4430.0);
  double worst = 0;
  SECTION("random stresses, all sign patterns") {
    for (int n = 0; n < 20000; ++n) {
      const double l[3] = {1e9 * u(rng), 1e9 * u(rng), 1e9 * u(rng)};
      double s[9];
      rotated(l, rng, s);
      worst = std::max(worst, worst_error(s, k));
    }
    INFO("worst error / (k |sigma|): " << worst);
    CHECK(worst < 1e-12);  // measured 4.0e-15
  }
  SECTION("repeated and nearly repeated principal stresses, and ones at zero") {
    const double cases[][3] = {{1, 1, -1},   {1, -1, -1}, {1, 1, 1},        {-1, -1, -1},   {2, 0, 0},
                               {0, 0, -2},   {0, 0, 0},   {1, 1 - 1e-9, -3}, {1e-9, 0, -1}, {1, -1e-12, -1e-12},
                               {5, 5, 5 - 1e-14}, {1, 0, -1}};
    for (const auto& c : cases)
      for (int n = 0; n < 200; ++n) {
        const double l[3] = {1e9 * c[0], 1e9 * c[1], 1e9 * c[2]};
        double s[9];
        rotated(l, rng, s);
        worst = std::max(worst, worst_error(s, k));
      }
    // Near a repeated root the trigonometric roots are good to sqrt(eps): a
    // principal stress of 0 comes out as +-1e-8 |sigma| (Eigen's computeDirect,
    // the engine's solver before, errs as much: 1.3e-8 on these). Measured 1.3e-8.
    INFO("worst error / (k |sigma|): " << worst);
    CHECK(worst < 5e-8);
  }
  SECTION("a uniaxial tension along a known axis gives -k sigma n n^T exactly") {
    const double s[9] = {3e8, 0, 0, 0, -1e8, 0, 0, 0, -2e8};
    double R[6];
    artificial_stress(s, k, R);
    CHECK(R[0] == Approx(-k * 3e8).epsilon(1e-14));
    for (int c = 1; c < 6; ++c) CHECK(std::fabs(R[c]) < 1e-14 * k * 3e8);
  }
}

TEST_CASE("Principal stresses: the roots of a known tensor, largest first", "[sph]") {
  // sigma = [[2, 1, 0], [1, 2, 0], [0, 0, 5]]: eigenvalues 5, 3, 1.
  const double s[9] = {2, 1, 0, 1, 2, 0, 0, 0, 5};
  double l[3];
  principal_values(s, l);
  CHECK(l[0] == Approx(5.0).epsilon(1e-14));
  CHECK(l[1] == Approx(3.0).epsilon(1e-14));
  CHECK(l[2] == Approx(1.0).epsilon(1e-14));
}
