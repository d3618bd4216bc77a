#pragma once
// Gray, Monaghan & Swift (CMAME 190 (2001) 6641) artificial stress against
// the tensile instability: in the principal frame of the Cauchy stress,
//   R^a = -eps sigma^a / rho^2   for each tensile principal stress sigma^a > 0,
//   R^a = 0                      otherwise,
// rotated back. Only one eigenvector is ever needed: with one tensile
// principal stress R = -k s1 n1 n1^T, with two R = -k (sigma - s3 n3 n3^T),
// with three R = -k sigma (k = eps / rho^2).
namespace erosion::sph {

// sigma row-major (symmetric); R out as xx yy zz xy yz zx. k = eps / rho^2.
void artificial_stress(const double* sigma, double k, double* R);

// The principal stresses of a symmetric sigma, largest first (Smith,
// CACM 4 (1961) 168: the trigonometric roots of the characteristic cubic).
void principal_values(const double* sigma, double out[3]);

}  // namespace erosion::sph
