#include "sweeps/results_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "api/run_case.hpp"
#include "sweeps/durable_file.hpp"
#include "sweeps/h5_util.hpp"
#include "sweeps/multi_fidelity.hpp"

namespace erosion {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// JSON has no NaN: write null for what was not computed.
json num(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string mass_loss_measure(Tier t, RemovedMass removed) {
  const char* fragments = removed == RemovedMass::failed_and_detached
                              ? " + intact fragments cut off from the target (bonds of 1.5 spacings)"
                              : " (fragments not counted: rate.removed_mass \"failed\")";
  switch (t) {
    case Tier::finnie: return "Finnie (1960) micro-cutting volume x target density";
    case Tier::bitter: return "Bitter (1963) deformation + cutting volume x target density";
    case Tier::ode: return "Hutchings (1981) critical-strain removal of the ODE tier's displaced volume";
    case Tier::sph: return std::string("failed mass (damage D >= 1) of the SPH target") + fragments;
    case Tier::fe: return "mass of the hex8 elements eroded at damage D >= 1";
    case Tier::sph_fe: return std::string("failed SPH mass + eroded hex8 element mass (damage D >= 1)") + fragments;
  }
  return "";
}

// The rule of the steady-state measure, as summary.json states it.
const char* kSteadyRule =
    "incubation: join of a continuous two-segment least-squares fit of the cumulative removed mass against the "
    "impact count (Hudson 1966); rate: mean removed mass per impact after the join over the erodent mass of one "
    "impact, 95 % interval from up to 10 batch means (Schmeiser 1982, t on batches - 1 dof); status: unresolved if "
    "one particle is more than 5 % of the steady loss per impact, not steady if the last third's mean loss per "
    "impact differs from the middle third's beyond the 95 % Welch bound; replicates: mean with a t interval on "
    "replicates - 1 dof; N: least squares of ln E over ln V through every steady replicate rate (their scatter "
    "enters the residual), unresolved / not steady / zero rates left out and counted";

json steady_json(const SteadyState& s) {
  return {{"incubation_impacts", s.incubation_impacts},
          {"incubation_erodent_g", s.incubation_erodent_g},
          {"rate_mg_per_g", s.rate_mg_per_g},
          {"ci95_low", num(s.ci95_low)},
          {"ci95_high", num(s.ci95_high)},
          {"batches", s.batches},
          {"batch_size", s.batch_size},
          {"middle_third_mg_per_g", s.middle_third_mg_per_g},
          {"last_third_mg_per_g", s.last_third_mg_per_g},
          {"thirds_difference_bound_mg_per_g", s.thirds_difference_bound_mg_per_g},
          {"status", steady_status_name(s.status)},
          {"reason", s.reason.empty() ? json(nullptr) : json(s.reason)}};
}

// Where a profile lives: the case file and its two datasets (null if the tier has none).
json profile_ref(const std::string& id, std::size_t points, const char* along, const char* value) {
  if (points == 0) return nullptr;
  return {{"file", "cases/" + id + ".h5"},
          {"along", std::string("/profiles/") + along},
          {"value", std::string("/profiles/") + value},
          {"points", points}};
}

void write_table_h5(H5::Group& g, const RateTable& t, const std::vector<ExponentFit>& fits) {
  h5::write_vector(g, "angles_deg", t.angles_deg, "deg");
  h5::write_vector(g, "velocities_m_s", t.velocities_m_s, "m/s");
  h5::write_matrix(g, "erosion_rate_mg_per_g", t.values, t.angles_deg.size(), t.velocities_m_s.size(), "mg/g");
  H5::Group f = g.createGroup("velocity_exponent");
  std::vector<double> ang, N, lo, hi, dof, r2, pts, zero, nc, alone, any, k, pooled_ang, pooled_k;
  for (const auto& x : fits) {
    ang.push_back(x.angle_deg ? *x.angle_deg : NAN);
    N.push_back(x.N);
    lo.push_back(x.ci95_low);
    hi.push_back(x.ci95_high);
    dof.push_back(x.dof);
    r2.push_back(x.r2);
    pts.push_back(x.points);
    zero.push_back(x.left_out.zero_rate);
    nc.push_back(x.left_out.not_computed);
    alone.push_back(x.left_out.alone_at_angle);
    any.push_back(x.some_left_out() ? 1 : 0);
    k.push_back(x.angle_deg ? x.prefactors.at(0).prefactor_mg_per_g : NAN);
    if (!x.angle_deg)
      for (const auto& p : x.prefactors) {
        pooled_ang.push_back(p.angle_deg);
        pooled_k.push_back(p.prefactor_mg_per_g);
      }
  }
  h5::write_vector(f, "angle_deg", ang, "deg (NaN: fit over all angles)");
  h5::write_vector(f, "N", N, "1");
  h5::write_vector(f, "ci95_low", lo, "1");
  h5::write_vector(f, "ci95_high", hi, "1");
  h5::write_vector(f, "dof", dof, "count");
  h5::write_vector(f, "r2", r2, "1");
  h5::write_vector(f, "points", pts, "count");
  h5::write_vector(f, "left_out_zero_rate", zero, "count");
  h5::write_vector(f, "left_out_not_computed", nc, "count");
  h5::write_vector(f, "left_out_alone_at_angle", alone, "count");
  h5::write_vector(f, "some_left_out", any, "1 (1: some grid points were left out, 0: none)");
  h5::write_vector(f, "prefactor_mg_per_g_at_1_m_s", k, "mg/g at V = 1 m/s (k of E = k V^N, V in m/s; NaN: pooled fit)");
  h5::write_vector(f, "pooled_prefactor_angle_deg", pooled_ang, "deg");
  h5::write_vector(f, "pooled_prefactor_mg_per_g_at_1_m_s", pooled_k, "mg/g at V = 1 m/s (k per angle with the common N)");
}

json left_out_json(const LeftOut& l) {
  return {{"zero_rate", l.zero_rate},   {"not_computed", l.not_computed}, {"alone_at_angle", l.alone_at_angle},
          {"unresolved", l.unresolved}, {"not_steady", l.not_steady},     {"total", l.total()}};
}

}  // namespace

json table_json(const RateTable& t) {
  json rows = json::array();
  for (std::size_t ia = 0; ia < t.angles_deg.size(); ++ia) {
    json row = json::array();
    for (std::size_t iv = 0; iv < t.velocities_m_s.size(); ++iv) row.push_back(num(t.at(ia, iv)));
    rows.push_back(row);
  }
  return {{"angles_deg", t.angles_deg}, {"velocities_m_s", t.velocities_m_s}, {"values_mg_per_g", rows}};
}

json fits_json(const std::vector<ExponentFit>& fits) {
  json out = json::array();
  for (const auto& f : fits) {
    json k = json::array();
    for (const auto& p : f.prefactors)
      k.push_back({{"angle_deg", p.angle_deg}, {"prefactor_mg_per_g_at_1_m_s", num(p.prefactor_mg_per_g)}});
    const std::string caveat = fit_caveat(f.N, f.points, f.has_interval());
    out.push_back({{"angle_deg", f.angle_deg ? json(*f.angle_deg) : json(nullptr)},
                   {"N", f.N},
                   {"ci95_low", num(f.ci95_low)},
                   {"ci95_high", num(f.ci95_high)},
                   {"dof", f.dof},
                   {"r2", f.r2},
                   {"points", f.points},
                   {"points_left_out", left_out_json(f.left_out)},
                   {"some_left_out", f.some_left_out()},
                   {"prefactor_mg_per_g_at_1_m_s", f.angle_deg ? num(f.prefactors.at(0).prefactor_mg_per_g) : json(nullptr)},
                   {"prefactors", k},
                   {"caveat", caveat.empty() ? json(nullptr) : json(caveat)}});
  }
  return out;
}

// Grid point of each case (index into the table's values).
std::vector<std::size_t> grid_index(const SweepSpec& spec, const std::vector<SweepCase>& cases, RateTable& t) {
  std::map<long long, std::size_t> ai, vi;
  t.angles_deg.clear();
  t.velocities_m_s.clear();
  for (long long a : spec.angles_milli_deg) { ai[a] = t.angles_deg.size(); t.angles_deg.push_back(a / 1000.0); }
  for (long long v : spec.velocities_milli_m_s) { vi[v] = t.velocities_m_s.size(); t.velocities_m_s.push_back(v / 1000.0); }
  t.values.assign(t.angles_deg.size() * t.velocities_m_s.size(), NAN);
  std::vector<std::size_t> at;
  for (const auto& c : cases) at.push_back(ai[c.angle_milli_deg] * t.velocities_m_s.size() + vi[c.velocity_milli_m_s]);
  return at;
}

// The table of a rate per case: the mean over a grid point's replicates
// (NaN if any of them has no rate: the case list says why).
RateTable build_table(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                      const std::vector<double>& rates) {
  RateTable t;
  const std::vector<std::size_t> at = grid_index(spec, cases, t);
  std::vector<double> sum(t.values.size(), 0.0);
  std::vector<int> count(t.values.size(), 0);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    sum[at[i]] += rates[i];
    ++count[at[i]];
  }
  for (std::size_t k = 0; k < t.values.size(); ++k)
    if (count[k] > 0) t.values[k] = sum[k] / count[k];  // a NaN among them stays NaN
  return t;
}

// Every case's rate as a sample of its grid point (replicates stay apart).
std::vector<RateSample> case_samples(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                                     const std::vector<double>& rates, const std::vector<Usable>& use) {
  std::map<long long, std::size_t> ai;
  for (long long a : spec.angles_milli_deg) ai.emplace(a, ai.size());
  std::vector<RateSample> out;
  for (std::size_t i = 0; i < cases.size(); ++i)
    out.push_back({ai[cases[i].angle_milli_deg], cases[i].spec.velocity_m_s, rates[i], use[i]});
  return out;
}

json rows_json(const RateTable& t, const std::vector<json>& cells) {
  json rows = json::array();
  for (std::size_t ia = 0; ia < t.angles_deg.size(); ++ia) {
    json row = json::array();
    for (std::size_t iv = 0; iv < t.velocities_m_s.size(); ++iv) row.push_back(cells[ia * t.velocities_m_s.size() + iv]);
    rows.push_back(row);
  }
  return rows;
}

// The steady-state table: per grid point the mean over replicates with its
// interval, the replicates' statuses and incubation; N from every steady replicate.
struct SteadyTable {
  RateTable mean, low, high, incubation_impacts, incubation_g;
  std::vector<int> replicates;
  std::vector<std::string> status;
  std::vector<ExponentFit> fits;
};

SteadyTable build_steady_table(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                               const std::vector<std::optional<SteadyState>>& steady) {
  SteadyTable st;
  const std::vector<std::size_t> at = grid_index(spec, cases, st.mean);
  st.low = st.high = st.incubation_impacts = st.incubation_g = st.mean;
  const std::size_t cells = st.mean.values.size();
  std::vector<std::vector<double>> rates(cells), inc(cells), inc_g(cells);
  std::vector<std::map<std::string, int>> statuses(cells);
  std::vector<double> case_rate(cases.size(), NAN);
  std::vector<Usable> use(cases.size(), Usable::not_computed);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!steady[i]) {
      ++statuses[at[i]]["no measure"];
      continue;
    }
    const SteadyState& s = *steady[i];
    rates[at[i]].push_back(s.rate_mg_per_g);
    inc[at[i]].push_back(s.incubation_impacts);
    inc_g[at[i]].push_back(s.incubation_erodent_g);
    ++statuses[at[i]][steady_status_name(s.status)];
    case_rate[i] = s.rate_mg_per_g;
    use[i] = s.status == SteadyStatus::unresolved   ? Usable::unresolved
             : s.status == SteadyStatus::not_steady ? Usable::not_steady
                                                    : usable_rate(s.rate_mg_per_g);
  }
  st.replicates.assign(cells, 0);
  st.status.assign(cells, "");
  for (std::size_t k = 0; k < cells; ++k) {
    const ReplicateMean m = replicate_mean(rates[k]);
    st.mean.values[k] = m.mean;
    st.low.values[k] = m.ci95_low;
    st.high.values[k] = m.ci95_high;
    st.incubation_impacts.values[k] = replicate_mean(inc[k]).mean;
    st.incubation_g.values[k] = replicate_mean(inc_g[k]).mean;
    st.replicates[k] = m.replicates;
    for (const auto& [name, n] : statuses[k])
      st.status[k] += (st.status[k].empty() ? "" : ", ") + std::to_string(n) + " " + name;
  }
  st.fits = fit_samples(st.mean.angles_deg, case_samples(spec, cases, case_rate, use));
  return st;
}

// Multi-fidelity: the cheap tier at every grid point, the expensive table
// where it ran, the correction between them (sweeps/multi_fidelity.hpp).
// The case's steady state, and the same measure on its first 10, 15, ... impacts.
json steady_with_counts(const SteadyState& s, const CaseResult& r, RemovedMass removed) {
  json j = steady_json(s);
  const double quantum = std::isfinite(r.loss_quantum_kg) ? r.loss_quantum_kg * 1e6 : 0.0;
  const SteadyByCount b = steady_by_count(removed_mass_mg(r, removed), r.impacting_mass_per_impact_kg * 1e3, quantum);
  json rows = json::array();
  for (std::size_t i = 0; i < b.impacts.size(); ++i)
    rows.push_back({{"impacts", b.impacts[i]}, {"rate_mg_per_g", b.states[i].rate_mg_per_g},
                    {"ci95_low", num(b.states[i].ci95_low)}, {"ci95_high", num(b.states[i].ci95_high)},
                    {"status", steady_status_name(b.states[i].status)}});
  j["by_impact_count"] = rows;
  j["settled_at_impacts"] = b.settled_at > 0 ? json(b.settled_at) : json(nullptr);
  return j;
}

json multi_fidelity_json(const SweepSpec& spec, const std::vector<SweepCase>& cases, const RateTable& expensive,
                         RateTable& corrected, RateTable& low, RateTable& high) {
  const MultiFidelity& mf = spec.multi_fidelity;
  std::vector<FidelityPoint> grid;
  Observer never;
  for (std::size_t ia = 0; ia < expensive.angles_deg.size(); ++ia)
    for (std::size_t iv = 0; iv < expensive.velocities_m_s.size(); ++iv) {
      CaseSpec cs = cases.front().spec;
      cs.angle_deg = expensive.angles_deg[ia];
      cs.velocity_m_s = expensive.velocities_m_s[iv];
      cs.model.tier = mf.cheap;
      cs.model.ode = OdeParams{};
      grid.push_back({cs.angle_deg, cs.velocity_m_s, erosion_rate_mg_per_g(run_case(cs, never), spec.rate.removed),
                      expensive.at(ia, iv)});
    }
  const Correction c = fit_correction(grid);
  corrected = low = high = expensive;
  json cheap_rows = json::array(), rows = json::array(), lo = json::array(), hi = json::array(), exp_rows = json::array();
  const std::size_t nv = expensive.velocities_m_s.size();
  for (std::size_t ia = 0; ia < expensive.angles_deg.size(); ++ia) {
    json a = json::array(), b = json::array(), l = json::array(), h = json::array(), e = json::array();
    for (std::size_t iv = 0; iv < nv; ++iv) {
      const std::size_t k = ia * nv + iv;
      a.push_back(num(grid[k].cheap_mg_per_g));
      e.push_back(num(grid[k].expensive_mg_per_g));
      corrected.values[k] = c.fitted ? c.corrected[k] : NAN;
      low.values[k] = c.fitted ? c.low[k] : NAN;
      high.values[k] = c.fitted ? c.high[k] : NAN;
      b.push_back(num(corrected.values[k]));
      l.push_back(num(low.values[k]));
      h.push_back(num(high.values[k]));
    }
    cheap_rows.push_back(a);
    exp_rows.push_back(e);
    rows.push_back(b);
    lo.push_back(l);
    hi.push_back(h);
  }
  json coeffs = json::array(), loo = json::array(), points = json::array();
  const char* names[3] = {"c0", "c1_per_deg", "c2"};
  if (c.fitted)
    for (int k = 0; k < 3; ++k)
      coeffs.push_back({{"name", names[k]}, {"value", c.c[k]}, {"ci95_low", num(c.ci95_low[k])},
                        {"ci95_high", num(c.ci95_high[k])}});
  for (const auto& x : c.loo)
    loo.push_back({{"angle_deg", x.angle_deg}, {"velocity_m_s", x.velocity_m_s}, {"measured_mg_per_g", x.measured_mg_per_g},
                   {"predicted_without_it_mg_per_g", num(x.predicted_mg_per_g)}, {"ln_error", num(x.ln_error)}});
  for (const auto& [a, v] : mf.points) points.push_back({{"angle_deg", a / 1000.0}, {"velocity_m_s", v / 1000.0}});
  return {{"cheap_tier", tier_name(mf.cheap)},
          {"expensive_tier", tier_name(spec.model.tier)},
          {"expensive_points", points},
          {"correction", "log-linear: ln(E_expensive / E_cheap) = c0 + c1 angle_deg + c2 ln V, least squares"},
          {"fitted", c.fitted},
          {"why_not", c.fitted ? json(nullptr) : json(c.why_not)},
          {"coefficients", coeffs},
          {"points_used", c.points},
          {"dof", c.dof},
          {"rms_ln_residual", c.fitted ? num(c.rms_ln_residual) : json(nullptr)},
          {"left_out", c.left_out},
          {"leave_one_out", loo},
          {"angles_deg", expensive.angles_deg},
          {"velocities_m_s", expensive.velocities_m_s},
          {"cheap_mg_per_g", cheap_rows},
          {"expensive_mg_per_g", exp_rows},
          {"corrected_mg_per_g", rows},
          {"ci95_low", lo},
          {"ci95_high", hi}};
}

json steady_table_json(const SteadyTable& st) {
  auto cells = [](const RateTable& t) {
    std::vector<json> c;
    for (double x : t.values) c.push_back(num(x));
    return c;
  };
  std::vector<json> reps(st.replicates.begin(), st.replicates.end()), status(st.status.begin(), st.status.end());
  return {{"rule", kSteadyRule},
          {"angles_deg", st.mean.angles_deg},
          {"velocities_m_s", st.mean.velocities_m_s},
          {"rate_mg_per_g", rows_json(st.mean, cells(st.mean))},
          {"ci95_low", rows_json(st.mean, cells(st.low))},
          {"ci95_high", rows_json(st.mean, cells(st.high))},
          {"replicates", rows_json(st.mean, reps)},
          {"status", rows_json(st.mean, status)},
          {"incubation_impacts", rows_json(st.mean, cells(st.incubation_impacts))},
          {"incubation_erodent_g", rows_json(st.mean, cells(st.incubation_g))},
          {"velocity_exponent", fits_json(st.fits)}};
}

json write_results(const std::string& dir, const SweepSpec& spec, const std::vector<SweepCase>& cases,
                   const std::vector<StoredCase>& stored, const std::string& code_version,
                   const std::vector<std::string>& not_run) {
  std::vector<double> rates;
  std::vector<std::optional<SteadyState>> steady(cases.size());
  json jcases = json::array();
  std::map<std::string, int> case_versions;  // the builds that ran the cases: a mix is said, not hidden
  int ok = 0, failed = 0, unstable = 0, warned = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseResult& r = stored[i].result;
    const double rate = erosion_rate_mg_per_g(r, spec.rate.removed);
    rates.push_back(rate);
    if (spec.rate.steady_state) steady[i] = case_steady_state(r, spec.rate.removed);
    (r.status == CaseStatus::ok ? ok : r.status == CaseStatus::failed ? failed : unstable)++;
    const std::vector<std::string> warnings = case_warnings(r);
    if (!warnings.empty()) ++warned;
    json loss = json::array(), impacts = json::array(), detached = json::array();
    for (double kg : r.cumulative_mass_loss_kg) loss.push_back(kg * 1e6);
    for (double kg : r.cumulative_detached_mass_kg) detached.push_back(kg * 1e6);
    for (const auto& im : r.impacts)
      impacts.push_back({{"contact_start_s", num(im.contact_start_s)},
                         {"contact_duration_s", num(im.contact_duration_s)},
                         {"peak_force_n", num(im.peak_force_n)},
                         {"rebound_speed_m_s", num(im.rebound_speed_m_s)},
                         {"rebound_angle_deg", num(im.rebound_angle_deg)},
                         {"crater_depth_m", num(im.crater_depth_m)},
                         {"crater_length_m", num(im.crater_length_m)},
                         {"max_indentation_m", num(im.max_indentation_m)},
                         {"mass_loss_mg", im.mass_loss_kg * 1e6},
                         {"fragments", im.fragments}});
    // Wall time per phase of the step: discretised tiers, from files that have it.
    json phases = nullptr;
    if (r.particles + r.elements > 0 && std::isfinite(r.phase_times.seconds[0])) {
      phases = json::object();
      for (std::size_t k = 0; k < kLoopPhaseNames.size(); ++k) phases[kLoopPhaseNames[k]] = r.phase_times.seconds[k];
    }
    const std::string& ran_by = stored[i].code_version.empty() ? code_version : stored[i].code_version;
    ++case_versions[ran_by];
    jcases.push_back({{"id", cases[i].spec.id},
                      {"param_hash", cases[i].param_hash},
                      {"code_version", ran_by},
                      {"angle_deg", cases[i].spec.angle_deg},
                      {"velocity_m_s", cases[i].spec.velocity_m_s},
                      {"tier", tier_name(cases[i].spec.model.tier)},
                      {"status", status_name(r.status)},
                      {"replicate", cases[i].replicate},
                      {"seed", cases[i].spec.impacts.random() ? json(cases[i].spec.impacts.seed) : json(nullptr)},
                      {"erosion_rate_mg_per_g", num(rate)},
                      {"removed_mass_mg", removed_mass_mg(r, spec.rate.removed)},
                      {"loss_quantum_mg", num(r.loss_quantum_kg * 1e6)},
                      {"steady_state", steady[i] ? steady_with_counts(*steady[i], r, spec.rate.removed) : json(nullptr)},
                      {"cumulative_mass_loss_mg", loss},
                      {"impacting_mass_per_impact_g", r.impacting_mass_per_impact_kg * 1e3},
                      {"crater_depth_m", num(r.crater_depth_m)},
                      {"lip_height_m", num(r.lip_height_m)},
                      {"pile_up_volume_m3", num(r.pile_up_volume_m3)},
                      {"crater_volume_m3", num(r.crater_volume_m3)},
                      {"plastic_volume_m3", num(r.plastic_volume_m3)},
                      {"wall_time_s", r.wall_time_s},
                      {"steps", r.steps},
                      {"phase_time_s", phases},
                      {"impacts", impacts},
                      {"diagnostics", r.diagnostics},
                      {"warnings", warnings},
                      {"failed_mass_mg", loss},
                      {"detached_mass_mg", detached},
                      {"energy_balance_error", num(r.energy_balance_error)},
                      {"energy_transfer_error", num(r.energy_transfer_error)},
                      {"hourglass_energy_ratio", num(r.hourglass_energy_ratio)},
                      {"model_size", {{"particles", r.particles}, {"elements", r.elements}, {"steps", r.steps},
                                      {"spacing_m", num(r.scene.spacing_m)},
                                      {"zone_half_width_x_m", num(r.scene.zone_half_width_x_m)},
                                      {"zone_half_width_y_m", num(r.scene.zone_half_width_y_m)},
                                      {"zone_depth_m", num(r.scene.zone_depth_m)},
                                      {"block_half_width_m", num(r.scene.block_half_width_m)},
                                      {"block_depth_m", num(r.scene.block_depth_m)}}},
                      {"crater_profile", profile_ref(cases[i].spec.id, r.crater_profile_x_m.size(), "crater_x_m", "crater_z_m")},
                      {"residual_stress_profile", profile_ref(cases[i].spec.id, r.residual_depth_m.size(), "residual_depth_m", "residual_sigma_x_pa")},
                      {"case_file", "cases/" + cases[i].spec.id + ".h5"}});
  }
  const RateTable table = build_table(spec, cases, rates);
  std::vector<Usable> use;
  for (double e : rates) use.push_back(usable_rate(e));
  const std::vector<ExponentFit> fits = fit_samples(table.angles_deg, case_samples(spec, cases, rates, use));
  std::optional<SteadyTable> steady_table;
  if (spec.rate.steady_state) steady_table = build_steady_table(spec, cases, steady);
  json multi = nullptr;
  RateTable mf_corrected, mf_low, mf_high;
  if (spec.multi_fidelity.on) multi = multi_fidelity_json(spec, cases, table, mf_corrected, mf_low, mf_high);

  // Closed-form models beside the chosen tier, evaluated at the same points.
  json comparison = json::object();
  std::vector<std::pair<Tier, std::pair<RateTable, std::vector<ExponentFit>>>> comp;
  for (Tier t : spec.output.compare_tiers) {
    std::vector<double> crates;
    Observer never;
    for (const auto& c : cases) {
      CaseSpec cs = c.spec;
      cs.model.tier = t;
      crates.push_back(erosion_rate_mg_per_g(run_case(cs, never)));
    }
    RateTable ct = build_table(spec, cases, crates);
    auto cf = fit_table(ct);
    comparison[tier_name(t)] = {{"erosion_rate_table", table_json(ct)},
                                {"velocity_exponent", fits_json(cf)},
                                {"mass_loss_measure", mass_loss_measure(t, spec.rate.removed)}};
    comp.push_back({t, {ct, cf}});
  }

  json summary = {{"format", "erosion-summary/1"},
                  {"name", spec.name},
                  {"code_version", code_version},
                  {"case_code_versions", case_versions},
                  {"tier", tier_name(spec.model.tier)},
                  {"mass_loss_measure", mass_loss_measure(spec.model.tier, spec.rate.removed)},
                  {"replicates", spec.replicates},
                  {"spec", spec.resolved},
                  {"counts", {{"cases", cases.size()}, {"ok", ok}, {"failed", failed}, {"unstable", unstable},
                              {"with_warnings", warned}}},
                  {"cases", jcases},
                  {"erosion_rate_table", table_json(table)},
                  {"velocity_exponent", fits_json(fits)},
                  {"comparison", comparison},
                  {"steady_state", steady_table ? steady_table_json(*steady_table) : json(nullptr)},
                  {"multi_fidelity", multi}};
  if (!not_run.empty()) {  // a partial reduce: said in the counts and by name
    summary["counts"]["not_run"] = not_run.size();
    summary["not_run_cases"] = not_run;
  }

  if (!spec.checks.empty()) {
    std::string report;
    evaluate_checks(spec.checks, summary, report);
  }
  const fs::path out(dir);
  atomic_write(out / "results.h5", [&](const fs::path& p) {
    H5::H5File file(p.string(), H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    h5::write_attr(root, "format", std::string("erosion-results/1"));
    h5::write_attr(root, "name", spec.name);
    h5::write_attr(root, "code_version", code_version);
    h5::write_attr(root, "tier", std::string(tier_name(spec.model.tier)));
    h5::write_attr(root, "mass_loss_measure", mass_loss_measure(spec.model.tier, spec.rate.removed));
    h5::write_attr(root, "spec_json", spec.resolved.dump());
    H5::Group gc = root.createGroup("cases");
    for (std::size_t i = 0; i < cases.size(); ++i) {
      H5::Group g = gc.createGroup(cases[i].spec.id);
      write_case_group(g, cases[i], stored[i].result,
                       stored[i].code_version.empty() ? code_version : stored[i].code_version);
      h5::write_attr(g, "erosion_rate_mg_per_g", rates[i]);
      h5::write_attr(g, "replicate", static_cast<long long>(cases[i].replicate));
      h5::write_vector(g, "cumulative_removed_mass_mg", removed_mass_mg(stored[i].result, spec.rate.removed), "mg");
      if (steady[i]) {
        const SteadyState& st = *steady[i];
        H5::Group sg = g.createGroup("steady_state");
        h5::write_attr(sg, "status", std::string(steady_status_name(st.status)));
        h5::write_attr(sg, "reason", st.reason);
        h5::write_attr(sg, "incubation_impacts", static_cast<long long>(st.incubation_impacts));
        h5::write_attr(sg, "incubation_erodent_g", st.incubation_erodent_g);
        h5::write_attr(sg, "rate_mg_per_g", st.rate_mg_per_g);
        h5::write_attr(sg, "ci95_low_mg_per_g", st.ci95_low);
        h5::write_attr(sg, "ci95_high_mg_per_g", st.ci95_high);
      }
    }
    H5::Group gt = root.createGroup("table");
    write_table_h5(gt, table, fits);
    if (steady_table) {
      H5::Group gs = root.createGroup("steady_state");
      h5::write_attr(gs, "rule", std::string(kSteadyRule));
      const SteadyTable& st = *steady_table;
      const std::size_t na = st.mean.angles_deg.size(), nv = st.mean.velocities_m_s.size();
      write_table_h5(gs, st.mean, st.fits);
      h5::write_matrix(gs, "ci95_low_mg_per_g", st.low.values, na, nv, "mg/g");
      h5::write_matrix(gs, "ci95_high_mg_per_g", st.high.values, na, nv, "mg/g");
      h5::write_matrix(gs, "incubation_impacts", st.incubation_impacts.values, na, nv, "impacts (mean over replicates)");
      h5::write_matrix(gs, "incubation_erodent_g", st.incubation_g.values, na, nv, "g (mean over replicates)");
      std::vector<double> reps(st.replicates.begin(), st.replicates.end());
      h5::write_matrix(gs, "replicates", reps, na, nv, "count (replicates with a steady-state measure)");
    }
    if (spec.multi_fidelity.on) {
      H5::Group gm = root.createGroup("multi_fidelity");
      const std::size_t na = table.angles_deg.size(), nv = table.velocities_m_s.size();
      h5::write_attr(gm, "cheap_tier", std::string(tier_name(spec.multi_fidelity.cheap)));
      h5::write_matrix(gm, "corrected_mg_per_g", mf_corrected.values, na, nv, "mg/g");
      h5::write_matrix(gm, "ci95_low_mg_per_g", mf_low.values, na, nv, "mg/g (95 % prediction interval)");
      h5::write_matrix(gm, "ci95_high_mg_per_g", mf_high.values, na, nv, "mg/g (95 % prediction interval)");
    }
    H5::Group gcomp = root.createGroup("comparison");
    for (auto& [t, tf] : comp) {
      H5::Group g = gcomp.createGroup(tier_name(t));
      write_table_h5(g, tf.first, tf.second);
    }
  });
  atomic_write(out / "summary.json", [&](const fs::path& p) {
    std::ofstream f(p);
    f << summary.dump(2) << "\n";
    if (!f) throw std::runtime_error("cannot write " + p.string());
  });
  return summary;
}

}  // namespace erosion
