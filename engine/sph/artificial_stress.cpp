#include "sph/artificial_stress.hpp"

#include <algorithm>
#include <cmath>

namespace erosion::sph {

void principal_values(const double* s, double out[3]) {
  const double q = (s[0] + s[4] + s[8]) / 3.0;
  const double off = s[1] * s[1] + s[2] * s[2] + s[5] * s[5];
  const double a = s[0] - q, b = s[4] - q, c = s[8] - q;
  const double p2 = a * a + b * b + c * c + 2.0 * off;
  if (!(p2 > 0.0)) {  // sigma = q I
    out[0] = out[1] = out[2] = q;
    return;
  }
  const double p = std::sqrt(p2 / 6.0), inv = 1.0 / p;
  // r = det((sigma - q I) / p) / 2, in [-1, 1] up to round-off.
  const double B0 = a * inv, B4 = b * inv, B8 = c * inv, B1 = s[1] * inv, B2 = s[2] * inv, B5 = s[5] * inv;
  const double det = B0 * (B4 * B8 - B5 * B5) - B1 * (B1 * B8 - B5 * B2) + B2 * (B1 * B5 - B4 * B2);
  const double r = std::clamp(0.5 * det, -1.0, 1.0);
  const double phi = std::acos(r) / 3.0;
  const double cp = std::cos(phi), sp = std::sin(phi);
  // cos(phi + 2 pi / 3) = -cp / 2 - sp sqrt(3) / 2
  out[0] = q + 2.0 * p * cp;
  out[2] = q + 2.0 * p * (-0.5 * cp - 0.8660254037844386 * sp);
  out[1] = 3.0 * q - out[0] - out[2];
}

namespace {

// A unit eigenvector of symmetric s for its simple eigenvalue lambda: the
// longest cross product of two rows of s - lambda I (they span the plane
// normal to it). False if all three vanish.
bool eigenvector(const double* s, double lambda, double n[3]) {
  const double r0[3] = {s[0] - lambda, s[1], s[2]}, r1[3] = {s[3], s[4] - lambda, s[5]},
               r2[3] = {s[6], s[7], s[8] - lambda};
  auto cross = [](const double* u, const double* v, double* w) {
    w[0] = u[1] * v[2] - u[2] * v[1];
    w[1] = u[2] * v[0] - u[0] * v[2];
    w[2] = u[0] * v[1] - u[1] * v[0];
    return w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  };
  double c[3][3];
  const double l[3] = {cross(r0, r1, c[0]), cross(r0, r2, c[1]), cross(r1, r2, c[2])};
  const int k = l[0] >= l[1] ? (l[0] >= l[2] ? 0 : 2) : (l[1] >= l[2] ? 1 : 2);
  if (!(l[k] > 0.0)) return false;
  const double inv = 1.0 / std::sqrt(l[k]);
  for (int d = 0; d < 3; ++d) n[d] = c[k][d] * inv;
  return true;
}

}  // namespace

void artificial_stress(const double* s, double k, double* R) {
  std::fill(R, R + 6, 0.0);
  double lam[3];
  principal_values(s, lam);
  const int tensile = (lam[0] > 0.0) + (lam[1] > 0.0) + (lam[2] > 0.0);
  if (tensile == 0) return;
  if (tensile == 3) {  // R = -k sigma
    R[0] = -k * s[0]; R[1] = -k * s[4]; R[2] = -k * s[8];
    R[3] = -k * s[1]; R[4] = -k * s[5]; R[5] = -k * s[2];
    return;
  }
  // One tensile: R = -k s1 n1 n1^T. Two: R = -k (sigma - s3 n3 n3^T). The
  // eigenvalue used is apart from the others by at least its own magnitude
  // (s1 > 0 >= s2, or s3 <= 0 < s2), so its vector is determined to within
  // round-off of |sigma| / gap, and its term's error stays within round-off of |sigma|.
  const double lambda = tensile == 1 ? lam[0] : lam[2];
  double n[3];
  if (!eigenvector(s, lambda, n)) {
    // Only when lambda is (numerically) repeated: then |lambda| is at the round-off of sigma.
    if (tensile == 1) return;
    n[0] = 1.0; n[1] = n[2] = 0.0;
  }
  const double w = tensile == 1 ? lambda : -lambda;  // the term added to 0 (one) or to sigma (two)
  const double keep = tensile == 1 ? 0.0 : 1.0;
  R[0] = -k * (keep * s[0] + w * n[0] * n[0]);
  R[1] = -k * (keep * s[4] + w * n[1] * n[1]);
  R[2] = -k * (keep * s[8] + w * n[2] * n[2]);
  R[3] = -k * (keep * s[1] + w * n[0] * n[1]);
  R[4] = -k * (keep * s[5] + w * n[1] * n[2]);
  R[5] = -k * (keep * s[2] + w * n[2] * n[0]);
}

}  // namespace erosion::sph
