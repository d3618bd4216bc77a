#pragma once
// One-point hexahedron kinematics (Flanagan & Belytschko, IJNME 17 (1981) 679).
// The uniform-strain gradient is b_a = (dV/dx_a) / V, with V the exact
// volume of the trilinear element. dV/dx_a is a quadratic polynomial of the
// node coordinates: derived symbolically from V = integral of det J over the
// parent cube (done once with sympy), written out for node 0 and carried to
// the other nodes by the rotations of the cube and to y, z by the cyclic
// substitution x -> y -> z -> x. Because V is exact, sum_a x_a (x) b_a = I on
// any hexahedron (a linear velocity field gives the exact L: the patch test)
// and a uniform stress gives zero net force at interior nodes.
// Node order: 0-3 counter-clockwise at zeta = -1, 4-7 above them.

namespace erosion::fe {

// Node relabelling that brings node a to the place of node 0 by a proper
// rotation of the cube (orientation kept).
constexpr int kHexRotation[8][8] = {
    {0, 1, 2, 3, 4, 5, 6, 7}, {1, 0, 4, 5, 2, 3, 7, 6}, {2, 3, 0, 1, 6, 7, 4, 5}, {3, 2, 6, 7, 0, 1, 5, 4},
    {4, 5, 1, 0, 7, 6, 2, 3}, {5, 4, 7, 6, 1, 0, 3, 2}, {6, 7, 3, 2, 5, 4, 0, 1}, {7, 6, 5, 4, 3, 2, 1, 0}};

// Flanagan-Belytschko hourglass base vectors (xi eta, eta zeta, zeta xi, xi eta zeta).
constexpr double kHourglassBase[4][8] = {{1, -1, 1, -1, 1, -1, 1, -1},
                                         {1, 1, -1, -1, -1, -1, 1, 1},
                                         {1, -1, -1, 1, -1, 1, 1, -1},
                                         {-1, 1, -1, 1, 1, -1, 1, -1}};

// The kernels below are templates on the number type T: double for one
// element, or a GCC vector of doubles (fe_body.cpp) for several elements in
// lock step, one per lane. Each lane does exactly the scalar operations in the
// same order, so both give the same bits.

// 12 dV/dx_0 in terms of the y and z coordinates, relabelled by p.
template <class T>
inline T twelve_dvdx0(const T* y, const T* z, const int* p) {
  const T y1 = y[p[1]], y2 = y[p[2]], y3 = y[p[3]], y4 = y[p[4]], y5 = y[p[5]], y7 = y[p[7]];
  const T z1 = z[p[1]], z2 = z[p[2]], z3 = z[p[3]], z4 = z[p[4]], z5 = z[p[5]], z7 = z[p[7]];
  return y1 * (z4 + z5 - z2 - z3) + y2 * (z1 - z3) + y3 * (z1 + z2 - z4 - z7) + y4 * (z3 + z7 - z1 - z5) +
         y5 * (z4 - z1) + y7 * (z3 - z4);
}

// Volume gradient dV/dx_a (gx, gy, gz per node) and the volume.
template <class T>
inline T hex_volume_gradient(const T* x, const T* y, const T* z, T* gx, T* gy, T* gz) {
  constexpr double twelfth = 1.0 / 12.0;
  T v{};
#pragma GCC unroll 8
  for (int a = 0; a < 8; ++a) {  // unrolled: the relabelling folds into fixed offsets
    const int* p = kHexRotation[a];
    gx[a] = twelfth * twelve_dvdx0(y, z, p);
    gy[a] = twelfth * twelve_dvdx0(z, x, p);
    gz[a] = twelfth * twelve_dvdx0(x, y, p);
    v += x[a] * gx[a];  // sum_a x_a dV/dx_a = V (V is homogeneous)
  }
  return v;
}

}  // namespace erosion::fe
