#include "models/ode_impact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "materials/johnson_cook.hpp"
#include "models/ode_system.hpp"

namespace erosion {

namespace {

// 12-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr std::array<double, 6> kGlX = {0.1252334085114689, 0.3678314989981802, 0.5873179542866175,
                                        0.7699026741943047, 0.9041172563704749, 0.9815606342467192};
constexpr std::array<double, 6> kGlW = {0.2491470458134028, 0.2334925365383548, 0.2031674267230659,
                                        0.1600783285433462, 0.1069393259953184, 0.0471753363865118};

struct CapLoads {
  double fx = 0, fz = 0;   // resultant of -n dA over the loaded region (per unit pressure) [m^2]
  double dvdt = 0;         // integral of v . n dA [m^3/s]
  double contact_radius = 0;
};

// Sphere surface point n = (sin t cos f, sin t sin f, -cos t) about the lowest
// point; the submerged cap is t < tc. At polar angle t the loaded ring is
// |f| < f0(t) with cos f0 = vz cos t / (vx sin t).
CapLoads cap_loads(double R, double depth, double vx, double vz) {
  CapLoads out;
  if (depth <= 0) return out;
  const double tc = std::acos(std::clamp((R - depth) / R, -1.0, 1.0));
  out.contact_radius = tc < M_PI / 2 ? R * std::sin(tc) : R;
  auto ring_half_angle = [&](double t) {
    const double s = std::sin(t), c = std::cos(t);
    if (vx * s <= 0.0) return -vz * c > 0.0 ? M_PI : 0.0;
    return std::acos(std::clamp(vz * c / (vx * s), -1.0, 1.0));
  };
  auto integrate = [&](double t0, double t1) {
    const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
    for (int k = 0; k < 6; ++k)
      for (int sgn = -1; sgn <= 1; sgn += 2) {
        const double t = mid + sgn * half * kGlX[k];
        const double w = half * kGlW[k];
        const double s = std::sin(t), c = std::cos(t), f0 = ring_half_angle(t);
        const double ring_x = 2.0 * std::sin(f0), ring_0 = 2.0 * f0;
        out.fx += -w * s * s * ring_x;
        out.fz += w * c * s * ring_0;
        out.dvdt += w * (vx * s * ring_x - vz * c * ring_0) * s;
      }
  };
  // Split where the loaded ring starts or stops covering the whole circle.
  const double kink = vx > 0 ? std::atan2(std::fabs(vz), vx) : tc;
  if (kink > 0 && kink < tc) {
    integrate(0, kink);
    integrate(kink, tc);
  } else {
    integrate(0, tc);
  }
  const double r2 = R * R;
  out.fx *= r2;
  out.fz *= r2;
  out.dvdt *= r2;
  return out;
}

// State: x, z (centre), vx, vz, displaced volume.
class PloughingSphere : public OdeSystem {
 public:
  PloughingSphere(const MaterialData& t, const ErodentSpec& e, const OdeParams& p, double v0)
      : target_(t), R_(e.radius_m()), mass_(e.mass_kg()), params_(p), v_stop_(1e-4 * v0) {}

  int size() const override { return 5; }

  double flow_pressure(double a, double speed) const {
    const double a_eff = std::max(a, 1e-3 * R_);
    const double strain = params_.tabor_strain_coeff * a / R_;
    const double rate = params_.tabor_strain_coeff * speed / a_eff;
    return params_.constraint_factor *
           jc_flow_stress(target_.strength, target_.thermal, strain, rate,
                          target_.thermal.room_temperature_k);
  }

  CapLoads loads(const double* y, double& pressure) const {
    const double depth = R_ - y[1];
    CapLoads c = cap_loads(R_, depth, y[2], y[3]);
    pressure = flow_pressure(c.contact_radius, std::hypot(y[2], y[3]));
    return c;
  }

  void rhs(double, const double* y, double* ydot) override {
    double p = 0;
    const CapLoads c = loads(y, p);
    ydot[0] = y[2];
    ydot[1] = y[3];
    ydot[2] = p * c.fx / mass_;
    ydot[3] = p * c.fz / mass_;
    ydot[4] = std::max(c.dvdt, 0.0);
  }

  // 0: depth falls to zero (leaves the surface); 1: vz turns upward;
  // 2: vx falls to zero. 1 and 2 end the run only if the other velocity
  // component is gone too (the sphere has come to rest in its crater).
  int event_count() const override { return 3; }
  void events(double, const double* y, double* g) override {
    g[0] = R_ - y[1];
    g[1] = y[3];
    g[2] = y[2];
  }
  int event_direction(int i) const override { return i == 1 ? +1 : -1; }
  bool event_ends(int i, double, const double* y) override {
    if (i == 1) return std::fabs(y[2]) <= v_stop_;
    if (i == 2) return y[3] >= -v_stop_;
    return true;
  }

 private:
  const MaterialData& target_;
  double R_, mass_;
  OdeParams params_;
  double v_stop_;
};

}  // namespace

OdeImpactOutcome simulate_ode_impact(const MaterialData& target, const ErodentSpec& erodent,
                                     const OdeParams& params, double speed_m_s, double angle_deg) {
  OdeImpactOutcome out;
  const double R = erodent.radius_m();
  const double a = angle_deg * M_PI / 180.0;
  PloughingSphere sphere(target, erodent, params, speed_m_s);
  const std::vector<double> y0 = {0.0, R, speed_m_s * std::cos(a), -speed_m_s * std::sin(a), 0.0};

  OdeOptions opt;
  opt.relative_tolerance = params.relative_tolerance;
  const double vol_scale = erodent.mass_kg() * speed_m_s * speed_m_s / target.strength.A_pa;
  opt.absolute_tolerance = {1e-6 * R, 1e-6 * R, 1e-6 * speed_m_s, 1e-6 * speed_m_s, 1e-9 * vol_scale};
  opt.t_end = 200.0 * (2.0 * R) / speed_m_s;  // far longer than any contact

  double max_depth = 0, max_force = 0, max_radius = 0, x_min = 0, x_max = 0;
  auto on_step = [&](double, const double* y) {
    double p = 0;
    const CapLoads c = sphere.loads(y, p);
    max_depth = std::max(max_depth, R - y[1]);
    max_force = std::max(max_force, p * std::hypot(c.fx, c.fz));
    max_radius = std::max(max_radius, c.contact_radius);
    if (c.contact_radius > 0) {
      x_min = std::min(x_min, y[0] - c.contact_radius);
      x_max = std::max(x_max, y[0] + c.contact_radius);
    }
  };
  const OdeOutcome res = integrate_ode(sphere, 0.0, y0, opt, on_step);
  out.steps = res.steps;
  if (res.kind == OdeOutcome::Kind::solver_error) {
    out.diagnostics = res.message;
    return out;
  }
  if (res.kind == OdeOutcome::Kind::reached_end) {
    out.diagnostics = "sphere neither left the surface nor stopped before t_end";
    return out;
  }
  out.ok = true;
  out.stopped_in_target = res.event_index != 0;
  ImpactResult& im = out.impact;
  im.contact_duration_s = res.t;
  im.peak_force_n = max_force;
  im.crater_depth_m = max_depth;
  im.crater_length_m = x_max - x_min;
  im.displaced_volume_m3 = res.y[4];
  const double vx = res.y[2], vz = res.y[3];
  im.rebound_speed_m_s = out.stopped_in_target ? 0.0 : std::hypot(vx, vz);
  im.rebound_angle_deg = out.stopped_in_target ? 0.0 : std::atan2(vz, vx) * 180.0 / M_PI;
  out.max_contact_radius_m = max_radius;
  out.crater_x_min_m = x_min;
  out.crater_x_max_m = x_max;
  return out;
}

double hutchings_removed_mass_kg(const MaterialData& target, const ErodentSpec& erodent,
                                 const OdeParams& params, double speed_m_s,
                                 double displaced_volume_m3, double max_contact_radius_m) {
  if (displaced_volume_m3 <= 0 || max_contact_radius_m <= 0) return 0.0;
  const double k = params.tabor_strain_coeff;
  const double strain_per_impact = k * max_contact_radius_m / erodent.radius_m();
  const double rate = k * speed_m_s / max_contact_radius_m;
  const double eps_c = jc_failure_strain(target.damage, target.thermal, params.failure_triaxiality,
                                         rate, target.strength.reference_strain_rate_s,
                                         target.thermal.room_temperature_k);
  const double ratio = eps_c > 0 ? std::min(strain_per_impact / eps_c, 1.0) : 1.0;
  return params.lip_fraction_alpha * target.density_kg_m3 * displaced_volume_m3 * ratio * ratio;
}

}  // namespace erosion
