#pragma once
// The steady-state erosion rate of one case: impacts spread over a patch
// first remove little or nothing (incubation: the surface hardens and its
// damage builds up), then lose mass at a steady rate (Hutchings, Wear 70,
// 1981; ASTM G76 reads the rate from the linear part of the cumulative
// curve). From the cumulative removed mass after each impact:
//
//   incubation  k, the join of a continuous two-segment least-squares fit of
//               the cumulative mass against the impact count (Hudson, JASA 61,
//               1966: two-phase regression, join searched over every impact
//               that leaves at least kMinSteadyImpacts after it and after
//               which the slope is higher: a falling rate is no incubation);
//   rate        the mean removed mass per impact after k, over the erodent
//               mass of one impact [mg/g]; its 95 % interval from batch means
//               (Schmeiser, Oper. Res. 30, 1982): the steady increments in up
//               to 10 consecutive batches, the last b x m of them (m = floor
//               of steady impacts / b), t on b - 1 degrees of freedom, so
//               that a short-range correlation between impacts (a weakened
//               lip lost at the next) does not narrow the interval;
//   status      unresolved: one particle's mass is more than 5 % of the
//               steady loss per impact (or nothing is lost); not steady: the
//               mean loss per impact over the last third of the impacts
//               differs from the middle third's by more than the 95 %
//               two-sided bound of their difference (Welch, each third's
//               increments as independent); steady otherwise.
#include <string>
#include <vector>

namespace erosion {

constexpr int kMinSteadyImpacts = 6;             // after the incubation
constexpr double kUnresolvedParticleShare = 0.05;  // particle mass / steady loss per impact
constexpr int kMaxBatches = 10;

enum class SteadyStatus { steady, not_steady, unresolved };
const char* steady_status_name(SteadyStatus s);  // "steady", "not steady", "unresolved"

struct SteadyState {
  int impacts = 0;
  int incubation_impacts = 0;     // k: impacts before the steady segment
  double incubation_erodent_g = 0;  // k x the erodent mass of one impact
  double rate_mg_per_g = 0;
  double ci95_low = 0, ci95_high = 0;  // NaN with fewer than 2 batches
  int batches = 0, batch_size = 0;
  double middle_third_mg_per_g = 0, last_third_mg_per_g = 0;  // mean loss per impact / erodent mass
  double thirds_difference_bound_mg_per_g = 0;                 // 95 % bound of their difference
  SteadyStatus status = SteadyStatus::unresolved;
  std::string reason;  // why not steady / unresolved; empty when steady
};

// cumulative_mg: removed mass after impacts 1..n (n >= kMinSteadyImpacts);
// erodent_g: the mass of one sphere; particle_mg: the mass of the largest
// particle or element the measure counts (the resolution of one loss).
SteadyState steady_state(const std::vector<double>& cumulative_mg, double erodent_g, double particle_mg);

// The measure on the first n impacts, n = 10, 15, ... up to all of them (and
// all), and the count from which it stays inside the final 95 % interval:
// how many impacts the rate needed (0 if it never settles before the last).
struct SteadyByCount {
  std::vector<int> impacts;
  std::vector<SteadyState> states;
  int settled_at = 0;
};
SteadyByCount steady_by_count(const std::vector<double>& cumulative_mg, double erodent_g, double particle_mg,
                              int step = 5);

// Mean over replicates with its two-sided 95 % t interval (k - 1 degrees of
// freedom; NaN bounds with one replicate).
struct ReplicateMean {
  int replicates = 0;
  double mean = 0, ci95_low = 0, ci95_high = 0, std_dev = 0;
};
ReplicateMean replicate_mean(const std::vector<double>& values);

}  // namespace erosion
