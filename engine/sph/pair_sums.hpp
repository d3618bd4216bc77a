#pragma once
// The two neighbour sums of an SPH step for one particle i, four pairs at a
// time in GCC vector lanes (AVX2 where the processor has it, else the same
// four-lane arithmetic as two SSE2 halves: the same roundings, no FMA, so
// the same bits on every x86-64). Pair ranges are padded to a multiple of
// four with j = i, whose separation is zero, so the padding adds exact zeros.
#include <cstddef>
#include <cstdint>

namespace erosion::sph {

constexpr std::size_t kPairLanes = 4;

// Per-particle records the neighbours read (see SphSolver): x y z V vx vy vz intact
constexpr std::size_t kGradStride = 8;
// x y z V vx vy vz m c rho P[9] R[6] and 3 unused (whole groups of four),
// P = sigma C, R the artificial stress
constexpr std::size_t kForceStride = 28;

struct GradientConstants {
  double inv_h;     // 1/h
  double wr_scale;  // W'(r)/r = wr_scale t^3, t = 1 - q/2
  double as_scale;  // W(r)/W(spacing) = as_scale t^4 (2q + 1)
  bool artificial_stress;
};

// On entry pw[k] holds r^2 of pair k in [first, last); on return W'(r)/r,
// and pa[k] the artificial-stress factor (W/W(spacing))^4 (0 when off).
// sums: M (xx xy xz yy yz zz) = sum V_j (-W'/r) d d^T and
// Lr (9, row-major) = sum V_j (v_j - v_i) (x) (-W'/r) d, d = x_j - x_i.
void gradient_pair_sums(const double* rec, const std::int32_t* pj, double* pw, double* pa, std::size_t first,
                        std::size_t last, const double* rec_i, const GradientConstants& c, double sums[15]);

struct ForceConstants {
  double alpha, beta;  // Monaghan viscosity
  double eta2;         // 0.01 h^2
  double h;
};

// sums over the pairs, g = (x_i - x_j) W'/r:
// [0..2] sum V_j g, [3..5] sum V_j P_j g, [6..8] sum m_j pa g, [9..11] sum m_j pa R_j g,
// [12..14] the viscous force over m_i.
void force_pair_sums(const double* rec, const std::int32_t* pj, const double* pw, const double* pa,
                     std::size_t first, std::size_t last, const double* rec_i, const ForceConstants& c,
                     double sums[15]);

// Tests: true keeps the portable path even where AVX2 is there (same bits expected).
void set_portable_pair_sums(bool on);

}  // namespace erosion::sph
