#include "sph/pair_sums.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace erosion::sph {

namespace {

// Eight lanes, whatever the registers: one 512-bit, two 256-bit or four
// 128-bit parts, lane by lane the same arithmetic.
typedef double V8 __attribute__((vector_size(64)));
typedef double V4 __attribute__((vector_size(32)));
typedef std::int64_t I4 __attribute__((vector_size(32)));
static_assert(kPairLanes == 8, "the lane code below is eight wide");

inline V8 load8(const double* a) {
  V8 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline void store8(double* a, V8 v) { std::memcpy(a, &v, sizeof v); }
inline V4 load4(const double* a) {
  V4 v;
  std::memcpy(&v, a, sizeof v);
  return v;
}
inline V8 splat(double a) { return V8{a, a, a, a, a, a, a, a}; }
// IEEE square roots are correctly rounded, lane by lane or in a vector, so
// every path has the same bits. The file is compiled without errno for the
// square root (-fno-math-errno): this loop becomes vector square roots (the
// arguments are squared distances); with errno it was eight scalar ones, each
// behind a test.
inline V8 sqrt8(V8 a) {
  V8 r;
  for (int l = 0; l < 8; ++l) r[l] = __builtin_sqrt(a[l]);
  return r;
}
inline V8 min8(V8 a, V8 b) { return b < a ? b : a; }  // as std::min(a, b)
// Lanes summed in one fixed order, the same on every path.
inline double sum8(V8 a) { return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7])); }

// The records of pairs k..k+7, read four fields at a time and transposed
// (per four records: 4 loads and 8 shuffles give 4 fields of 4 pairs; two
// such halves joined make 8 pairs): field c of pair l is f[c][l]. Shuffles
// move values exactly, so every path has the same bits.
template <std::size_t Stride>
struct Gather8 {
  V8 f[Stride];
  Gather8(const double* rec, const std::int32_t* pj) {
    const double* r[8];
    for (int l = 0; l < 8; ++l) r[l] = rec + Stride * static_cast<std::size_t>(pj[l]);
    for (std::size_t c = 0; c < Stride; c += 4) {
      V4 half[2][4];
      for (int h = 0; h < 2; ++h) {
        const double* const* q = r + 4 * h;
        const V4 a = load4(q[0] + c), b = load4(q[1] + c), d = load4(q[2] + c), e = load4(q[3] + c);
        const V4 t0 = __builtin_shuffle(a, b, I4{0, 4, 2, 6}), t1 = __builtin_shuffle(a, b, I4{1, 5, 3, 7});
        const V4 t2 = __builtin_shuffle(d, e, I4{0, 4, 2, 6}), t3 = __builtin_shuffle(d, e, I4{1, 5, 3, 7});
        half[h][0] = __builtin_shuffle(t0, t2, I4{0, 1, 4, 5});
        half[h][1] = __builtin_shuffle(t1, t3, I4{0, 1, 4, 5});
        half[h][2] = __builtin_shuffle(t0, t2, I4{2, 3, 6, 7});
        half[h][3] = __builtin_shuffle(t1, t3, I4{2, 3, 6, 7});
      }
      for (int m = 0; m < 4; ++m) f[c + m] = __builtin_shufflevector(half[0][m], half[1][m], 0, 1, 2, 3, 4, 5, 6, 7);
    }
  }
  V8 operator()(int c) const { return f[c]; }
};

inline std::size_t pad_pairs(std::int32_t* pj, double* pw, std::size_t first, std::size_t out, std::int32_t i,
                             double support2) {
  while ((out - first) % kPairLanes) {
    pj[out] = i;
    pw[out++] = support2;
  }
  return out;
}

std::size_t select_scalar(const double* rec, const std::int32_t* nb, std::size_t first_candidate,
                            std::size_t last_candidate, std::int32_t i, double support2, std::int32_t* pj, double* pw,
                            std::size_t first) {
  using namespace grad_rec;
  const double* ri = rec + kGradStride * static_cast<std::size_t>(i);
  const double xi = ri[x], yi = ri[y], zi = ri[z];
  std::size_t out = first;
  for (std::size_t k = first_candidate; k < last_candidate; ++k) {
    const std::int32_t j = nb[k];
    const double* rj = rec + kGradStride * static_cast<std::size_t>(j);
    const double dx = rj[x] - xi, dy = rj[y] - yi, dz = rj[z] - zi;
    const double r2 = dx * dx + dy * dy + dz * dz;
    pj[out] = j;
    pw[out] = r2;
    out += (r2 < support2) & (rj[intact] != 0.0);
  }
  return pad_pairs(pj, pw, first, out, i, support2);
}

inline void gradient_impl(const double* rec, const std::int32_t* pj, double* pw, double* pa, std::size_t first,
                          std::size_t last, const double* ri, const GradientConstants& c, GradientSums& sums) {
  using namespace grad_rec;
  const V8 xi = splat(ri[x]), yi = splat(ri[y]), zi = splat(ri[z]);
  const V8 vxi = splat(ri[vx]), vyi = splat(ri[vy]), vzi = splat(ri[vz]);
  const V8 zero = splat(0.0);
  V8 Mxx = zero, Mxy = zero, Mxz = zero, Myy = zero, Myz = zero, Mzz = zero;
  V8 L0 = zero, L1 = zero, L2 = zero, L3 = zero, L4 = zero, L5 = zero, L6 = zero, L7 = zero, L8 = zero;
  for (std::size_t k = first; k < last; k += kPairLanes) {
    const Gather8<kGradStride> g(rec, pj + k);
    const V8 r = sqrt8(load8(pw + k));
    const V8 q = r * c.inv_h, t = 1.0 - 0.5 * q, t3 = t * t * t;
    const V8 wr = c.wr_scale * t3;
    store8(pw + k, wr);
    if (c.artificial_stress) {
      const V8 f = c.as_scale * t3 * t * (2.0 * q + 1.0), f2 = f * f;
      store8(pa + k, f2 * f2);
    } else {
      store8(pa + k, zero);
    }
    const V8 dx = g(x) - xi, dy = g(y) - yi, dz = g(z) - zi;
    // V_j grad_i W_ij = V_j (x_i - x_j) W'/r = (dx, dy, dz) f with f = -V_j W'/r > 0
    const V8 f = -wr * g(volume);
    const V8 g0 = dx * f, g1 = dy * f, g2 = dz * f;
    Mxx += dx * g0; Mxy += dx * g1; Mxz += dx * g2;
    Myy += dy * g1; Myz += dy * g2; Mzz += dz * g2;
    const V8 ux = g(vx) - vxi, uy = g(vy) - vyi, uz = g(vz) - vzi;
    L0 += ux * g0; L1 += ux * g1; L2 += ux * g2;
    L3 += uy * g0; L4 += uy * g1; L5 += uy * g2;
    L6 += uz * g0; L7 += uz * g1; L8 += uz * g2;
  }
  const V8 M[6] = {Mxx, Mxy, Mxz, Myy, Myz, Mzz}, L[9] = {L0, L1, L2, L3, L4, L5, L6, L7, L8};
  for (int k = 0; k < 6; ++k) sums.M[k] = sum8(M[k]);
  for (int k = 0; k < 9; ++k) sums.L[k] = sum8(L[k]);
}

inline void force_impl(const double* rec, const std::int32_t* pj, const double* pw, const double* pa,
                       std::size_t first, std::size_t last, const double* ri, const ForceConstants& c,
                       ForceSums& sums) {
  using namespace force_rec;
  const V8 xi = splat(ri[x]), yi = splat(ri[y]), zi = splat(ri[z]);
  const V8 vxi = splat(ri[vx]), vyi = splat(ri[vy]), vzi = splat(ri[vz]);
  const V8 ci = splat(ri[sound_speed]), rhoi = splat(ri[density]);
  const V8 zero = splat(0.0);
  V8 sg0 = zero, sg1 = zero, sg2 = zero, fs0 = zero, fs1 = zero, fs2 = zero;
  V8 ag0 = zero, ag1 = zero, ag2 = zero, fa0 = zero, fa1 = zero, fa2 = zero;
  V8 fv0 = zero, fv1 = zero, fv2 = zero;
  for (std::size_t k = first; k < last; k += kPairLanes) {
    const Gather8<kForceStride> g(rec, pj + k);
    const V8 dx = xi - g(x), dy = yi - g(y), dz = zi - g(z);  // x_ij
    const V8 wr = load8(pw + k);
    const V8 g0 = dx * wr, g1 = dy * wr, g2 = dz * wr;  // grad_i W_ij
    const V8 Vj = g(volume);
    sg0 += Vj * g0; sg1 += Vj * g1; sg2 += Vj * g2;
    fs0 += Vj * (g(P + 0) * g0 + g(P + 1) * g1 + g(P + 2) * g2);
    fs1 += Vj * (g(P + 3) * g0 + g(P + 4) * g1 + g(P + 5) * g2);
    fs2 += Vj * (g(P + 6) * g0 + g(P + 7) * g1 + g(P + 8) * g2);
    // Monaghan (1992) viscosity, only for approaching pairs (mu < 0):
    // -m_j (beta mu^2 - alpha cbar mu) / rhobar with mu = h vmin / D, one division.
    const V8 vdx = (vxi - g(vx)) * dx + (vyi - g(vy)) * dy + (vzi - g(vz)) * dz;
    const V8 hv = c.h * min8(vdx, zero), D = dx * dx + dy * dy + dz * dz + c.eta2;
    const V8 mj = g(mass);
    const V8 sv = -mj * hv * (c.beta * hv - c.alpha * 0.5 * (ci + g(sound_speed)) * D) /
                  (D * D * 0.5 * (rhoi + g(density)));
    fv0 += sv * g0; fv1 += sv * g1; fv2 += sv * g2;
    // Gray et al. (2001) artificial stress (pa = 0 when it is off); R = xx yy zz xy yz zx.
    const V8 fn = load8(pa + k) * mj;
    ag0 += fn * g0; ag1 += fn * g1; ag2 += fn * g2;
    const V8 Rxx = g(R + 0), Ryy = g(R + 1), Rzz = g(R + 2), Rxy = g(R + 3), Ryz = g(R + 4), Rzx = g(R + 5);
    fa0 += fn * (Rxx * g0 + Rxy * g1 + Rzx * g2);
    fa1 += fn * (Rxy * g0 + Ryy * g1 + Ryz * g2);
    fa2 += fn * (Rzx * g0 + Ryz * g1 + Rzz * g2);
  }
  const V8 sg[3] = {sg0, sg1, sg2}, fs[3] = {fs0, fs1, fs2}, ag[3] = {ag0, ag1, ag2}, fa[3] = {fa0, fa1, fa2},
           fv[3] = {fv0, fv1, fv2};
  for (int d = 0; d < 3; ++d) {
    sums.volume_gradient[d] = sum8(sg[d]);
    sums.stress[d] = sum8(fs[d]);
    sums.as_gradient[d] = sum8(ag[d]);
    sums.as_stress[d] = sum8(fa[d]);
    sums.viscous[d] = sum8(fv[d]);
  }
}

// The same two passes compiled for each instruction set.
#define EROSION_PAIR_PASSES(suffix, target_attr)                                                                  \
  target_attr void gradient_##suffix(const double* rec, const std::int32_t* pj, double* pw, double* pa,          \
                                     std::size_t first, std::size_t last, const double* ri,                      \
                                     const GradientConstants& c, GradientSums& sums) {                           \
    gradient_impl(rec, pj, pw, pa, first, last, ri, c, sums);                                                    \
  }                                                                                                               \
  target_attr void force_##suffix(const double* rec, const std::int32_t* pj, const double* pw, const double* pa, \
                                  std::size_t first, std::size_t last, const double* ri, const ForceConstants& c, \
                                  ForceSums& sums) {                                                              \
    force_impl(rec, pj, pw, pa, first, last, ri, c, sums);                                                       \
  }
EROSION_PAIR_PASSES(portable, __attribute__((flatten)))
EROSION_PAIR_PASSES(avx2, __attribute__((target("avx2"), flatten)))
EROSION_PAIR_PASSES(avx512, __attribute__((target("avx512f,avx512vl"), flatten)))
#undef EROSION_PAIR_PASSES

PairPath widest() {
  static const PairPath w = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") ? PairPath::kAvx512
                            : __builtin_cpu_supports("avx2")                                           ? PairPath::kAvx2
                                                                                                       : PairPath::kPortable;
  return w;
}

PairPath chosen = PairPath::kWidest;

PairPath path() { return chosen == PairPath::kWidest ? widest() : chosen; }

}  // namespace

PairPath set_pair_path(PairPath p) {
  // A path the processor lacks falls back to the widest it has.
  chosen = (p == PairPath::kWidest || static_cast<int>(p) > static_cast<int>(widest())) ? PairPath::kWidest : p;
  return path();
}

const char* pair_path_name(PairPath p) {
  switch (p) {
    case PairPath::kPortable: return "portable";
    case PairPath::kAvx2: return "AVX2";
    case PairPath::kAvx512: return "AVX-512";
    default: return pair_path_name(path());
  }
}

std::size_t select_pairs(const double* rec, const std::int32_t* nb, std::size_t first_candidate,
                         std::size_t last_candidate, std::int32_t i, double support2, std::int32_t* pj, double* pw,
                         std::size_t first) {
  return select_scalar(rec, nb, first_candidate, last_candidate, i, support2, pj, pw, first);
}

void gradient_pair_sums(const double* rec, const std::int32_t* pj, double* pw, double* pa, std::size_t first,
                        std::size_t last, const double* rec_i, const GradientConstants& c, GradientSums& sums) {
  switch (path()) {
    case PairPath::kAvx512: gradient_avx512(rec, pj, pw, pa, first, last, rec_i, c, sums); break;
    case PairPath::kAvx2: gradient_avx2(rec, pj, pw, pa, first, last, rec_i, c, sums); break;
    default: gradient_portable(rec, pj, pw, pa, first, last, rec_i, c, sums);
  }
}

void force_pair_sums(const double* rec, const std::int32_t* pj, const double* pw, const double* pa,
                     std::size_t first, std::size_t last, const double* rec_i, const ForceConstants& c,
                     ForceSums& sums) {
  switch (path()) {
    case PairPath::kAvx512: force_avx512(rec, pj, pw, pa, first, last, rec_i, c, sums); break;
    case PairPath::kAvx2: force_avx2(rec, pj, pw, pa, first, last, rec_i, c, sums); break;
    default: force_portable(rec, pj, pw, pa, first, last, rec_i, c, sums);
  }
}

}  // namespace erosion::sph
