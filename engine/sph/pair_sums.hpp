#pragma once
// The two neighbour sums of an SPH step for one particle i, eight pairs at a
// time in GCC vector lanes: AVX-512 where the processor has it, else the same
// eight-lane arithmetic as two AVX2 or four SSE2 parts. The same roundings
// (no FMA: the file is compiled without contraction) and one fixed order of
// the lane sums give the same bits on every x86-64. Pair ranges are padded to
// a multiple of eight with j = i, whose separation is zero, so the padding
// adds exact zeros.
#include <cstddef>
#include <cstdint>

namespace erosion::sph {

constexpr std::size_t kPairLanes = 8;

// The per-particle records the neighbours read in the two passes (packed by
// SphBody, one record per particle and ghost), as named offsets.
namespace grad_rec {
enum : std::size_t { x, y, z, volume, vx, vy, vz, intact, stride };
}
// P = sigma C (9, row-major), R the artificial stress (xx yy zz xy yz zx),
// then 3 unused doubles: whole groups of four.
namespace force_rec {
enum : std::size_t { x, y, z, volume, vx, vy, vz, mass, sound_speed, density, P, R = P + 9, stride = R + 6 + 3 };
}
constexpr std::size_t kGradStride = grad_rec::stride;
constexpr std::size_t kForceStride = force_rec::stride;
static_assert(kGradStride % 4 == 0 && kForceStride % 4 == 0, "records in whole groups of four");

// The candidates nb[first_candidate, last_candidate) of particle i (record
// rec_i) that are intact and closer than sqrt(support2), compacted into
// pj[first..] with their r^2 in pw, in the candidates' order, then padded to
// whole lanes with j = i and r^2 = support2. Returns the end of the padded range.
// Scalar on every path: AVX-512 gathers and compress-stores of the candidates
// measured slower here than this loop.
std::size_t select_pairs(const double* rec, const std::int32_t* nb, std::size_t first_candidate,
                         std::size_t last_candidate, std::int32_t i, double support2, std::int32_t* pj, double* pw,
                         std::size_t first);

struct GradientConstants {
  double inv_h;     // 1/h
  double wr_scale;  // W'(r)/r = wr_scale t^3, t = 1 - q/2
  double as_scale;  // W(r)/W(spacing) = as_scale t^4 (2q + 1)
  bool artificial_stress;
};

// The sums of the gradient pass, d = x_j - x_i:
struct GradientSums {
  double M[6];  // sum V_j (-W'/r) d d^T: xx xy xz yy yz zz
  double L[9];  // sum V_j (v_j - v_i) (x) (-W'/r) d, row-major (the uncorrected velocity gradient)
};

// On entry pw[k] holds r^2 of pair k in [first, last); on return W'(r)/r,
// and pa[k] the artificial-stress factor (W/W(spacing))^4 (0 when off).
void gradient_pair_sums(const double* rec, const std::int32_t* pj, double* pw, double* pa, std::size_t first,
                        std::size_t last, const double* rec_i, const GradientConstants& c, GradientSums& sums);

struct ForceConstants {
  double alpha, beta;  // Monaghan viscosity
  double eta2;         // 0.01 h^2
  double h;
};

// The sums of the force pass, g = (x_i - x_j) W'/r:
struct ForceSums {
  double volume_gradient[3];  // sum V_j g
  double stress[3];           // sum V_j P_j g
  double as_gradient[3];      // sum m_j pa g
  double as_stress[3];        // sum m_j pa R_j g
  double viscous[3];          // the Monaghan viscous force over m_i
};

void force_pair_sums(const double* rec, const std::int32_t* pj, const double* pw, const double* pa,
                     std::size_t first, std::size_t last, const double* rec_i, const ForceConstants& c,
                     ForceSums& sums);

// Tests: the widest path the processor has (kWidest), or a narrower one
// (same bits expected). Returns the path that will run.
enum class PairPath { kPortable, kAvx2, kAvx512, kWidest };
PairPath set_pair_path(PairPath path);
const char* pair_path_name(PairPath path);

}  // namespace erosion::sph
