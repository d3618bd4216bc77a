#include "sph/sph_body.hpp"

#include <algorithm>
#include <stdexcept>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/permute.hpp"
#include "sph/artificial_stress.hpp"
#include "sph/pair_sums.hpp"
#include "sph/wendland_kernel.hpp"

namespace erosion::sph {

namespace {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline double kinetic_energy_of(const Particles& p, std::size_t i) {
  return 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
}

// Inverse of a 3x3 row-major matrix; false if (nearly) singular.
bool invert3(const double* m, double* out) {
  const double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8], c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  if (!(std::fabs(det) > 1e-3)) return false;  // M ~ I in the bulk; tiny det: too few neighbours
  const double inv = 1.0 / det;
  out[0] = c00 * inv;
  out[1] = (m[2] * m[7] - m[1] * m[8]) * inv;
  out[2] = (m[1] * m[5] - m[2] * m[4]) * inv;
  out[3] = c01 * inv;
  out[4] = (m[0] * m[8] - m[2] * m[6]) * inv;
  out[5] = (m[2] * m[3] - m[0] * m[5]) * inv;
  out[6] = c02 * inv;
  out[7] = (m[1] * m[6] - m[0] * m[7]) * inv;
  out[8] = (m[0] * m[4] - m[1] * m[3]) * inv;
  return true;
}

// Mirror of a tensor across y = 0: components with one y index change sign.
inline void mirror9(const double* a, double* b) {
  b[0] = a[0]; b[1] = -a[1]; b[2] = a[2];
  b[3] = -a[3]; b[4] = a[4]; b[5] = -a[5];
  b[6] = a[6]; b[7] = -a[7]; b[8] = a[8];
}

}  // namespace


SphBody::SphBody(const MaterialModel& model, const SphOptions& options)
    : model_(model), opt_(options), damage_(options.damage_radius) {
  h_ = opt_.smoothing_ratio * opt_.spacing;
  skin_ = opt_.skin_ratio * h_;
  kernel_at_spacing_ = WendlandC2(h_).value(opt_.spacing);
}

bool SphBody::initialize() {
  const std::size_t n = p_.n_real;
  p_.mat.resize(n, model_);
  for (std::size_t i = 0; i < n; ++i) {
    p_.sound_speed[i] = model_.wave_speed(p_.mat.density[i]);
    p_.mat.length[i] = std::cbrt(p_.mass[i] / model_.rho0);  // the crack band's L: V^(1/3), the spacing
  }
  xb_.assign(n, 0.0);
  yb_.assign(n, 0.0);
  zb_.assign(n, 0.0);
  fav_.assign(3 * n, 0.0);
  fas_.assign(3 * n, 0.0);
  fcon_.assign(3 * n, 0.0);
  // The neighbour grid spans the target with a margin (its lips, a crater's
  // flow), not the debris that flies off it.
  if (n > 0) {
    double lo[3] = {p_.x[0], p_.y[0], p_.z[0]}, hi[3] = {p_.x[0], p_.y[0], p_.z[0]};
    for (std::size_t i = 1; i < n; ++i) {
      const double q[3] = {p_.x[i], p_.y[i], p_.z[i]};
      for (int d = 0; d < 3; ++d) {
        lo[d] = std::min(lo[d], q[d]);
        hi[d] = std::max(hi[d], q[d]);
      }
    }
    if (opt_.symmetry_y) lo[1] = std::min(lo[1], -hi[1]);  // the mirror ghosts
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double margin = std::max(0.25 * extent, 20.0 * h_);
    for (int d = 0; d < 3; ++d) {
      lo[d] -= margin;
      hi[d] += margin;
    }
    list_.limit_grid(lo, hi);
  }
  rebuild_neighbours();  // also sizes C_ for real particles and ghosts
  refresh_moving();
  return reordered_;
}

void SphBody::refresh_moving() {
  moving_.clear();
  moving_.reserve(p_.n_real);
  for (std::size_t i = 0; i < p_.n_real; ++i)
    if (!(p_.fixed[i] & kHeld)) moving_.push_back(static_cast<std::int32_t>(i));
}

double SphBody::set_held(const std::vector<std::uint8_t>& held) {
  // A held particle would still take averaged damage from its moving neighbours.
  if (damage_.on()) throw std::invalid_argument("SphBody: an active region needs local damage (damage_radius 0)");
  double ke = 0;
  for (std::size_t i = 0; i < p_.n_real; ++i) {
    if (held.at(i) && !p_.mat.failed[i]) {  // debris is never held: it flies on
      if (!(p_.fixed[i] & kTied)) ke += kinetic_energy_of(p_, i);
      p_.fixed[i] |= kHeld;
      p_.vx[i] = p_.vy[i] = p_.vz[i] = 0.0;
    } else {
      p_.fixed[i] &= static_cast<std::uint8_t>(~kHeld);
    }
  }
  refresh_moving();
  return ke;
}

void SphBody::store_stress() {
  for (std::size_t i = 0; i < p_.n_real; ++i) {
    double sig[9];
    cauchy_stress(i, sig);
    store_stress_times_correction(i, sig);
  }
}


bool SphBody::resort_by_cell(double cell) {
  const std::size_t n = p_.n_real;
  if (!list_.cell_order(p_.x.data(), p_.y.data(), p_.z.data(), n, cell, order_)) return false;
  p_.permute(order_.data(), scratch_, scratch8_, scratch32_);
  // The forces of the last step (the next kick books their work).
  for (auto* v : {&fav_, &fas_, &fcon_}) permute_records(*v, order_.data(), n, 3, scratch_);
  new_index_.resize(n);
  for (std::size_t k = 0; k < n; ++k) new_index_[order_[k]] = static_cast<std::int32_t>(k);
  return true;
}

void SphBody::rebuild_neighbours() {
  reordered_ = false;
  build_list();
  // Neighbours in space next to each other in memory, so that the pair
  // passes gather from few cache lines. Reordering costs a permutation and
  // changes the summation order, so it is done only when the order has gone
  // bad: the mean index distance of the pairs beyond twice that of a
  // lattice-ordered block (N^(2/3)), or beyond 1.5 x its value after the
  // last reorder (particles have moved).
  if (!opt_.resort_by_cell) return;
  const double spread = mean_pair_index_distance();
  const double lattice = std::pow(static_cast<double>(p_.n_real), 2.0 / 3.0);
  if (spread > 2.0 * lattice || (sorted_spread_ > 0 && spread > 1.5 * sorted_spread_)) {
    if (resort_by_cell(opt_.spacing)) {
      ++reorders_;
      reordered_ = true;
      build_list();
      refresh_moving();
    }
    sorted_spread_ = mean_pair_index_distance();
  }
}

bool SphBody::update_neighbours() {
  const std::size_t n = p_.n_real;
  double moved = 0;
#pragma omp parallel for schedule(static) reduction(max : moved)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.mat.failed[i]) continue;  // no pairs: an eroded particle's flight needs no new list
    const double dx = p_.x[i] - xb_[i], dy = p_.y[i] - yb_[i], dz = p_.z[i] - zb_[i];
    moved = std::max(moved, dx * dx + dy * dy + dz * dz);
  }
  if (std::sqrt(moved) > 0.5 * skin_) {
    rebuild_neighbours();
    return reordered_;
  }
  refresh_ghosts();
  return false;
}


double SphBody::mean_pair_index_distance() const {
  const std::size_t n = p_.n_real;
  const std::int32_t* nb = list_.index();
  double sum = 0;
  std::size_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum, pairs)
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = list_.begin(i); k < list_.end(i); ++k)
      if (static_cast<std::size_t>(nb[k]) < n) {  // ghosts sit after the real particles
        sum += std::fabs(static_cast<double>(nb[k]) - static_cast<double>(i));
        ++pairs;
      }
  return pairs ? sum / static_cast<double>(pairs) : 0.0;
}

void SphBody::build_list() {
  const std::size_t n = p_.n_real;
  const double cutoff = 2.0 * h_ + skin_;
  // Mirror ghosts of every particle within reach of the plane y = 0: the
  // kernel's cutoff, or the non-local damage radius if that is longer.
  const double ghost_reach = std::max(cutoff, damage_.radius() + skin_);
  std::size_t ghosts = 0;
  if (opt_.symmetry_y)
    for (std::size_t i = 0; i < n; ++i)
      if (p_.y[i] < ghost_reach) ++ghosts;
  p_.resize(n + ghosts);
  p_.mat.resize(n + ghosts, model_);
  std::size_t g = n;
  if (opt_.symmetry_y)
    for (std::size_t i = 0; i < n; ++i)
      if (p_.y[i] < ghost_reach) p_.ghost_source[g++] = static_cast<std::int32_t>(i);
  if (C_.size() < 9 * p_.size()) C_.resize(9 * p_.size(), 0.0);
  refresh_ghosts();
  list_.build(p_.x.data(), p_.y.data(), p_.z.data(), p_.size(), n, cutoff);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    xb_[i] = p_.x[i];
    yb_[i] = p_.y[i];
    zb_[i] = p_.z[i];
  }
  if (damage_.on()) damage_.rebuild(p_, list_, skin_);
  ++builds_;
}

void SphBody::refresh_ghosts() {
  const std::size_t first = p_.n_real, last = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t g = first; g < last; ++g) {
    const std::size_t s = p_.ghost_source[g];
    p_.x[g] = p_.x[s];
    p_.y[g] = -p_.y[s];
    p_.z[g] = p_.z[s];
    p_.vx[g] = p_.vx[s];
    p_.vy[g] = -p_.vy[s];
    p_.vz[g] = p_.vz[s];
    p_.mass[g] = p_.mass[s];
    p_.mat.density[g] = p_.mat.density[s];
    p_.mat.failed[g] = p_.mat.failed[s];
    p_.sound_speed[g] = p_.sound_speed[s];
    mirror9(&p_.P[9 * s], &p_.P[9 * g]);
    const double* r = &p_.R[6 * s];  // xx yy zz xy yz zx
    double* q = &p_.R[6 * g];
    q[0] = r[0]; q[1] = r[1]; q[2] = r[2]; q[3] = -r[3]; q[4] = -r[4]; q[5] = r[5];
  }
}

void SphBody::pack_kinematics(std::size_t j, double* r) const {
  // The first seven fields are the same in both records.
  static_assert(std::size_t{grad_rec::vz} == std::size_t{force_rec::vz}, "shared fields");
  using namespace grad_rec;
  r[x] = p_.x[j]; r[y] = p_.y[j]; r[z] = p_.z[j];
  r[volume] = p_.mass[j] / p_.mat.density[j];
  r[vx] = p_.vx[j]; r[vy] = p_.vy[j]; r[vz] = p_.vz[j];
}

void SphBody::compute_velocity_gradient() {
  const WendlandC2 W(h_);
  const double support2 = 4.0 * h_ * h_;
  const std::int32_t* nb = list_.index();
  const std::size_t n = p_.n_real;
  const std::size_t pair_slots = list_.pairs() + (kPairLanes - 1) * n;  // room to pad each particle's pairs
  if (pair_j_.size() < pair_slots) {  // grows only when the list does
    pair_j_.resize(pair_slots);
    pair_w_.resize(pair_slots);
    pair_as_.resize(pair_slots);
  }
  pair_end_.resize(n);
  const std::size_t n_all = p_.size();
  if (grad_rec_.size() < kGradStride * n_all) grad_rec_.resize(kGradStride * n_all);
  const bool as_on = opt_.artificial_stress > 0.0;
  const double inv_wdp = 1.0 / kernel_at_spacing_;
  const double wr_scale = -5.0 * W.norm * W.inv_h * W.inv_h, as_scale = W.norm * inv_wdp;
  // What a particle's neighbours read, packed in one cache line per particle
  // (the loop below gathers ~90 of them per particle).
  double* rec = grad_rec_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n_all; ++j) {
    double* r = &rec[kGradStride * j];
    pack_kinematics(j, r);
    r[grad_rec::intact] = p_.mat.failed[j] ? 0.0 : 1.0;
  }
  std::int32_t* pj = pair_j_.data();
  double* pw = pair_w_.data();
  double* pa = pair_as_.data();
  const std::uint8_t* failed = p_.mat.failed.data();
  const GradientConstants kc{W.inv_h, wr_scale, as_scale, as_on};
  const std::int32_t* moving = moving_.data();  // held particles keep their pairs, L and C
  const std::size_t n_moving = moving_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t m = 0; m < n_moving; ++m) {
    const std::size_t i = static_cast<std::size_t>(moving[m]);
    const std::size_t first = pair_begin(i);
    if (failed[i]) {  // eroded: no pairs, no deformation (it flies on ballistically)
      pair_end_[i] = first;
      std::fill(&p_.L[9 * i], &p_.L[9 * i] + 9, 0.0);
      double* C = &C_[9 * i];
      std::fill(C, C + 9, 0.0);
      C[0] = C[4] = C[8] = 1.0;
      continue;
    }
    const double* ri = &rec[kGradStride * i];
    // Keep the intact candidates inside the support (compacted, padded to
    // whole lanes with i itself), then sum over them eight at a time.
    const std::size_t out = select_pairs(rec, nb, list_.begin(i), list_.end(i), static_cast<std::int32_t>(i),
                                         support2, pj, pw, first);
    GradientSums sums;
    gradient_pair_sums(rec, pj, pw, pa, first, out, ri, kc, sums);
    const double* Ms = sums.M;  // xx xy xz yy yz zz
    const double M[9] = {Ms[0], Ms[1], Ms[2], Ms[1], Ms[3], Ms[4], Ms[2], Ms[4], Ms[5]};
    const double* Lr = sums.L;
    pair_end_[i] = out;
    double Mi[9];
    const bool resolved = invert3(M, Mi);
    if (!resolved) {
      std::fill(Mi, Mi + 9, 0.0);
      Mi[0] = Mi[4] = Mi[8] = 1.0;
    }
    double* L = &p_.L[9 * i];
    // Too few neighbours to span 3-D (a stray fragment): no measurable
    // deformation. The uncorrected sum over one or two neighbours drove the
    // density of such a particle to zero and its volume to infinity.
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        L[3 * a + b] = resolved ? Lr[3 * a] * Mi[b] + Lr[3 * a + 1] * Mi[3 + b] + Lr[3 * a + 2] * Mi[6 + b] : 0.0;  // L = Lr M^-1
    double* C = &C_[9 * i];  // C = M^-T
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) C[3 * a + b] = Mi[3 * b + a];
  }
}

void SphBody::cauchy_stress(std::size_t i, double* s) const {
  const MaterialPoints& m = p_.mat;
  const double pr = m.pressure[i];
  s[0] = m.sxx[i] - pr; s[1] = m.sxy[i]; s[2] = m.szx[i];
  s[3] = m.sxy[i]; s[4] = m.syy[i] - pr; s[5] = m.syz[i];
  s[6] = m.szx[i]; s[7] = m.syz[i]; s[8] = m.szz[i] - pr;
}

void SphBody::store_stress_times_correction(std::size_t i, const double* s) {
  const double* C = &C_[9 * i];
  double* P = &p_.P[9 * i];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) P[3 * a + b] = s[3 * a] * C[b] + s[3 * a + 1] * C[3 + b] + s[3 * a + 2] * C[6 + b];
}

void SphBody::update_material(double dt) {
  const std::size_t n = p_.n_real;
  const bool as_on = opt_.artificial_stress > 0.0;
  double* local_damage = damage_.on() ? damage_.local_increments(n) : nullptr;
  const std::int32_t* moving = moving_.data();  // a held particle keeps its state
  const std::size_t n_moving = moving_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t m = 0; m < n_moving; ++m) {
    const std::size_t i = static_cast<std::size_t>(moving[m]);
    if (p_.mat.failed[i]) {  // eroded: its state is frozen
      if (local_damage) local_damage[i] = 0.0;
      continue;
    }
    double* L = &p_.L[9 * i];  // prescribed-velocity particles deform with their motion too
    const double trL = L[0] + L[4] + L[8];
    const double rho_new = p_.mat.density[i] * std::exp(-trL * dt);
    update_material_point(model_, p_.mat, i, L, dt, rho_new, local_damage ? &local_damage[i] : nullptr);
    double s[9];
    cauchy_stress(i, s);
    store_stress_times_correction(i, s);
    p_.sound_speed[i] = model_.wave_speed(p_.mat.density[i]);
    double* R = &p_.R[6 * i];  // xx yy zz xy yz zx
    std::fill(R, R + 6, 0.0);
    // Gershgorin: if every row's diagonal plus its off-diagonal magnitudes is
    // <= 0, no principal stress is tensile and R = 0 without the eigen-decomposition.
    const bool maybe_tensile = s[0] + std::fabs(s[1]) + std::fabs(s[2]) > 0 ||
                               s[4] + std::fabs(s[1]) + std::fabs(s[5]) > 0 ||
                               s[8] + std::fabs(s[2]) + std::fabs(s[5]) > 0;
    if (as_on && maybe_tensile)
      artificial_stress(s, opt_.artificial_stress / (p_.mat.density[i] * p_.mat.density[i]), R);
  }
  // The averaged increments; a point failing here still exerts this step's
  // stress (sigma C above), and drops out from the next step on.
  if (local_damage) damage_.apply(p_);
}

void SphBody::compute_forces() {
  const double alpha = opt_.av_alpha, beta = opt_.av_beta, eta2 = 0.01 * h_ * h_, h = h_;
  const std::size_t n_all = p_.size();
  if (force_rec_.size() < kForceStride * n_all) force_rec_.resize(kForceStride * n_all);
  // What a particle's neighbours read, packed per particle: volume at the
  // updated density (the same for both members of a pair), sigma C, R.
  double* rec = force_rec_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n_all; ++j) {
    double* r = &rec[kForceStride * j];
    pack_kinematics(j, r);
    using namespace force_rec;
    r[mass] = p_.mass[j]; r[sound_speed] = p_.sound_speed[j]; r[density] = p_.mat.density[j];
    for (int c = 0; c < 9; ++c) r[P + c] = p_.P[9 * j + c];
    for (int c = 0; c < 6; ++c) r[R + c] = p_.R[6 * j + c];
    for (std::size_t c = R + 6; c < stride; ++c) r[c] = 0.0;
  }
  const std::int32_t* pj = pair_j_.data();
  const double* pw = pair_w_.data();
  const double* pa = pair_as_.data();
  const ForceConstants fc{alpha, beta, eta2, h};
  const std::int32_t* moving = moving_.data();  // a held particle is not moved: no force needed
  const std::size_t n_moving = moving_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t m = 0; m < n_moving; ++m) {
    const std::size_t i = static_cast<std::size_t>(moving[m]);
    const double* ri = &rec[kForceStride * i];
    const double Vi = ri[force_rec::volume], mi = ri[force_rec::mass];
    // sum_j V_i V_j (P_i + P_j) g_ij = V_i (P_i sum_j V_j g_ij + sum_j V_j P_j g_ij), and so for
    // the artificial stress: particle i's own tensors leave the neighbour loop.
    ForceSums sums;
    force_pair_sums(rec, pj, pw, pa, pair_begin(i), pair_end_[i], ri, fc, sums);
    const double sg0 = sums.volume_gradient[0], sg1 = sums.volume_gradient[1], sg2 = sums.volume_gradient[2];
    const double fs0 = sums.stress[0], fs1 = sums.stress[1], fs2 = sums.stress[2];
    const double ag0 = sums.as_gradient[0], ag1 = sums.as_gradient[1], ag2 = sums.as_gradient[2];
    const double fa0 = sums.as_stress[0], fa1 = sums.as_stress[1], fa2 = sums.as_stress[2];
    const double fv0 = sums.viscous[0], fv1 = sums.viscous[1], fv2 = sums.viscous[2];
    const double* Pi = ri + force_rec::P;  // sigma_i C_i
    const double* Ri = ri + force_rec::R;  // xx yy zz xy yz zx
    const double fs[3] = {Vi * (Pi[0] * sg0 + Pi[1] * sg1 + Pi[2] * sg2 + fs0),
                          Vi * (Pi[3] * sg0 + Pi[4] * sg1 + Pi[5] * sg2 + fs1),
                          Vi * (Pi[6] * sg0 + Pi[7] * sg1 + Pi[8] * sg2 + fs2)};
    const double fv[3] = {mi * fv0, mi * fv1, mi * fv2};
    const double fa[3] = {mi * (Ri[0] * ag0 + Ri[3] * ag1 + Ri[5] * ag2 + fa0),
                          mi * (Ri[3] * ag0 + Ri[1] * ag1 + Ri[4] * ag2 + fa1),
                          mi * (Ri[5] * ag0 + Ri[4] * ag1 + Ri[2] * ag2 + fa2)};
    const double inv_m = 1.0 / mi;
    p_.ax[i] = (fs[0] + fv[0] + fa[0]) * inv_m;
    p_.ay[i] = (fs[1] + fv[1] + fa[1]) * inv_m;
    p_.az[i] = (fs[2] + fv[2] + fa[2]) * inv_m;
    fav_[3 * i] = fv[0]; fav_[3 * i + 1] = fv[1]; fav_[3 * i + 2] = fv[2];
    fas_[3 * i] = fa[0]; fas_[3 * i + 1] = fa[1]; fas_[3 * i + 2] = fa[2];
  }
}

ParticleWork SphBody::kick(double k) {
  const std::size_t n = p_.n_real;
  double w_av = 0, w_as = 0, w_con = 0;
  std::size_t held_hits = 0;
#pragma omp parallel for schedule(static) reduction(+ : w_av, w_as, w_con, held_hits)
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t f = p_.fixed[i];  // prescribed components keep their value
    if (f & kHeld) {  // at rest; a contact force here would do work nobody books
      held_hits += (fcon_[3 * i] != 0.0) | (fcon_[3 * i + 1] != 0.0) | (fcon_[3 * i + 2] != 0.0);
      continue;
    }
    const double ox = p_.vx[i], oy = p_.vy[i], oz = p_.vz[i];
    if (!(f & kFixX)) p_.vx[i] += k * p_.ax[i];
    if (!(f & kFixY)) p_.vy[i] += k * p_.ay[i];
    if (!(f & kFixZ)) p_.vz[i] += k * p_.az[i];
    const double mv[3] = {0.5 * (ox + p_.vx[i]), 0.5 * (oy + p_.vy[i]), 0.5 * (oz + p_.vz[i])};
    if (f & kTied) continue;  // the body that drives it accounts for its work
    w_av += k * dot3(&fav_[3 * i], mv);
    w_as += k * dot3(&fas_[3 * i], mv);
    w_con += k * dot3(&fcon_[3 * i], mv);
  }
  held_contacts_ += held_hits;
  return {w_av, w_as, w_con};
}

void SphBody::drift(double dt) {
  const std::size_t n = p_.n_real;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    p_.x[i] += dt * p_.vx[i];
    p_.y[i] += dt * p_.vy[i];
    p_.z[i] += dt * p_.vz[i];
  }
}

double SphBody::scale_velocities(const std::uint8_t* damped, double f) {
  const std::size_t n = p_.n_real;
  double ke = 0;
#pragma omp parallel for schedule(static) reduction(+ : ke)
  for (std::size_t i = 0; i < n; ++i) {
    if (!damped[i]) continue;
    // Tied particles are scaled too (their velocity is the scaled nodes'),
    // but their kinetic energy is the body's.
    if (!(p_.fixed[i] & kTied))
      ke += kinetic_energy_of(p_, i);
    p_.vx[i] *= f;
    p_.vy[i] *= f;
    p_.vz[i] *= f;
  }
  return ke;
}

double SphBody::stable_dt() {
  const std::size_t n = p_.n_real;
  double best = 1e300, fastest = 0;
#pragma omp parallel for schedule(static) reduction(min : best) reduction(max : fastest)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.mat.failed[i]) continue;  // eroded particles fly free: no stability limit
    const double v = std::sqrt(p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]);
    best = std::min(best, h_ / (p_.sound_speed[i] + v));
    fastest = std::max(fastest, v);
  }
  fastest_ = fastest;  // read by the loop's speed guard
  return opt_.cfl * best;
}

double SphBody::kinetic_energy() const {
  const std::size_t n = p_.n_real;
  double ke = 0;
#pragma omp parallel for schedule(static) reduction(+ : ke)
  for (std::size_t i = 0; i < n; ++i)
    // Driven particles move with the body: their mass is lumped into it, and so is their kinetic energy.
    if (!(p_.fixed[i] & kTied))
      ke += kinetic_energy_of(p_, i);
  return ke;
}

double SphBody::internal_energy() const {
  const std::size_t n = p_.n_real;
  double ie = 0;
#pragma omp parallel for schedule(static) reduction(+ : ie)
  for (std::size_t i = 0; i < n; ++i) ie += p_.mass[i] * p_.mat.energy[i];
  return ie;
}

double SphBody::kinetic_energy(const std::uint8_t* mask) const {
  const std::size_t n = p_.n_real;
  double ke = 0;
#pragma omp parallel for schedule(static) reduction(+ : ke)
  for (std::size_t i = 0; i < n; ++i)
    if (mask[i] && !(p_.fixed[i] & kTied))
      ke += kinetic_energy_of(p_, i);
  return ke;
}

double SphBody::mass_acceleration_squared(const std::uint8_t* mask) const {
  const std::size_t n = p_.n_real;
  double sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
  for (std::size_t i = 0; i < n; ++i) {
    if (!mask[i] || (p_.fixed[i] & kTied)) continue;  // a tied particle's force is its nodes'
    const std::uint8_t f = p_.fixed[i];
    double a2 = 0;
    if (!(f & kFixX)) a2 += p_.ax[i] * p_.ax[i];
    if (!(f & kFixY)) a2 += p_.ay[i] * p_.ay[i];
    if (!(f & kFixZ)) a2 += p_.az[i] * p_.az[i];
    sum += p_.mass[i] * a2;
  }
  return sum;
}

std::string SphBody::first_non_finite() const {
  for (std::size_t i = 0; i < p_.n_real; ++i)
    if (!std::isfinite(p_.x[i] + p_.y[i] + p_.z[i] + p_.vx[i] + p_.vy[i] + p_.vz[i] + p_.mat.density[i] +
                       p_.mat.energy[i])) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "; first at particle %zu (%s, density %.4g kg/m3, last list at %.4g %.4g %.4g m)",
                    i, p_.mat.failed[i] ? "failed" : "intact", p_.mat.density[i], xb_[i], yb_[i], zb_[i]);
      return buf;
    }
  return "";
}

double SphBody::failed_mass() const {
  double m = 0;
  for (std::size_t i = 0; i < p_.n_real; ++i)
    if (p_.mat.failed[i]) m += p_.mass[i];
  return m;
}

void SphBody::archive(StateArchive& a) {
  a.scope("sph");
  p_.archive(a);
  for (auto& [name, v] : {std::pair<const char*, std::vector<double>*>{"C", &C_}, {"fav", &fav_}, {"fas", &fas_},
                          {"fcon", &fcon_}, {"xb", &xb_}, {"yb", &yb_}, {"zb", &zb_}})
    a.field(name, *v);
  a.field("order", order_);
  a.field("new_index", new_index_);
  a.field("builds", builds_);
  a.field("reorders", reorders_);
  a.field("reordered", reordered_);
  a.field("sorted_spread", sorted_spread_);
  a.field("fastest", fastest_);
  a.scope("");
  if (!a.saving()) {
    rebuild_list_as_last_built();
    refresh_moving();  // the kHeld flags came with the particles
  }
}

void SphBody::rebuild_list_as_last_built() {
  const std::size_t n = p_.n_real;
  std::vector<double> x(p_.x.begin(), p_.x.begin() + n), y(p_.y.begin(), p_.y.begin() + n),
      z(p_.z.begin(), p_.z.begin() + n);
  std::copy(xb_.begin(), xb_.begin() + n, p_.x.begin());
  std::copy(yb_.begin(), yb_.begin() + n, p_.y.begin());
  std::copy(zb_.begin(), zb_.begin() + n, p_.z.begin());
  const std::size_t builds = builds_;
  build_list();  // the ghosts and the list of the last build; xb_ stays what it was
  builds_ = builds;
  std::copy(x.begin(), x.end(), p_.x.begin());
  std::copy(y.begin(), y.end(), p_.y.begin());
  std::copy(z.begin(), z.end(), p_.z.begin());
  refresh_ghosts();
}

Clusters SphBody::clusters() const {
  return find_clusters(p_.x.data(), p_.y.data(), p_.z.data(), p_.mass.data(), p_.mat.failed.data(), p_.n_real, list_,
                       1.5 * opt_.spacing);
}

std::vector<std::uint8_t> SphBody::attached() const { return clusters().on_target; }

double SphBody::detached_mass() const { return clusters().fragment_mass; }

void SphBody::momentum(double out[3]) const {
  out[0] = out[1] = out[2] = 0;
  for (std::size_t i = 0; i < p_.n_real; ++i) {
    if (p_.fixed[i] & kTied) continue;  // counted in the body's lumped masses
    out[0] += p_.mass[i] * p_.vx[i];
    out[1] += p_.mass[i] * p_.vy[i];
    out[2] += p_.mass[i] * p_.vz[i];
  }
}

}  // namespace erosion::sph
