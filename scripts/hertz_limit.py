#!/usr/bin/python3
"""The continuum limit of the Hertz verification problem, from two methods.

Runs the Hertz impact of cases/verify/ (rigid 500 um steel sphere, 20 m/s,
elastic Ti-6Al-4V, graded block 25a wide and deep, bottom held) at three
resolutions on the fe tier and three on the sph-fe tier, fits each series
with f(s) = f_inf + C s^p through its three points (s = spacing / a), and
prints every run's error against quasi-static Hertz and against the fe
tier's limit. Two discretisations that converge to the same limit locate
the answer of the continuum problem, so the error of a run against it is
the discretisation error; its distance from Hertz is what the
quasi-static formula leaves out of this dynamic, finite-block problem.

  scripts/hertz-limit [-o DIR]     (about 3 minutes on one core)
"""
import argparse
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONTACT_RADIUS_M = 39.4e-6
SERIES = {
    "fe": ["fe-hertz", "fe-hertz-fine", "fe-hertz-finest"],
    "sph-fe": ["sph-fe-hertz-coarse", "sph-fe-hertz", "sph-fe-hertz-fine"],
}
QUANTITIES = [("peak_force_n", "peak force (N)", 1.0), ("max_indentation_m", "max indentation (um)", 1e6),
              ("contact_duration_s", "contact time (us)", 1e6)]


def three_point_limit(s, f):
    """f_inf, C, p of f = f_inf + C s^p through three points (s falling), or None
    when the three points do not fit a converging power (differences change sign or grow)."""
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if d1 == 0 or d2 == 0 or (d1 > 0) != (d2 > 0):
        return None
    ratio = d1 / d2

    def g(p):
        return (s[0] ** p - s[1] ** p) / (s[1] ** p - s[2] ** p) - ratio

    lo, hi = 0.05, 8.0
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(200):  # bisection: g rises with p
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    p = 0.5 * (lo + hi)
    c = d1 / (s[0] ** p - s[1] ** p)
    return f[2] - c * s[2] ** p, c, p


def hertz_reference(spec):
    return {c["quantity"]: c["reference"] for c in spec.get("checks", [])}


def run(name, out, binary):
    spec_path = os.path.join(ROOT, "cases", "verify", name + ".json")
    dest = os.path.join(out, name)
    if not os.path.exists(os.path.join(dest, "summary.json")):
        rc = subprocess.call([binary, "run", spec_path, "-o", dest, "-j", "1", "-q", "--no-plots"])
        if rc not in (0, 1):  # 1: a check failed, still a result to read
            sys.exit(f"hertz-limit: {name} exited with {rc}")
    spec = json.load(open(spec_path))
    case = json.load(open(os.path.join(dest, "summary.json")))["cases"][0]
    if case["status"] != "ok":
        sys.exit(f"hertz-limit: {name} ended {case['status']}: {case['diagnostics']}")
    return spec, case


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--out", default=os.path.join(ROOT, "verify-out", "hertz-limit"))
    ap.add_argument("--bin", default=os.path.join(os.environ.get("EROSION_BUILD_DIR", os.path.join(ROOT, "build")),
                                                 "sweeps", "erosion"))
    args = ap.parse_args()
    rows, limits, hertz = [], {}, None
    for tier, names in SERIES.items():
        s, values = [], {q: [] for q, _, _ in QUANTITIES}
        for name in names:
            spec, case = run(name, args.out, args.bin)
            hertz = hertz_reference(spec)
            spacing = spec["model"]["params"]["spacing_m"]
            s.append(spacing / CONTACT_RADIUS_M)
            impact = case["impacts"][0]
            for q, _, _ in QUANTITIES:
                values[q].append(impact[q])
            rows.append((tier, name, CONTACT_RADIUS_M / spacing, impact, case["wall_time_s"]))
        for q, _, _ in QUANTITIES:
            limits[(tier, q)] = three_point_limit(s, values[q])

    print("Continuum limit, f = f_inf + C (spacing/a)^p through each tier's three runs:")
    print("| tier | quantity | Hertz | limit | limit vs Hertz | order p |")
    print("|---|---|---|---|---|---|")
    for (tier, q), fit in limits.items():
        label, scale = next((l, k) for qq, l, k in QUANTITIES if qq == q)
        if fit is None:
            print(f"| {tier} | {label} | {hertz[q] * scale:.4g} | no convergent fit | — | — |")
        else:
            lim, _, p = fit
            print(f"| {tier} | {label} | {hertz[q] * scale:.4g} | {lim * scale:.4g} | "
                  f"{100 * (lim / hertz[q] - 1):+.2f} % | {p:.2f} |")
    print()
    print("Each run against Hertz and against the fe tier's limit:")
    print("| run | a/spacing | quantity | value | vs Hertz | vs fe limit | wall (s) |")
    print("|---|---|---|---|---|---|---|")
    for tier, name, a_over, impact, wall in rows:
        for q, label, scale in QUANTITIES:
            fit = limits[("fe", q)]
            vs_limit = f"{100 * (impact[q] / fit[0] - 1):+.2f} %" if fit else "—"
            print(f"| {name} | {a_over:.0f} | {label} | {impact[q] * scale:.4g} | "
                  f"{100 * (impact[q] / hertz[q] - 1):+.2f} % | {vs_limit} | {wall:.0f} |")


if __name__ == "__main__":
    main()
