#include "fe/fe_body.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <omp.h>

#include "fe/hex8_kernel.hpp"


namespace erosion::fe {

namespace {

constexpr int kFaceNodes[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

// N doubles in a GCC vector, one element per lane (SSE2 for 2, AVX for 4, AVX-512 for 8).
template <int N>
struct LanesOf;
template <>
struct LanesOf<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct LanesOf<4> {
  typedef double type __attribute__((vector_size(32)));
};
template <>
struct LanesOf<8> {
  typedef double type __attribute__((vector_size(64)));
};

// Lane-wise max as std::max (b only if a < b), for doubles and GCC vectors.
inline double lane_max(double a, double b) { return std::max(a, b); }
template <class V>
inline V lane_max(V a, V b) { return a < b ? b : a; }
template <class V>
inline V lane_sqrt(V a) {
  V r;
  for (int l = 0; l < int(sizeof(V) / sizeof(double)); ++l) r[l] = std::sqrt(a[l]);
  return r;
}
inline double lane_sqrt(double a) { return std::sqrt(a); }

// Largest face area of a hexahedron (half the cross product of the diagonals).
template <class T>
T largest_face_area(const T* x, const T* y, const T* z) {
  T best{};
  for (const auto& f : kFaceNodes) {
    const T d1[3] = {x[f[2]] - x[f[0]], y[f[2]] - y[f[0]], z[f[2]] - z[f[0]]};
    const T d2[3] = {x[f[3]] - x[f[1]], y[f[3]] - y[f[1]], z[f[3]] - z[f[1]]};
    const T c[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    best = lane_max(best, c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
  return 0.5 * lane_sqrt(best);  // one root for the largest of the six
}

}  // namespace

FeBody::FeBody(const MaterialModel& model, const FeOptions& options, HexMesh mesh)
    : model_(model), opt_(options), mesh_(std::move(mesh)) {
  const std::size_t n = mesh_.nodes(), E = mesh_.elements();
  x = mesh_.x;
  y = mesh_.y;
  z = mesh_.z;
  for (auto* v : {&vx, &vy, &vz, &mass, &fext_x, &fext_y, &fext_z, &fcon_x, &fcon_y, &fcon_z, &fint_x_, &fint_y_,
                  &fint_z_})
    v->assign(n, 0.0);
  fixed.assign(n, 0);
  held.assign(n, 0);
  for (std::size_t a = 0; a < n; ++a)
    if (mesh_.on_symmetry_plane[a]) fixed[a] = kNodeFixY;
  mat.reset(E, model_);
  alive.assign(E, 1);
  element_mass.assign(E, 0.0);
  corner_force_.assign(24 * E, 0.0);
  hg_power_.assign(E, 0.0);
  q_power_.assign(E, 0.0);
  if (opt_.hourglass_form == HourglassForm::stiffness || subcycled()) hg_force_.assign(12 * E, 0.0);
  if (subcycled()) q_last_.assign(E, 0.0);
  live_elements.assign(n, 0);
  double dt = 1e300;
  for (std::size_t e = 0; e < E; ++e) {
    double ex[8], ey[8], ez[8], gx[8], gy[8], gz[8];
    for (int a = 0; a < 8; ++a) {
      const std::int32_t k = mesh_.conn[8 * e + a];
      ex[a] = x[k]; ey[a] = y[k]; ez[a] = z[k];
    }
    const double V = hex_volume_gradient(ex, ey, ez, gx, gy, gz);
    element_mass[e] = model_.rho0 * V;
    for (int a = 0; a < 8; ++a) {
      mass[mesh_.conn[8 * e + a]] += 0.125 * element_mass[e];
      ++live_elements[mesh_.conn[8 * e + a]];
    }
    length0_.push_back(V / largest_face_area(ex, ey, ez));
    edge_.push_back(std::cbrt(V));
    mat.length[e] = edge_.back();  // the crack band's L: V^(1/3)
    dt = std::min(dt, length0_.back() / model_.wave_speed(model_.rho0));
  }
  stable_dt_ = opt_.cfl * dt;
  // Hanging nodes: their inertia moves with their masters (the node keeps
  // its own lumped mass for contact, and is left out of the kinetic energy).
  hanging_flag_.assign(n, 0);
  for (std::size_t i = 0; i < mesh_.hanging.size(); ++i) {
    const std::int32_t a = mesh_.hanging[i];
    hanging_flag_[a] = 1;
    for (int j = 0; j < 4; ++j)
      if (mesh_.hanging_master[4 * i + j] >= 0) mass[mesh_.hanging_master[4 * i + j]] += mesh_.hanging_weight[4 * i + j] * mass[a];
  }
  build_master_lists();
  // Node -> corners (CSR), for a race-free gather of the corner forces.
  node_start_.assign(n + 1, 0);
  for (std::int32_t k : mesh_.conn) ++node_start_[k + 1];
  for (std::size_t a = 0; a < n; ++a) node_start_[a + 1] += node_start_[a];
  node_corner_.resize(mesh_.conn.size());
  std::vector<std::int32_t> fill(node_start_.begin(), node_start_.end() - 1);
  for (std::size_t c = 0; c < mesh_.conn.size(); ++c) node_corner_[fill[mesh_.conn[c]]++] = static_cast<std::int32_t>(c);
  // Dampers: a quarter of each boundary face's area to each of its nodes.
  damp_c_.assign(3 * n, 0.0);
  fdamp_.assign(3 * n, 0.0);
  if (opt_.dampers) {
    const double cp = model_.wave_speed(model_.rho0), cs = model_.shear_wave_speed();
    for (std::size_t f = 0; f < mesh_.boundary_faces.size(); ++f) {
      const double q = 0.25 * mesh_.boundary_face_area[f] * model_.rho0;
      const int axis = mesh_.boundary_face_axis[f];
      for (std::int32_t k : mesh_.boundary_faces[f])
        for (int d = 0; d < 3; ++d) damp_c_[3 * k + d] += q * (d == axis ? cp : cs);
    }
  }
  // The dampers are explicit (v *= 1 - c dt / m over a step): stable for
  // c dt / m < 2, and not oscillating for c dt / m <= 1, which is the limit
  // kept. It binds only where the smallest elements meet a corner of the
  // damped faces (a uniform block: c dt / m = 2 cfl (1 + 2 c_s / c_p) = 2.4
  // at a corner node with the element step); not in the graded blocks of the
  // erosion cases (the quick grid: the same steps in all 24 cases).
  damper_dt_ = 1e300;
  for (std::size_t a = 0; a < n; ++a)
    for (int d = 0; d < 3; ++d)
      if (damp_c_[3 * a + d] > 0) damper_dt_ = std::min(damper_dt_, mass[a] / damp_c_[3 * a + d]);
  stable_dt_ = std::min(stable_dt_, damper_dt_);
  all_elements_.resize(E);
  for (std::size_t e = 0; e < E; ++e) all_elements_[e] = static_cast<std::int32_t>(e);
  if (subcycled()) {  // all at level 0 until the first kick assigns the levels
    const std::size_t levels = static_cast<std::size_t>(opt_.subcycle_levels) + 1;
    node_level_.assign(n, 0);
    element_level_.assign(E, 0);
    pinned_.assign(n, 0);
    touched_.assign(n, 0);
    element_dt_.assign(E, 1e300);
    energy_rate_.assign(E, 0.0);
    level_hg_power_.assign(levels, 0.0);
    level_q_power_.assign(levels, 0.0);
    node_kick_time_.assign(n, 0.0);
    node_step_prev_.assign(n, 0.0);
    node_step_next_.assign(n, 0.0);
    node_v_prev_.assign(3 * n, 0.0);
    level_time_.assign(levels, 0.0);
    level_dt_.assign(levels, 1e300);
    level_damper_dt_.assign(levels, 1e300);
    level_dt_[0] = stable_dt_;
  }
  refresh_blocks();
  if (!subcycled()) refresh_parts();  // (subcycled: with the level lists)
}

int FeBody::lanes() const {
  static const int widest = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") ? 8
                            : __builtin_cpu_supports("avx2")                                        ? 4
                                                                                                    : 2;
  return opt_.element_lanes > 0 ? std::min(opt_.element_lanes, widest) : widest;
}

void FeBody::update_element_block_any(int lanes, const std::int32_t* ids, std::size_t count, double dt,
                                      double& best_dt, int& erode_count, ElementFlags& flags) {
  if (lanes == 8)
    update_element_block_avx512(ids, count, dt, best_dt, erode_count, flags);
  else if (lanes == 4)
    update_element_block_avx2(ids, count, dt, best_dt, erode_count, flags);
  else
    update_element_block<2>(ids, count, dt, best_dt, erode_count, flags);
}

void FeBody::refresh_blocks() {
  if (subcycled()) refresh_level_lists();
  const std::size_t E = elements(), L = static_cast<std::size_t>(lanes());
  const std::size_t nblocks = (E + L - 1) / L;
  blocks_.clear();
  for (std::size_t blk = 0; blk < nblocks; ++blk) {
    bool moves = false;
    for (std::size_t e = blk * L; e < std::min(E, (blk + 1) * L) && !moves; ++e)
      for (int c = 0; c < 8 && !moves; ++c) moves = !held[mesh_.conn[8 * e + c]];
    if (moves) blocks_.push_back(static_cast<std::int32_t>(blk));
  }
}

std::size_t FeBody::computed_elements() const {
  const std::size_t L = static_cast<std::size_t>(lanes());
  std::size_t n = 0;
  for (std::int32_t blk : blocks_) n += std::min(elements(), (blk + 1) * L) - blk * L;
  return n;
}

double FeBody::set_held(const std::vector<std::uint8_t>& h) {
  const std::size_t n = nodes(), E = elements();
  double ke = 0;
  for (std::size_t a = 0; a < n; ++a) {
    held[a] = h.at(a) ? 1 : 0;
    if (!held[a]) continue;
    if (!hanging_flag_[a]) ke += 0.5 * mass[a] * (vx[a] * vx[a] + vy[a] * vy[a] + vz[a] * vz[a]);
    vx[a] = vy[a] = vz[a] = 0.0;
    if (subcycled()) node_v_prev_[3 * a] = node_v_prev_[3 * a + 1] = node_v_prev_[3 * a + 2] = 0.0;
  }
  refresh_blocks();
  // A wholly held element dissipates nothing from now on.
  for (std::size_t e = 0; e < E; ++e) {
    bool all = true;
    for (int c = 0; c < 8 && all; ++c) all = held[mesh_.conn[8 * e + c]] != 0;
    if (all) hg_power_[e] = q_power_[e] = 0.0;
  }
  return ke;
}

// One block of N elements (one per lane) of the element loop: kinematics,
// material, bulk viscosity, hourglass control, corner forces and the element
// step. Distortion goes to the shared flags (the lowest element number wins,
// so the report does not depend on the threads).
template <int N>
void FeBody::update_element_block(const std::int32_t* ids, std::size_t count, double dt, double& best_dt,
                                  int& erode_count, ElementFlags& flags) {
  typedef typename LanesOf<N>::type Lanes;
  const double hg = opt_.hourglass, q1 = opt_.bulk_q1, q2 = opt_.bulk_q2, min_ratio = opt_.min_volume_ratio;
  const std::int32_t* conn = mesh_.conn.data();
  // Lanes past the last element repeat it, inactive (nothing written).
  std::size_t el[N];
  bool active[N], any = false;
  for (int l = 0; l < N; ++l) {
    el[l] = static_cast<std::size_t>(ids[std::min<std::size_t>(l, count - 1)]);
    active[l] = static_cast<std::size_t>(l) < count && alive[el[l]];
    any |= active[l];
  }
  if (!any) return;
  // Gather the nodes.
  Lanes ex[8], ey[8], ez[8], ux[8], uy[8], uz[8], gx[8], gy[8], gz[8];
  for (int l = 0; l < N; ++l)
    for (int a = 0; a < 8; ++a) {
      const std::int32_t k = conn[8 * el[l] + a];
      ex[a][l] = x[k]; ey[a][l] = y[k]; ez[a][l] = z[k];
      ux[a][l] = vx[k]; uy[a][l] = vy[k]; uz[a][l] = vz[k];
    }
  // Kinematics: volume, its gradient, the velocity gradient.
  const Lanes V = hex_volume_gradient(ex, ey, ez, gx, gy, gz);
  for (int l = 0; l < N; ++l) {
    if (!active[l]) continue;
    const double V0 = element_mass[el[l]] / model_.rho0;
    if (!(V[l] > min_ratio * V0)) {
      active[l] = false;
#pragma omp critical(fe_bad_element)
      if (flags.bad < 0 || static_cast<long>(el[l]) < flags.bad) {
        flags.bad = static_cast<long>(el[l]);
        flags.bad_ratio = V[l] / V0;
      }
    }
  }
  const Lanes inv_v = 1.0 / V;
  Lanes L[9] = {};
  for (int a = 0; a < 8; ++a) {
    const Lanes bx = gx[a] * inv_v, by = gy[a] * inv_v, bz = gz[a] * inv_v;
    L[0] += ux[a] * bx; L[1] += ux[a] * by; L[2] += ux[a] * bz;
    L[3] += uy[a] * bx; L[4] += uy[a] * by; L[5] += uy[a] * bz;
    L[6] += uz[a] * bx; L[7] += uz[a] * by; L[8] += uz[a] * bz;
  }
  // Material update, one element at a time; then its state back into lanes.
  Lanes rho{}, pressure{}, s[6] = {}, ell{}, c{};
  for (int l = 0; l < N; ++l) {
    const std::size_t e = el[l];
    if (active[l]) {
      double Ll[9];
      for (int i = 0; i < 9; ++i) Ll[i] = L[i][l];
      if (dt > 0) update_material_point(model_, mat, e, Ll, dt, element_mass[e] * inv_v[l]);
      if (mat.failed[e]) ++erode_count;
    }
    rho[l] = mat.density[e];
    pressure[l] = mat.pressure[e];
    s[0][l] = mat.sxx[e]; s[1][l] = mat.syy[e]; s[2][l] = mat.szz[e];
    s[3][l] = mat.sxy[e]; s[4][l] = mat.syz[e]; s[5][l] = mat.szx[e];
    ell[l] = edge_[e];
    c[l] = model_.wave_speed(rho[l]);
  }
  // V^(1/3) by two Halley steps y <- y (y^3 + 2V) / (2y^3 + V) from last
  // step's value (cubic convergence: a volume change of 1 % in a step leaves
  // 1e-19): a quarter of the libm call's cost, in the lanes.
  for (int it = 0; it < 2; ++it) {
    const Lanes y3 = ell * ell * ell;
    ell = ell * (y3 + 2.0 * V) / (2.0 * y3 + V);
  }
  const Lanes trD = L[0] + L[4] + L[8];
  // Bulk viscosity on the critical length (as the time step below): V^(1/3)
  // would overdamp thin plate-like elements of a graded mesh into instability
  // (10 um fine zone in an 18.7 mm block: unstable within 100 steps).
  const Lanes lc = V / largest_face_area(ex, ey, ez);
  const Lanes q = trD < 0 ? rho * lc * (q1 * lc * trD * trD - q2 * c * trD) : Lanes{};
  const Lanes pq = pressure + q;
  const Lanes sxx = s[0] - pq, syy = s[1] - pq, szz = s[2] - pq;
  const Lanes sxy = s[3], syz = s[4], szx = s[5];
  // Corner forces, accumulated on the stack and stored once.
  Lanes fx[8], fy[8], fz[8];
  for (int a = 0; a < 8; ++a) {  // f_a = -sigma dV/dx_a
    fx[a] = -(sxx * gx[a] + sxy * gy[a] + szx * gz[a]);
    fy[a] = -(sxy * gx[a] + syy * gy[a] + syz * gz[a]);
    fz[a] = -(szx * gx[a] + syz * gy[a] + szz * gz[a]);
  }
  // Hourglass control (Flanagan & Belytschko 1981): the hourglass modes of
  // the velocity, orthogonal to the linear field (gamma = Gamma - (Gamma . x) b,
  // q_i = gamma . v_i), resisted by a force -gamma Q_i on the nodes. Viscous:
  // Q_i = 0.25 Q_hg rho c V^(2/3) q_i. Stiffness: Q_i accumulates
  // dQ_i = dt (k / 8) q_i with k = eps (lambda + 2 mu) (sum_a |dV/dx_a|^2) / (3V)
  // (their eq. for the normalised gamma / sqrt 8; lambda + 2 mu = the wave
  // modulus), kept in the global frame (small rotations in the mesh).
  const bool stiff = opt_.hourglass_form == HourglassForm::stiffness;
  // Subcycled, the work of the viscous forces is booked at the mean of the
  // last and the new force (the trapezoid, as the stiffness form's): the new
  // force alone times the step over-counts where the step is long (a free
  // nested block: +1.5 % of its energy over 8000 steps at 4 levels).
  const bool trapezoid = subcycled();
  const Lanes coef = 0.25 * hg * rho * c * ell * ell;
  Lanes kdt{};
  Lanes hq[4][3] = {};
  if (stiff || trapezoid) {
    Lanes bb{};
    for (int a = 0; a < 8; ++a) bb += gx[a] * gx[a] + gy[a] * gy[a] + gz[a] * gz[a];
    if (stiff) kdt = (dt * hg * model_.wave_modulus() / 24.0) * bb * inv_v;
    for (int l = 0; l < N; ++l)
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) hq[m][i][l] = hg_force_[12 * el[l] + 3 * m + i];
  }
  Lanes power{};
#pragma GCC unroll 4
  for (int m = 0; m < 4; ++m) {
    const double* G = kHourglassBase[m];
    Lanes hx{}, hy{}, hz{};
    for (int a = 0; a < 8; ++a) { hx += G[a] * ex[a]; hy += G[a] * ey[a]; hz += G[a] * ez[a]; }
    Lanes gam[8], qx{}, qy{}, qz{};
    for (int a = 0; a < 8; ++a) {
      gam[a] = G[a] - (hx * gx[a] + hy * gy[a] + hz * gz[a]) * inv_v;
      qx += gam[a] * ux[a]; qy += gam[a] * uy[a]; qz += gam[a] * uz[a];
    }
    if (stiff) {
      // The work over the step at the mean of the old and new force (the
      // trapezoid telescopes to the stored energy k q^2 / 2: the new force
      // alone books an extra k dq^2 / 2 every step).
      const Lanes dqx = kdt * qx, dqy = kdt * qy, dqz = kdt * qz;
      power += (hq[m][0] + 0.5 * dqx) * qx + (hq[m][1] + 0.5 * dqy) * qy + (hq[m][2] + 0.5 * dqz) * qz;
      hq[m][0] += dqx; hq[m][1] += dqy; hq[m][2] += dqz;
      for (int a = 0; a < 8; ++a) {
        fx[a] -= gam[a] * hq[m][0];
        fy[a] -= gam[a] * hq[m][1];
        fz[a] -= gam[a] * hq[m][2];
      }
    } else {  // (the viscous form's operations as before the stiffness form: the same bits)
      for (int a = 0; a < 8; ++a) {
        fx[a] -= coef * gam[a] * qx;
        fy[a] -= coef * gam[a] * qy;
        fz[a] -= coef * gam[a] * qz;
      }
      if (trapezoid) {
        power += 0.5 * ((hq[m][0] + coef * qx) * qx + (hq[m][1] + coef * qy) * qy + (hq[m][2] + coef * qz) * qz);
        hq[m][0] = coef * qx; hq[m][1] = coef * qy; hq[m][2] = coef * qz;
      } else {
        power += coef * (qx * qx + qy * qy + qz * qz);
      }
    }
  }
  // Element step: the critical length over the speed, with the bulk viscosity's share.
  const Lanes Q = trD < 0 ? q1 * lc * -trD + q2 * c : Lanes{};
  const Lanes root = Q * Q + c * c;
  // Results of the active lanes out.
  for (int l = 0; l < N; ++l) {
    if (!active[l]) continue;
    const std::size_t e = el[l];
    double* f = &corner_force_[24 * e];
    for (int a = 0; a < 8; ++a) { f[3 * a] = fx[a][l]; f[3 * a + 1] = fy[a][l]; f[3 * a + 2] = fz[a][l]; }
    hg_power_[e] = power[l];
    if (stiff || trapezoid)
      for (int m = 0; m < 4; ++m)
        for (int i = 0; i < 3; ++i) hg_force_[12 * e + 3 * m + i] = hq[m][i][l];
    edge_[e] = ell[l];
    if (trapezoid) {
      q_power_[e] = -0.5 * (q_last_[e] + q[l]) * V[l] * trD[l];
      q_last_[e] = q[l];
    } else {
      q_power_[e] = -q[l] * V[l] * trD[l];
    }
    if (lc[l] < opt_.min_length_ratio * length0_[e]) {
#pragma omp critical(fe_bad_element)
      if (flags.crushed < 0 || static_cast<long>(e) < flags.crushed) {
        flags.crushed = static_cast<long>(e);
        flags.crushed_ratio = lc[l] / length0_[e];
      }
    }
    const double step = lc[l] / (Q[l] + std::sqrt(root[l]));
    if (!element_dt_.empty()) element_dt_[e] = step;
    best_dt = std::min(best_dt, step);
  }
}

// The same block four elements wide, compiled for AVX2 (no FMA, so the same
// roundings as the two-lane SSE2 block: the same bits); chosen at run time
// where the processor has it.
__attribute__((target("avx2"), flatten)) void FeBody::update_element_block_avx2(const std::int32_t* ids,
                                                                                 std::size_t count, double dt,
                                                                                 double& best_dt, int& erode_count,
                                                                                 ElementFlags& flags) {
  update_element_block<4>(ids, count, dt, best_dt, erode_count, flags);
}

// Eight elements wide with AVX-512 (also no FMA: the file is compiled without contraction).
__attribute__((target("avx512f,avx512vl"), flatten)) void FeBody::update_element_block_avx512(
    const std::int32_t* ids, std::size_t count, double dt, double& best_dt, int& erode_count, ElementFlags& flags) {
  update_element_block<8>(ids, count, dt, best_dt, erode_count, flags);
}

bool FeBody::distortion(const ElementFlags& flags, double time) {
  if (flags.bad >= 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "element %ld %s (V/V0 = %.3g) at t = %.4g s", flags.bad,
                  flags.bad_ratio <= 0 ? "inverted" : "collapsed", flags.bad_ratio, time);
    why_ = buf;
    return true;
  }
  if (flags.crushed >= 0) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "element %ld crushed (critical length %.3g of its initial) at t = %.4g s",
                  flags.crushed, flags.crushed_ratio, time);
    why_ = buf;
    return true;
  }
  return false;
}

void FeBody::erode_failed(int erode_count) {
  if (erode_count == 0) return;
  const std::int32_t* conn = mesh_.conn.data();
  for (std::size_t e = 0; e < elements(); ++e)
    if (alive[e] && mat.failed[e]) {  // failed: removed, its mass counted as lost
      alive[e] = 0;
      std::fill(&corner_force_[24 * e], &corner_force_[24 * e] + 24, 0.0);
      if (!hg_force_.empty()) std::fill(&hg_force_[12 * e], &hg_force_[12 * e] + 12, 0.0);
      hg_power_[e] = q_power_[e] = 0;
      if (!q_last_.empty()) q_last_[e] = 0;
      energy_.eroded += element_mass[e] * mat.energy[e];
      eroded_mass_ += element_mass[e];
      for (int a = 0; a < 8; ++a) --live_elements[conn[8 * e + a]];
    }
}

void FeBody::gather_node_forces() {
  const std::size_t n = nodes();
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) gather_node_force(a);
}

void FeBody::gather_level_forces(int due) {
#pragma omp parallel
  for (int L = 0; L <= due; ++L) for_own_nodes(static_cast<std::size_t>(L), [&](std::size_t a) { gather_node_force(a); });
}

void FeBody::gather_node_force(std::size_t a) {
  double fx = 0, fy = 0, fz = 0;
  for (std::int32_t c = node_start_[a]; c < node_start_[a + 1]; ++c) {
    const double* f = &corner_force_[3 * node_corner_[c]];
    fx += f[0]; fy += f[1]; fz += f[2];
  }
  fint_x_[a] = fx; fint_y_[a] = fy; fint_z_[a] = fz;
  fdamp_[3 * a] = -damp_c_[3 * a] * vx[a];
  fdamp_[3 * a + 1] = -damp_c_[3 * a + 1] * vy[a];
  fdamp_[3 * a + 2] = -damp_c_[3 * a + 2] * vz[a];
}

bool FeBody::compute_forces(double dt, double time) {
  ensure_parts();
  if (subcycled()) return compute_forces_subcycled(dt, time);
  const std::size_t E = elements();
  const int lanes = this->lanes();
  double best_dt = 1e300;
  int erode_count = 0;
  ElementFlags flags;
  const std::int32_t* block_list = blocks_.data();  // all blocks, or those of the active region
  const std::size_t blocks = blocks_.size();
  const std::int32_t* ids = all_elements_.data();
#pragma omp parallel for schedule(static) reduction(min : best_dt) reduction(+ : erode_count)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t first = static_cast<std::size_t>(block_list[b]) * lanes;
    const std::size_t count = std::min<std::size_t>(lanes, E - first);
    update_element_block_any(lanes, ids + first, count, dt, best_dt, erode_count, flags);
  }
  element_updates_ += static_cast<double>(computed_elements());
  if (distortion(flags, time)) return false;
  erode_failed(erode_count);
  double hg_sum = 0, q_sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : hg_sum, q_sum)
  for (std::size_t e = 0; e < E; ++e) { hg_sum += hg_power_[e]; q_sum += q_power_[e]; }
  energy_.hourglass += hg_sum * dt;
  energy_.viscous += q_sum * dt;
  gather_node_forces();
  stable_dt_ = std::min(opt_.cfl * best_dt, damper_dt_);
  return true;
}

// ---- Subcycling -------------------------------------------------------

int FeBody::due_level(long step) const {
  const int top = opt_.subcycle_levels;
  if (step == 0) return top;
  int L = 0;
  while (L < top && (step & (1L << L)) == 0) ++L;
  return L;
}

void FeBody::pin_finest(const std::vector<std::int32_t>& nodes) {
  for (std::int32_t a : nodes) pinned_.at(a) = 1;
}

std::vector<std::size_t> FeBody::elements_per_level() const {
  if (!subcycled()) return {computed_elements()};
  std::vector<std::size_t> out;
  for (const auto& l : level_elements_) out.push_back(l.size());
  return out;
}

void FeBody::refresh_level_lists() {
  const std::size_t levels = level_time_.size();  // (cleared, not reallocated: it runs in the time loop)
  level_elements_.resize(levels);
  level_nodes_.resize(levels);
  for (auto& l : level_elements_) l.clear();
  for (auto& l : level_nodes_) l.clear();
  for (std::size_t a = 0; a < nodes(); ++a) level_nodes_[node_level_[a]].push_back(static_cast<std::int32_t>(a));
  for (std::size_t e = 0; e < elements(); ++e) {
    bool moves = false;
    for (int c = 0; c < 8 && !moves; ++c) moves = !held[mesh_.conn[8 * e + c]];
    if (moves) level_elements_[element_level_[e]].push_back(static_cast<std::int32_t>(e));
  }
  refresh_parts();
}

std::size_t FeBody::own_first() { return static_cast<std::size_t>(omp_get_thread_num()); }
std::size_t FeBody::own_stride() { return static_cast<std::size_t>(omp_get_num_threads()); }

void FeBody::refresh_parts() {
  const std::size_t T = static_cast<std::size_t>(std::max(1, omp_get_max_threads())), n = nodes();
  part_threads_ = T;
  const std::size_t levels = subcycled() ? level_nodes_.size() : 1;
  node_part_.resize(levels * T);
  element_part_.resize(levels * T);
  for (auto& l : node_part_) l.clear();  // (cleared, not reallocated: it runs in the time loop)
  for (auto& l : element_part_) l.clear();
  node_owner_.resize(n);
  if (!subcycled()) {  // the single step's loops split all nodes by index
    for (std::size_t t = 0; t < T; ++t)
      for (std::size_t a = n * t / T; a < n * (t + 1) / T; ++a) {
        node_part_[t].push_back(static_cast<std::int32_t>(a));
        node_owner_[a] = static_cast<std::uint8_t>(t);
      }
    refresh_hanging_parts();
    return;
  }
  // Nodes: each level's list in T contiguous runs. Elements: to the part
  // that owns most of their nodes, so that they read their own nodes.
  for (std::size_t L = 0; L < levels; ++L) {
    const std::vector<std::int32_t>& list = level_nodes_[L];
    const std::size_t count = list.size();
    for (std::size_t t = 0; t < T; ++t)
      for (std::size_t i = count * t / T; i < count * (t + 1) / T; ++i) {
        node_part_[L * T + t].push_back(list[i]);
        node_owner_[list[i]] = static_cast<std::uint8_t>(t);
      }
  }
  for (std::size_t L = 0; L < levels; ++L)
    for (std::int32_t e : level_elements_[L]) {
      std::size_t votes[8] = {}, best = 0;  // (T <= 8 counted; more threads: the first node's part)
      if (T > 8) {
        best = node_owner_[mesh_.conn[8 * e]];
      } else {
        for (int c = 0; c < 8; ++c) ++votes[node_owner_[mesh_.conn[8 * e + c]]];
        for (std::size_t t = 1; t < T; ++t)
          if (votes[t] > votes[best]) best = t;
      }
      element_part_[L * T + best].push_back(e);
    }
  refresh_hanging_parts();
}

// Masters and hanging nodes with the parts that own them.
void FeBody::refresh_hanging_parts() {
  master_part_.resize(part_threads_);
  hanging_part_.resize(part_threads_);
  for (auto& l : master_part_) l.clear();
  for (auto& l : hanging_part_) l.clear();
  for (std::size_t m = 0; m < master_nodes_.size(); ++m)
    master_part_[node_owner_[master_nodes_[m]]].push_back(static_cast<std::int32_t>(m));
  for (std::size_t i = 0; i < mesh_.hanging.size(); ++i)
    hanging_part_[node_owner_[mesh_.hanging[i]]].push_back(static_cast<std::int32_t>(i));
}

void FeBody::ensure_parts() {
  if (static_cast<std::size_t>(std::max(1, omp_get_max_threads())) != part_threads_) refresh_parts();
}

void FeBody::assign_levels(double dt_next) {
  const std::size_t n = nodes(), E = elements();
  const int top = opt_.subcycle_levels;
  // The largest L with 2^L dt_next <= limit (0 when even dt_next exceeds it).
  auto level_of = [&](double limit) {
    int L = 0;
    while (L < top && std::ldexp(dt_next, L + 1) <= limit * (1 + 1e-12)) ++L;
    return L;
  };
  std::vector<std::uint8_t>& stable = stable_level_;  // (sized once: this runs in the time loop)
  stable.resize(E);
  for (std::size_t e = 0; e < E; ++e) stable[e] = static_cast<std::uint8_t>(alive[e] ? level_of(opt_.cfl * element_dt_[e]) : top);
  for (std::size_t a = 0; a < n; ++a) {
    int L = live_elements[a] > 0 ? top : 0;  // a node of no element stays fine (it may be hit)
    for (std::int32_t c = node_start_[a]; c < node_start_[a + 1]; ++c) {
      const std::size_t e = static_cast<std::size_t>(node_corner_[c] / 8);
      if (alive[e]) L = std::min<int>(L, stable[e]);
    }
    for (int d = 0; d < 3; ++d)
      if (damp_c_[3 * a + d] > 0) L = std::min(L, level_of(mass[a] / damp_c_[3 * a + d]));
    if (pinned_[a] || touched_[a]) L = 0;
    node_level_[a] = static_cast<std::uint8_t>(L);
  }
  // A hanging node moves with its masters: one level for them all.
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < mesh_.hanging.size(); ++i) {
      int L = node_level_[mesh_.hanging[i]];
      for (int j = 0; j < 4; ++j)
        if (mesh_.hanging_master[4 * i + j] >= 0) L = std::min<int>(L, node_level_[mesh_.hanging_master[4 * i + j]]);
      auto lower = [&](std::int32_t a) {
        if (node_level_[a] != L) { node_level_[a] = static_cast<std::uint8_t>(L); changed = true; }
      };
      lower(mesh_.hanging[i]);
      for (int j = 0; j < 4; ++j)
        if (mesh_.hanging_master[4 * i + j] >= 0) lower(mesh_.hanging_master[4 * i + j]);
    }
  }
  for (std::size_t e = 0; e < E; ++e) {
    int L = top;
    for (int c = 0; c < 8; ++c) L = std::min<int>(L, node_level_[mesh_.conn[8 * e + c]]);
    element_level_[e] = static_cast<std::uint8_t>(L);
  }
  refresh_level_lists();
  // The levels' step limits from what their members last had.
  std::fill(level_dt_.begin(), level_dt_.end(), 1e300);
  std::fill(level_damper_dt_.begin(), level_damper_dt_.end(), 1e300);
  for (std::size_t L = 0; L < level_elements_.size(); ++L)
    for (std::int32_t e : level_elements_[L])
      if (alive[e]) level_dt_[L] = std::min(level_dt_[L], opt_.cfl * element_dt_[e]);
  for (std::size_t a = 0; a < n; ++a)
    for (int d = 0; d < 3; ++d)
      if (damp_c_[3 * a + d] > 0)
        level_damper_dt_[node_level_[a]] = std::min(level_damper_dt_[node_level_[a]], mass[a] / damp_c_[3 * a + d]);
}

double FeBody::update_level_elements(std::size_t level, double dt, int& erode_count, ElementFlags& flags) {
  const std::size_t lanes = static_cast<std::size_t>(this->lanes());
  double best_dt = 1e300;
  int eroding = 0;
#pragma omp parallel reduction(min : best_dt) reduction(+ : eroding)
  for (std::size_t p = own_first(); p < part_threads_; p += own_stride()) {  // this thread's parts
    const std::vector<std::int32_t>& list = element_part_[level * part_threads_ + p];
    const std::size_t count = list.size();
    for (std::size_t first = 0; first < count; first += lanes)
      update_element_block_any(static_cast<int>(lanes), list.data() + first, std::min(lanes, count - first), dt,
                               best_dt, eroding, flags);
  }
  erode_count += eroding;
  element_updates_ += static_cast<double>(level_elements_[level].size());
  return best_dt;
}

bool FeBody::compute_forces_subcycled(double dt, double time) {
  // The levels due at the present step boundary (all at the start).
  const int due = dt > 0 ? due_level(kicks_) : opt_.subcycle_levels;
  int erode_count = 0;
  ElementFlags flags;
  double hg_sum = 0, q_sum = 0;
  for (int L = 0; L <= due; ++L) {
    const std::vector<std::int32_t>& list = level_elements_[L];
    const double step = dt > 0 ? time_ - level_time_[L] : 0.0;  // since the level's last update
    for (std::int32_t e : list) energy_rate_[e] = mat.energy[e];
    const double best = update_level_elements(static_cast<std::size_t>(L), step, erode_count, flags);
    level_time_[L] = time_;
    level_dt_[L] = opt_.cfl * best;
    double hg = 0, q = 0;
    for (std::int32_t e : list) {
      hg += hg_power_[e];
      q += q_power_[e];
      energy_rate_[e] = step > 0 ? (mat.energy[e] - energy_rate_[e]) / step : 0.0;
    }
    hg_sum += hg * step;
    q_sum += q * step;
    level_hg_power_[L] = hg;
    level_q_power_[L] = q;
  }
  if (distortion(flags, time)) return false;
  erode_failed(erode_count);
  energy_.hourglass += hg_sum;
  energy_.viscous += q_sum;
  // The levels between their updates: their internal energy and their
  // viscous work carried on at the rates of their last update to now, so
  // that the ledger reads every level at one time.
  pending_hg_ = pending_q_ = pending_ie_ = 0;
  for (std::size_t L = static_cast<std::size_t>(due) + 1; L < level_elements_.size(); ++L) {
    const double since = time_ - level_time_[L];
    pending_hg_ += since * level_hg_power_[L];
    pending_q_ += since * level_q_power_[L];
    double rate = 0;
    for (std::int32_t e : level_elements_[L])
      if (alive[e]) rate += element_mass[e] * energy_rate_[e];
    pending_ie_ += since * rate;
  }
  gather_level_forces(due);
  // The loop's step: what every level allows, 2^L of it at level L.
  double limit = 1e300;
  for (std::size_t L = 0; L < level_dt_.size(); ++L)
    limit = std::min(limit, std::ldexp(std::min(level_dt_[L], level_damper_dt_[L]), -static_cast<int>(L)));
  stable_dt_ = std::min(limit, kicks_ == 0 ? damper_dt_ : 1e300);
  return true;
}

void FeBody::kick_level(int level, double dt_next, double& w_damp, double& w_con, std::size_t& held_hits) {
  const double next = std::ldexp(dt_next, level);
  for_own_nodes(static_cast<std::size_t>(level), [&](std::size_t a) {
    const double ka = 0.5 * (time_ - node_kick_time_[a] + next);  // half the last step and half the next
    node_step_prev_[a] = time_ - node_kick_time_[a];
    node_step_next_[a] = next;
    node_kick_time_[a] = time_;
    node_v_prev_[3 * a] = vx[a]; node_v_prev_[3 * a + 1] = vy[a]; node_v_prev_[3 * a + 2] = vz[a];
    if (held[a]) {
      held_hits += (fcon_x[a] != 0.0) | (fcon_y[a] != 0.0) | (fcon_z[a] != 0.0);
      fext_x[a] = fext_y[a] = fext_z[a] = 0;
      fcon_x[a] = fcon_y[a] = fcon_z[a] = 0;
      return;
    }
    if (fcon_x[a] != 0.0 || fcon_y[a] != 0.0 || fcon_z[a] != 0.0) touched_[a] = 1;  // level 0 from the next assignment
    if (hanging_flag_[a]) return;
    kick_node(a, ka, w_damp, w_con);
  });
}

// Nodes between their steps (levels above `due`): a force here would be
// lost, so it is counted and cleared (the guard). By the parts, no barrier.
void FeBody::guard_idle_nodes(int due, std::size_t& hits) {
  for (std::size_t L = static_cast<std::size_t>(due) + 1; L < level_nodes_.size(); ++L)
    for_own_nodes(L, [&](std::size_t a) {
      if (fcon_x[a] != 0.0 || fcon_y[a] != 0.0 || fcon_z[a] != 0.0 || fext_x[a] != 0.0 || fext_y[a] != 0.0 ||
          fext_z[a] != 0.0) {
        ++hits;
        fext_x[a] = fext_y[a] = fext_z[a] = 0;
        fcon_x[a] = fcon_y[a] = fcon_z[a] = 0;
      }
    });
}

// One parallel region for the whole kick (the hanging nodes' forces, the
// guard, the levels due, the hanging nodes' velocities): few fork-joins,
// and the threads stay awake between its parts.
void FeBody::kick_subcycled(double dt_next) {
  const int due = due_level(kicks_);
  if (due == opt_.subcycle_levels) assign_levels(dt_next);  // all levels in step: new levels
  double w_damp = 0, w_con = 0;
  std::size_t held_hits = 0, hits = 0;
#pragma omp parallel reduction(+ : w_damp, w_con, held_hits, hits)
  {
    move_hanging_forces(due);  // (the hanging nodes due now; their masters are due with them)
    guard_idle_nodes(due, hits);
    for (int L = 0; L <= due; ++L)
      kick_level(L, dt_next, w_damp, w_con, held_hits);
#pragma omp barrier
    follow_masters(due);
  }
  subcycle_hits_ += hits;
  energy_.boundary -= w_damp;
  energy_.contact_work += w_con;
  held_contacts_ += held_hits;
  last_due_ = due;
  ++kicks_;
}

double FeBody::settle(double rate, double dt) {
  // Both half-step velocities are scaled, so the velocity the ledger reads
  // (kinetic_energy_at) is scaled alike: it loses (1 - f^2) of its energy.
  double removed = 0;
  const double t = time_ + 0.5 * dt;  // where the ledger reads after the coming drift
#pragma omp parallel reduction(+ : removed)
  for (int L = 0; L <= last_due_; ++L) {
    const double f = std::exp(-rate * std::ldexp(dt, L));
    for_own_nodes(static_cast<std::size_t>(L), [&](std::size_t a) {
      if (!hanging_flag_[a]) {
        const double w = velocity_weight(a, t);
        double u2 = 0;
        for (int d = 0; d < 3; ++d) {
          const double v = (d == 0 ? vx[a] : d == 1 ? vy[a] : vz[a]);
          const double u = node_v_prev_[3 * a + d] + w * (v - node_v_prev_[3 * a + d]);
          u2 += u * u;
        }
        removed += (1.0 - f * f) * 0.5 * mass[a] * u2;
      }
      vx[a] *= f; vy[a] *= f; vz[a] *= f;
      for (int d = 0; d < 3; ++d) node_v_prev_[3 * a + d] *= f;
    });
  }
  return removed;
}

void FeBody::add_node_mass(std::size_t a, double m) {
  mass[a] += m;
  if (!hanging_flag_[a]) return;
  for (std::size_t i = 0; i < mesh_.hanging.size(); ++i)
    if (static_cast<std::size_t>(mesh_.hanging[i]) == a)
      for (int j = 0; j < 4; ++j)
        if (mesh_.hanging_master[4 * i + j] >= 0) mass[mesh_.hanging_master[4 * i + j]] += mesh_.hanging_weight[4 * i + j] * m;
}

// Master -> (hanging node, slot) in ascending hanging order (CSR), so that
// the hanging nodes' forces are gathered per master, race-free, and added in
// the order of a serial scatter over the hanging nodes (the same bits on any
// thread count). A master is never itself hanging (a coarse-grid node of a
// finer box's face lies inside the next box; checked).
void FeBody::build_master_lists() {
  const std::size_t n = nodes(), H = mesh_.hanging.size();
  std::vector<std::int32_t> count(n + 1, 0);
  for (std::size_t k = 0; k < 4 * H; ++k) {
    const std::int32_t b = mesh_.hanging_master[k];
    if (b < 0) continue;
    if (hanging_flag_[b]) throw std::logic_error("FeBody: a hanging node's master hangs too (node " + std::to_string(b) + ")");
    ++count[b + 1];
  }
  master_nodes_.clear();
  master_start_.assign(1, 0);
  for (std::size_t b = 0; b < n; ++b)
    if (count[b + 1] > 0) {
      master_nodes_.push_back(static_cast<std::int32_t>(b));
      master_start_.push_back(master_start_.back() + count[b + 1]);
    }
  std::vector<std::int32_t> fill(n, -1);
  for (std::size_t m = 0; m < master_nodes_.size(); ++m) fill[master_nodes_[m]] = master_start_[m];
  master_slot_.assign(master_start_.back(), 0);
  for (std::size_t k = 0; k < 4 * H; ++k)  // ascending k: ascending hanging index per master
    if (mesh_.hanging_master[k] >= 0) master_slot_[fill[mesh_.hanging_master[k]]++] = static_cast<std::int32_t>(k);
}

// Hanging nodes' forces to their masters, each kind to its kind (so that
// the contact work is booked where it is done), then cleared. A held
// hanging node stays put as every held node does (a clamp at the active
// region's cut, even where its masters move). Subcycled: only the hanging
// nodes of levels 0..due. By the parts: called inside the kick's parallel
// region (its barriers too).
void FeBody::move_hanging_forces(int due) {
  auto moves = [&](std::int32_t a) { return !held[a] && !(subcycled() && node_level_[a] > due); };
  for (std::size_t p = own_first(); p < part_threads_; p += own_stride())
    for (std::int32_t m : master_part_[p]) {
      const std::int32_t b = master_nodes_[m];
      for (std::int32_t s = master_start_[m]; s < master_start_[m + 1]; ++s) {
        const std::int32_t k = master_slot_[s], a = mesh_.hanging[k / 4];
        if (!moves(a)) continue;
        const double w = mesh_.hanging_weight[k];
        fint_x_[b] += w * fint_x_[a]; fint_y_[b] += w * fint_y_[a]; fint_z_[b] += w * fint_z_[a];
        fext_x[b] += w * fext_x[a]; fext_y[b] += w * fext_y[a]; fext_z[b] += w * fext_z[a];
        fcon_x[b] += w * fcon_x[a]; fcon_y[b] += w * fcon_y[a]; fcon_z[b] += w * fcon_z[a];
        for (int d = 0; d < 3; ++d) fdamp_[3 * b + d] += w * fdamp_[3 * a + d];
      }
    }
#pragma omp barrier
  for (std::size_t p = own_first(); p < part_threads_; p += own_stride())
    for (std::int32_t i : hanging_part_[p]) {
      const std::int32_t a = mesh_.hanging[i];
      if (!moves(a)) continue;
      fint_x_[a] = fint_y_[a] = fint_z_[a] = 0;
      fext_x[a] = fext_y[a] = fext_z[a] = 0;
      fcon_x[a] = fcon_y[a] = fcon_z[a] = 0;
      fdamp_[3 * a] = fdamp_[3 * a + 1] = fdamp_[3 * a + 2] = 0;
    }
#pragma omp barrier
}

// A hanging node's velocity: its masters' interpolated (a linear field stays
// linear across the seam). By the parts, as move_hanging_forces.
void FeBody::follow_masters(int due) {
  for (std::size_t p = own_first(); p < part_threads_; p += own_stride())
    for (std::int32_t i : hanging_part_[p]) {
      const std::int32_t a = mesh_.hanging[i];
      if (held[a] || (subcycled() && node_level_[a] > due)) continue;
      double v[3] = {0, 0, 0};
      for (int j = 0; j < 4; ++j) {
        const std::int32_t b = mesh_.hanging_master[4 * i + j];
        if (b < 0) continue;
        const double w = mesh_.hanging_weight[4 * i + j];
        v[0] += w * vx[b]; v[1] += w * vy[b]; v[2] += w * vz[b];
      }
      vx[a] = v[0]; vy[a] = v[1]; vz[a] = v[2];
    }
}

void FeBody::kick_node(std::size_t a, double k, double& w_damp, double& w_con) {
  const double* fd = &fdamp_[3 * a];
  double F[3];
  net_force(a, F);
  double* v[3] = {&vx[a], &vy[a], &vz[a]};
  const double inv_m = mass[a] > 0 ? 1.0 / mass[a] : 0.0;
  double mean[3];
  for (int d = 0; d < 3; ++d) {
    const double old = *v[d];
    if (!(fixed[a] & (1u << d))) *v[d] += k * F[d] * inv_m;
    mean[d] = 0.5 * (old + *v[d]);
  }
  w_damp += k * (fd[0] * mean[0] + fd[1] * mean[1] + fd[2] * mean[2]);
  w_con += k * (fcon_x[a] * mean[0] + fcon_y[a] * mean[1] + fcon_z[a] * mean[2]);
  fext_x[a] = fext_y[a] = fext_z[a] = 0;
  fcon_x[a] = fcon_y[a] = fcon_z[a] = 0;
}

void FeBody::kick(double k, double dt_next) {
  ensure_parts();
  if (subcycled()) return kick_subcycled(dt_next);  // (k = half the last step and half dt_next at level 0)
  const std::size_t n = nodes();
  double w_damp = 0, w_con = 0;
  std::size_t held_hits = 0;
#pragma omp parallel reduction(+ : w_damp, w_con, held_hits)
  {
    move_hanging_forces(0);
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      if (held[a]) {  // at rest; a contact force here would do work nobody books
        held_hits += (fcon_x[a] != 0.0) | (fcon_y[a] != 0.0) | (fcon_z[a] != 0.0);
        fext_x[a] = fext_y[a] = fext_z[a] = 0;
        fcon_x[a] = fcon_y[a] = fcon_z[a] = 0;
        continue;
      }
      if (hanging_flag_[a]) continue;  // moves with its masters, below
      kick_node(a, k, w_damp, w_con);
    }
    follow_masters(0);
  }
  energy_.boundary -= w_damp;
  energy_.contact_work += w_con;
  held_contacts_ += held_hits;
}

void FeBody::drift(double dt) {
  auto move = [&](std::size_t a) {
    x[a] += dt * vx[a];
    y[a] += dt * vy[a];
    z[a] += dt * vz[a];
  };
  if (subcycled()) {  // (by the parts: see for_own_nodes)
#pragma omp parallel
    for (std::size_t L = 0; L < level_nodes_.size(); ++L) for_own_nodes(L, move);
  } else {
    const std::size_t n = nodes();
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) move(a);
  }
  time_ += dt;
  last_drift_ = dt;
}

double FeBody::kinetic_energy() const {
  if (subcycled()) return kinetic_energy_at(time_ - 0.5 * last_drift_);
  double k = 0;
  for (std::size_t a = 0; a < nodes(); ++a)
    if (!hanging_flag_[a]) k += 0.5 * mass[a] * (vx[a] * vx[a] + vy[a] * vy[a] + vz[a] * vz[a]);
  return k;
}

// A node's half-step velocities of its last two steps, before and after its
// last kick at t_k, belong to the times t_k - T_prev / 2 and t_k + T_next / 2:
// its velocity at time t is read on the line through them. A level-0 node
// read half a step back, as the loop reads the particles, gets its velocity
// as it is; a level-L node between its kicks gets what the single step
// would have (its own is up to 2^(L-1) steps off, which the ledger would
// count as energy made or lost).
double FeBody::velocity_weight(std::size_t a, double t) const {
  const double t0 = node_kick_time_[a] - 0.5 * node_step_prev_[a], t1 = node_kick_time_[a] + 0.5 * node_step_next_[a];
  return t1 > t0 ? (t - t0) / (t1 - t0) : 1.0;
}

double FeBody::kinetic_energy_at(double t) const {
  double k = 0;
#pragma omp parallel reduction(+ : k)
  for (std::size_t L = 0; L < level_nodes_.size(); ++L)
    for_own_nodes(L, [&](std::size_t a) {
      if (hanging_flag_[a]) return;
      const double w = velocity_weight(a, t);
      const double ux = node_v_prev_[3 * a] + w * (vx[a] - node_v_prev_[3 * a]);
      const double uy = node_v_prev_[3 * a + 1] + w * (vy[a] - node_v_prev_[3 * a + 1]);
      const double uz = node_v_prev_[3 * a + 2] + w * (vz[a] - node_v_prev_[3 * a + 2]);
      k += 0.5 * mass[a] * (ux * ux + uy * uy + uz * uz);
    });
  return k;
}

void FeBody::scale_velocities(double factor) {
  for (std::size_t a = 0; a < nodes(); ++a) {
    vx[a] *= factor;
    vy[a] *= factor;
    vz[a] *= factor;
  }
}

double FeBody::out_of_balance_energy(double tau) const {
  const std::size_t n = nodes();
  double sum = 0;
#pragma omp parallel for schedule(static) reduction(+ : sum)
  for (std::size_t a = 0; a < n; ++a) {
    if (!(mass[a] > 0) || held[a] || hanging_flag_[a]) continue;
    double F[3];
    net_force(a, F);
    double f2 = 0;
    for (int d = 0; d < 3; ++d)
      if (!(fixed[a] & (1u << d))) f2 += F[d] * F[d];
    sum += f2 / mass[a];
  }
  return 0.5 * tau * tau * sum;
}

double FeBody::internal_energy() const {
  double u = 0;
  for (std::size_t e = 0; e < elements(); ++e)
    if (alive[e]) u += element_mass[e] * mat.energy[e];
  return subcycled() ? u + pending_ie_ : u;
}

const FeEnergy& FeBody::energy() const {
  if (!subcycled()) return energy_;
  reported_ = energy_;
  reported_.hourglass += pending_hg_;
  reported_.viscous += pending_q_;
  return reported_;
}

void FeBody::momentum(double out[3]) const {
  out[0] = out[1] = out[2] = 0;
  for (std::size_t a = 0; a < nodes(); ++a) {
    if (hanging_flag_[a]) continue;  // its mass is its masters'
    out[0] += mass[a] * vx[a];
    out[1] += mass[a] * vy[a];
    out[2] += mass[a] * vz[a];
  }
}

void FeBody::archive(StateArchive& a) {
  a.scope("fe");
  for (auto& [name, v] : {std::pair<const char*, std::vector<double>*>{"x", &x}, {"y", &y}, {"z", &z}, {"vx", &vx},
                          {"vy", &vy}, {"vz", &vz}, {"mass", &mass}, {"fext_x", &fext_x}, {"fext_y", &fext_y},
                          {"fext_z", &fext_z}, {"fcon_x", &fcon_x}, {"fcon_y", &fcon_y}, {"fcon_z", &fcon_z},
                          {"element_mass", &element_mass}, {"corner_force", &corner_force_}, {"fint_x", &fint_x_},
                          {"fint_y", &fint_y_}, {"fint_z", &fint_z_}, {"fdamp", &fdamp_}, {"hg_power", &hg_power_},
                          {"q_power", &q_power_}, {"edge", &edge_}})
    a.field(name, *v);
  if (!hg_force_.empty()) a.field("hg_force", hg_force_);  // the stiffness form's state
  a.field("fixed", fixed);
  if (a.saving() || a.u8.count("fe/held")) a.field("held", held);  // (older checkpoints: none held)
  else held.assign(nodes(), 0);
  a.field("alive", alive);
  a.field("live_elements", live_elements);
  mat.archive(a, "mat_");
  a.field("stable_dt", stable_dt_);
  a.field("damper_dt", damper_dt_);
  a.field("eroded_mass", eroded_mass_);
  for (auto& [name, v] : {std::pair<const char*, double*>{"kinetic", &energy_.kinetic}, {"internal", &energy_.internal},
                          {"hourglass", &energy_.hourglass}, {"viscous", &energy_.viscous},
                          {"boundary", &energy_.boundary}, {"eroded", &energy_.eroded},
                          {"contact_work", &energy_.contact_work}})
    a.field(std::string("energy_") + name, *v);
  a.field("why", why_);
  if (subcycled()) {  // the levels, the clocks and the steps the levels were last given
    a.field("node_level", node_level_);
    a.field("element_level", element_level_);
    a.field("pinned", pinned_);
    a.field("touched", touched_);
    a.field("element_dt", element_dt_);
    a.field("q_last", q_last_);
    a.field("node_kick_time", node_kick_time_);
    a.field("node_step_prev", node_step_prev_);
    a.field("node_step_next", node_step_next_);
    a.field("node_v_prev", node_v_prev_);
    a.field("last_drift", last_drift_);
    a.field("energy_rate", energy_rate_);
    a.field("level_hg_power", level_hg_power_);
    a.field("level_q_power", level_q_power_);
    a.field("pending_hg", pending_hg_);
    a.field("pending_q", pending_q_);
    a.field("pending_ie", pending_ie_);
    a.field("level_time", level_time_);
    a.field("level_dt", level_dt_);
    a.field("level_damper_dt", level_damper_dt_);
    std::int64_t kicks = kicks_;
    a.field("kicks", kicks);
    kicks_ = static_cast<long>(kicks);
    a.field("last_due", last_due_);
    a.field("time", time_);
    a.field("subcycle_hits", subcycle_hits_);
    a.field("element_updates", element_updates_);
  }
  a.scope("");
  if (!a.saving()) refresh_blocks();
}

}  // namespace erosion::fe
