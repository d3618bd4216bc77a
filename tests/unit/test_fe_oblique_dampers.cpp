// Lysmer–Kuhlemeyer dampers at oblique incidence (issue 24, item 2): plane P
// and SV beams meet the damped faces of a plane-strain slab at 0 and 45 deg;
// the energy left in the slab once both beams have met a face is what the
// faces reflected, against the closed-form reflection of a plane wave at a
// viscous boundary (Lysmer & Kuhlemeyer, J. Eng. Mech. Div. ASCE 95 (1969)
// 859–877: dashpots rho c_p on the normal and rho c_s on the tangential
// velocity absorb a plane wave at normal incidence wholly, and less than
// wholly at oblique incidence).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <vector>

#include "fe/fe_body.hpp"
#include "sweeps/material_json.hpp"
#include "elastic_ti64.hpp"

using namespace erosion;
using namespace erosion::fe;

namespace {

using cd = std::complex<double>;

// Closed form: a plane wave (P or SV, angle theta from the face normal) in
// an isotropic solid meets a face z = 0 (solid in z > 0) whose traction is
// -rho c_p v_z normal and -rho c_s v_x tangential; the reflected P and SV
// amplitudes solve the two traction conditions, sigma_zz = rho c_p v_z and
// sigma_xz = rho c_s v_x, summed over the three waves. Returns the reflected
// energy flux over the incident flux (normal components; an evanescent wave
// beyond the critical angle carries none).
double closed_form_reflection(double lam, double mu, double rho, bool shear, double theta) {
  const double cp = std::sqrt((lam + 2 * mu) / rho), cs = std::sqrt(mu / rho);
  const double c_in = shear ? cs : cp, p = std::sin(theta) / c_in;  // horizontal slowness, shared by all three
  auto vertical = [&](double c) {  // the upgoing vertical slowness; imaginary (decaying) when evanescent
    cd q = std::sqrt(cd(1.0 / (c * c) - p * p, 0.0));
    return q.imag() < 0 ? -q : q;
  };
  const cd qp = vertical(cp), qs = vertical(cs), q_in = -vertical(c_in);
  // Polarisations: P along its slowness (times c), SV across it.
  struct Wave { cd sx, sz, dx, dz; };
  const Wave in = shear ? Wave{p, q_in, -q_in * cs, p * cs} : Wave{p, q_in, p * cp, q_in * cp};
  const Wave rp{p, qp, p * cp, qp * cp}, rs{p, qs, qs * cs, -p * cs};
  auto conditions = [&](const Wave& w, cd& normal, cd& tangential) {
    normal = lam * (w.sx * w.dx + w.sz * w.dz) + 2 * mu * w.sz * w.dz + rho * cp * w.dz;
    tangential = mu * (w.sx * w.dz + w.sz * w.dx) + rho * cs * w.dx;
  };
  cd a11, a21, a12, a22, b1, b2;
  conditions(rp, a11, a21);
  conditions(rs, a12, a22);
  conditions(in, b1, b2);
  const cd det = a11 * a22 - a12 * a21;
  const cd RP = (-b1 * a22 + a12 * b2) / det, RS = (-a11 * b2 + a21 * b1) / det;
  auto flux = [](cd amplitude, double c, cd q) {  // rho omega^2 |A|^2 c^2 q, up to the common factor
    return std::fabs(q.imag()) > 1e-12 * std::abs(q) ? 0.0 : std::norm(amplitude) * c * c * q.real();
  };
  return (flux(RP, cp, qp) + flux(RS, cs, qs)) / flux(1.0, c_in, -q_in);
}

// A slab nx x 1 x nz of elements of size e in plane strain (y fixed), every
// x and z face damped.
HexMesh slab(double e, int nx, int nz) {
  HexMesh m;
  auto id = [&](int i, int j, int k) { return static_cast<std::int32_t>((k * 2 + j) * (nx + 1) + i); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= nx; ++i) {
        m.x.push_back(i * e);
        m.y.push_back(j * e);
        m.z.push_back((k - nz) * e);
      }
  auto face = [&](std::array<std::int32_t, 4> f, int axis) {
    m.boundary_faces.push_back(f);
    m.boundary_face_area.push_back(e * e);
    m.boundary_face_axis.push_back(static_cast<std::uint8_t>(axis));
  };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::int32_t c[8] = {id(i, 0, k),     id(i + 1, 0, k),     id(i + 1, 1, k),     id(i, 1, k),
                                 id(i, 0, k + 1), id(i + 1, 0, k + 1), id(i + 1, 1, k + 1), id(i, 1, k + 1)};
      m.conn.insert(m.conn.end(), c, c + 8);
      if (i == 0) face({c[0], c[3], c[7], c[4]}, 0);
      if (i == nx - 1) face({c[1], c[2], c[6], c[5]}, 0);
      if (k == 0) face({c[0], c[1], c[2], c[3]}, 2);
      if (k == nz - 1) face({c[4], c[5], c[6], c[7]}, 2);
    }
  m.on_symmetry_plane.assign(m.nodes(), 0);
  return m;
}

// A beam 24 e long and `width_elements` e wide, started as a velocity field
// in the middle of the slab at rest, splits into two beams going either way
// along n, at theta from the z faces' normal. Returns the energy in the slab once both
// have wholly met a face, over the energy at the start.
double energy_left(bool shear, double theta, bool dampers, int width_elements) {
  const MaterialModel m = elastic_ti64();
  const double e = 1e-5, lambda = 24 * e, width = width_elements * e;
  // The slab holds the beam with 8 e to spare above and below, and is wide
  // enough that what the bottom (top) face reflects first has not reached a
  // side face when the last of the beam has met it.
  const double margin = 8 * e;
  const double hz = 0.5 * lambda * std::cos(theta) + 0.5 * width * std::sin(theta);  // the beam's half height
  const double half_depth = hz + margin;
  const double foot = half_depth * std::tan(theta) + 0.5 * width / std::cos(theta);  // its footprint's far end
  const double travel = (2 * hz / std::cos(theta) + margin) * std::sin(theta);     // what the first reflection runs
  const int nz = static_cast<int>(std::ceil(2 * half_depth / e));
  const int nx = static_cast<int>(std::ceil(2 * (foot + travel + margin) / e));
  FeOptions o;
  o.bulk_q1 = o.bulk_q2 = 0;  // no shock: nothing but the faces takes energy out
  o.dampers = dampers;
  FeBody b(m, o, slab(e, nx, nz));
  const double nxv = std::sin(theta), nzv = -std::cos(theta);  // n, in (x, z)
  const double tx = std::cos(theta), tz = std::sin(theta);      // across n
  const double x0 = 0.5 * nx * e, z0 = -0.5 * nz * e;
  // A pure P (or pure SV) field at rest: the velocity is the gradient (or
  // the curl) of a potential G(along) h(across), G = cos^4, h = cos^2 over
  // the pulse and the window, with zero stress, so that no wave of the
  // other kind starts and no displaced plateau stays behind (G' has zero mean).
  for (std::size_t a = 0; a < b.nodes(); ++a) {
    b.fixed[a] = kNodeFixY;
    const double dx = b.x[a] - x0, dz = b.z[a] - z0;
    const double along = nxv * dx + nzv * dz, across = tx * dx + tz * dz;
    if (std::fabs(along) >= 0.5 * lambda || std::fabs(across) >= 0.5 * width) continue;
    const double ca = std::cos(M_PI * along / lambda), sa = std::sin(M_PI * along / lambda);
    const double G = std::pow(ca, 4), dG = -4 * M_PI / lambda * ca * ca * ca * sa;
    const double h = std::pow(std::cos(M_PI * across / width), 2), dh = -M_PI / width * std::sin(2 * M_PI * across / width);
    // gradient: dG h n + G dh t; curl (the gradient turned by 90 deg in the x-z plane): dG h t - G dh n
    const double an = shear ? -G * dh : dG * h, at = shear ? dG * h : G * dh;
    const double scale = lambda / (4 * M_PI);  // about 1 m/s at most: elastic, small strain
    b.vx[a] = scale * (an * nxv + at * tx);
    b.vz[a] = scale * (an * nzv + at * tz);
  }
  const double c = shear ? m.shear_wave_speed() : m.wave_speed(m.rho0);
  // The last of either beam (its tail at the far corner of its window) has met its face.
  const double t_end = ((0.5 * nz * e + hz) / std::cos(theta) + margin) / c;
  const double e0 = b.kinetic_energy() + b.internal_energy();
  double t = 0, dt = b.stable_dt(), dt_prev = dt;
  REQUIRE(b.compute_forces(0.0, 0.0));
  bool first = true;
  while (t < t_end) {
    b.kick(first ? 0.5 * dt : 0.5 * (dt_prev + dt));
    first = false;
    b.drift(dt);
    t += dt;
    REQUIRE(b.compute_forces(dt, t));
    dt_prev = dt;
    dt = b.stable_dt();
  }
  b.kick(0.5 * dt_prev);  // velocities at t
  return (b.kinetic_energy() + b.internal_energy()) / e0;
}

}  // namespace

TEST_CASE("Closed-form reflection at a viscous boundary: none at normal incidence, 0.87 % P and 2.9 % SV at 45 deg",
          "[verification][fe]") {
  const MaterialModel m = elastic_ti64();
  const double mu = m.G, lam = m.rho0 * m.wave_speed(m.rho0) * m.wave_speed(m.rho0) - 2 * mu;
  CHECK(closed_form_reflection(lam, mu, m.rho0, false, 0.0) == Approx(0.0).margin(1e-12));
  CHECK(closed_form_reflection(lam, mu, m.rho0, true, 0.0) == Approx(0.0).margin(1e-12));
  // At 45 deg (Ti-6Al-4V, c_s / c_p = 0.493): P reflects 0.48 % as P and
  // 0.39 % as SV; SV is past its critical angle (29.6 deg) and reflects 2.9 %
  // as SV, the P evanescent.
  CHECK(closed_form_reflection(lam, mu, m.rho0, false, M_PI / 4) == Approx(0.00871).epsilon(0.005));
  CHECK(closed_form_reflection(lam, mu, m.rho0, true, M_PI / 4) == Approx(0.02944).epsilon(0.005));
}

TEST_CASE("Dampers at 0 and 45 deg: plane P and SV beams leave the reflected energy of the closed form",
          "[verification][fe]") {
  // A beam of finite width holds a spread of angles about theta (of order
  // lambda / W), and the reflection grows with the angle, so the energy left
  // exceeds the plane wave's by a part that falls as 1 / W^2 (measured at W =
  // 64, 96 and 128 e: P at 45 deg 7.5, 3.8, 2.4 %). The plane-wave value is
  // extrapolated from W = 64 and 96 e. Measured: P 0 deg -0.03 %, P 45 deg
  // 0.77 % (closed form 0.87 %), SV 0 deg -0.01 %, SV 45 deg 2.57 % (2.94 %);
  // tolerance 0.8 % of the energy, about twice the largest error. Dampers with
  // c_p and c_s swapped leave 12-13 % at normal incidence.
  const MaterialModel m = elastic_ti64();
  const double mu = m.G, lam = m.rho0 * m.wave_speed(m.rho0) * m.wave_speed(m.rho0) - 2 * mu;
  const double wa = 64, wb = 96;
  for (bool shear : {false, true})
    for (double deg : {0.0, 45.0}) {
      const double theta = deg * M_PI / 180;
      const double ra = energy_left(shear, theta, true, static_cast<int>(wa));
      const double rb = energy_left(shear, theta, true, static_cast<int>(wb));
      const double plane = (rb * wb * wb - ra * wa * wa) / (wb * wb - wa * wa);
      const double theory = closed_form_reflection(lam, mu, m.rho0, shear, theta);
      INFO((shear ? "SV" : "P") << " at " << deg << " deg: energy left " << ra << " (W 64 e), " << rb
                                << " (W 96 e), plane wave " << plane << ", closed form " << theory);
      CHECK(rb < 0.05);  // the criterion, met by the beam itself
      CHECK(plane == Approx(theory).margin(0.008));
    }
  // Without dampers the faces give it back (measured 0.90: the viscous
  // hourglass control takes the rest, mostly where the beam turns at the faces).
  CHECK(energy_left(false, M_PI / 4, false, 64) > 0.85);
}
