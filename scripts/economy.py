#!/usr/bin/python3
"""The price of each modelling economy of the scene builder, in one table.

Usage: economy.py SPEC -o DIR [-j N] [--only NAME]... [--dry-run]

SPEC (e.g. studies/economy-ti64.json) names a base study spec (target,
erodent, impacts), a grid of points, the model of the default run (tier and
params, e.g. the quick preset) and a list of economies. Each economy gives
"without": the params that switch it off (a full model instead of the half,
a near-uniform mesh instead of the graded one, ...), or "with": the params of
an economy beyond the default (a smaller block), whose run is then priced
against the default run as the complete model. The tool writes one sweep
spec for the default run and one per economy under DIR/specs/, runs each with
`erosion run` into DIR/runs/<name>/ (a rerun skips finished cases), and
compares, point by point, the run without the economy (the more complete
model, taken as the better answer) with the default run:
  cost      wall time, particles, elements and steps of both; saved = the
            ratio of the wall times
  answer    relative change of the erosion rate, the crater depth and the
            residual sigma_x (at the surface point of the profile and its
            minimum), each against its tolerance in the spec
With "scatter": {"speed_change": d} the default model is also run at
(1 - d) and (1 + d) x each point's speed: the largest relative change of each
measure under that small change is its scatter at the point (the physical
change, about N x d for the rate, is part of it), the size below which a
change cannot be told from the noise of the measure at this resolution.
An economy whose change exceeds a tolerance and the scatter at any point is
marked "exceeds: switch off by default"; one whose change exceeds a tolerance
but not the scatter is "not resolved" (kept: the measure cannot tell).
Writes DIR/economy.json, DIR/economy.md and
DIR/economy.png (cost saved against the largest change, one marker per
economy and point).
Exit: 0 done, 2 bad spec or options, 3 the engine could not run, 130 interrupted.
"""
import argparse
import math
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402,F401

import report_header as rh  # noqa: E402
import study_runs as sr  # noqa: E402

QUANTITIES = ("erosion_rate", "crater_depth", "residual_sigma_x")
MEASURES = ("erosion_rate", "crater_depth", "residual_sigma_x_top", "residual_sigma_x_min")
DEFAULT_NAME = "default"
SCATTER_NAME = "scatter"


# ------------------------------------------------------------------ the spec

def read_economy_spec(path):
    spec = sr.read_json(path, "economy spec")
    if not isinstance(spec, dict):
        raise sr.SpecError(f"{path}: must be a JSON object")
    sr.reject_unknown(spec, {"name", "description", "base", "grid", "model", "tolerances", "scatter", "economies"}, "")
    name = sr.field(spec, "name", "", "string")
    base_path, base = sr.load_base(path, spec)
    grid = sr.field(spec, "grid", "", "object")
    sr.reject_unknown(grid, {"angle_deg", "velocity_m_s"}, "/grid")
    points = [(a, v) for a in sr.positive_list(grid, "angle_deg", "/grid")
              for v in sr.positive_list(grid, "velocity_m_s", "/grid")]
    model = sr.field(spec, "model", "", "object")
    sr.reject_unknown(model, {"tier", "params"}, "/model")
    tier = sr.field(model, "tier", "/model", "string")
    if tier not in ("fe", "sph-fe"):
        raise sr.SpecError(f"/model/tier: must be fe or sph-fe, whose scenes the scene builder plans (got {tier!r})")
    params = sr.field(model, "params", "/model", "object", required=False, default={})
    tol = sr.field(spec, "tolerances", "", "object")
    sr.reject_unknown(tol, set(QUANTITIES), "/tolerances")
    for q in QUANTITIES:
        sr.field(tol, q, "/tolerances", "positive")
    speed_change = None
    if "scatter" in spec:
        sc = sr.field(spec, "scatter", "", "object")
        sr.reject_unknown(sc, {"speed_change"}, "/scatter")
        speed_change = sr.field(sc, "speed_change", "/scatter", "positive")
        if speed_change >= 0.2:
            raise sr.SpecError(f"/scatter/speed_change: must be below 0.2 (a small change; got {speed_change})")
    economies = []
    names = {DEFAULT_NAME, SCATTER_NAME}
    for i, e in enumerate(sr.field(spec, "economies", "", "list")):
        where = f"/economies/{i}"
        if not isinstance(e, dict):
            raise sr.SpecError(f"{where}: must be an object")
        sr.reject_unknown(e, {"name", "economy", "with", "without", "note"}, where)
        n = sr.field(e, "name", where, "string")
        if not n.replace("-", "").isalnum():
            raise sr.SpecError(f"{where}/name: letters, digits and '-' only (it names a folder; got {n!r})")
        if n in names:
            raise sr.SpecError(f"{where}/name: {n!r} is used twice (or is the default run's name)")
        names.add(n)
        if "with" in e:  # an economy beyond the default: its run against the default run
            with_ = sr.field(e, "with", where, "object")
            if not with_:
                raise sr.SpecError(f"{where}/with: must change at least one param")
            if e.get("without"):
                raise sr.SpecError(f"{where}/without: an economy given by 'with' is priced against the default run; "
                                   "leave 'without' out")
            without = {}
        else:
            with_ = {}
            without = sr.field(e, "without", where, "object")
            if not without:
                raise sr.SpecError(f"{where}/without: must change at least one param")
        economies.append({"name": n, "economy": sr.field(e, "economy", where, "string"),
                          "with": with_, "without": without, "note": e.get("note", "")})
    return {"name": name, "path": rh.repo_path(path), "base_path": rh.repo_path(base_path), "base": base,
            "points": points, "tier": tier, "params": params, "tolerances": tol, "speed_change": speed_change,
            "economies": economies}


def runs(spec):
    """(name, params) of the default run and of each run without an economy (or with it, for a 'with' economy)."""
    out = [(DEFAULT_NAME, dict(spec["params"]))]
    for e in spec["economies"]:
        out.append((e["name"], {**spec["params"], **(e["with"] or e["without"])}))
    return out


def scatter_speeds(spec, v):
    d = spec["speed_change"]
    return (round(v * (1 - d), 9), round(v * (1 + d), 9))


def write_specs(spec, out_dir):
    grid = {"angle_deg": sorted({a for a, _ in spec["points"]}),
            "velocity_m_s": sorted({v for _, v in spec["points"]})}
    paths = {}
    for name, params in runs(spec):
        s = sr.study_spec(spec["base"], f"{spec['name']}-{name}",
                          f"Generated by scripts/economy from {spec['path']}: {name} run.", grid, spec["tier"], params)
        paths[name] = sr.write_json(Path(out_dir) / "specs" / f"{name}.json", s)
    if spec["speed_change"]:
        g = {"angle_deg": grid["angle_deg"],
             "velocity_m_s": sorted({u for v in grid["velocity_m_s"] for u in scatter_speeds(spec, v)})}
        s = sr.study_spec(spec["base"], f"{spec['name']}-{SCATTER_NAME}",
                          f"Generated by scripts/economy from {spec['path']}: the default model at "
                          f"(1 -/+ {spec['speed_change']:g}) x each speed, for the scatter of the measures.",
                          g, spec["tier"], dict(spec["params"]))
        paths[SCATTER_NAME] = sr.write_json(Path(out_dir) / "specs" / f"{SCATTER_NAME}.json", s)
    return paths


# --------------------------------------------------------------- the answers

def residual_measures(run_dir, case):
    """sigma_x at the shallowest point of the residual profile and its minimum (Pa), from the case file."""
    prof = case.get("residual_stress_profile")
    if not isinstance(prof, dict) or not prof.get("points"):
        return None, None
    with h5py.File(Path(run_dir) / prof["file"], "r") as f:
        depth = list(f[prof["along"]][()])
        sigma = list(f[prof["value"]][()])
    if not sigma:
        return None, None
    top = sigma[min(range(len(depth)), key=lambda i: abs(depth[i]))]
    return top, min(sigma)


def measures(run_dir, case):
    """What the table compares, or None when the case did not finish ok."""
    if case is None or case.get("status") != "ok":
        return None
    top, low = residual_measures(run_dir, case)
    size = case.get("model_size", {})
    return {"wall_time_s": case.get("wall_time_s"), "particles": size.get("particles"),
            "elements": size.get("elements"), "steps": size.get("steps"),
            "erosion_rate": case.get("erosion_rate_mg_per_g"), "crater_depth": case.get("crater_depth_m"),
            "residual_sigma_x_top": top, "residual_sigma_x_min": low,
            "energy_balance_error": case.get("energy_balance_error"),
            "hourglass_energy_ratio": case.get("hourglass_energy_ratio")}


def relative_change(economical, complete):
    """(economical - complete) / |complete|; None when either is missing or the complete value is 0."""
    if not (sr.finite(economical) and sr.finite(complete)):
        return None
    if complete == 0:
        return 0.0 if economical == 0 else math.inf
    return (economical - complete) / abs(complete)


def changes(a, b):
    """Relative change of each measure from b to a."""
    return {k: relative_change(a[k], b[k]) for k in MEASURES}


def scatter(default, neighbours):
    """Largest |relative change| of each measure between the point and its speed neighbours; None if any is missing."""
    if default is None or not neighbours or any(n is None for n in neighbours):
        return None
    out = {}
    for k in MEASURES:
        c = [changes(n, default)[k] for n in neighbours]
        out[k] = max(abs(x) for x in c) if all(x is not None for x in c) else None
    return out


def compare(default, without, tol, noise=None):
    """Changes of the answer and the cost saved at one point; verdict 'within' / 'exceeds' /
    'unresolved' (beyond the tolerance but within the scatter) / 'not run'."""
    if default is None or without is None:
        return {"verdict": "not run"}
    ch = changes(default, without)
    limit = {"erosion_rate": tol["erosion_rate"], "crater_depth": tol["crater_depth"],
             "residual_sigma_x_top": tol["residual_sigma_x"], "residual_sigma_x_min": tol["residual_sigma_x"]}
    beyond = [k for k, v in ch.items() if v is not None and abs(v) > limit[k]]
    exceeded = [k for k in beyond if noise is None or noise[k] is None or abs(ch[k]) > noise[k]]
    saved = without["wall_time_s"] / default["wall_time_s"] if default["wall_time_s"] else None
    verdict = "exceeds" if exceeded else ("unresolved" if beyond else "within")
    return {"changes": ch, "exceeded": exceeded, "unresolved": [k for k in beyond if k not in exceeded],
            "saved": saved, "verdict": verdict}


def lookup(by_point, angle, speed):
    """The entry at (angle, speed), speeds compared to 1e-9 (they went through JSON)."""
    for (a, v), m in by_point.items():
        if a == angle and abs(v - speed) <= 1e-9 * abs(speed):
            return m
    return None


def collect(spec, out_dir):
    results, versions, files = {}, set(), []
    names = [n for n, _ in runs(spec)] + ([SCATTER_NAME] if spec["speed_change"] else [])
    for name in names:
        run_dir = Path(out_dir) / "runs" / name
        ids = sr.expected_cases(Path(out_dir) / "specs" / f"{name}.json")
        cases, _ = sr.load_cases(run_dir)
        results[name] = {}
        for p in ids:
            case = cases.get(ids.get(p))
            results[name][p] = measures(run_dir, case)
            files.append(rh.case_file(run_dir, case))
            version = sr.case_code_version(run_dir, case)
            if version:
                versions.add(version)
    noise = {}
    for p in spec["points"]:
        if spec["speed_change"]:
            near = [lookup(results[SCATTER_NAME], p[0], u) for u in scatter_speeds(spec, p[1])]
            here = results[DEFAULT_NAME].get(p)
            noise[p] = {"speeds": list(scatter_speeds(spec, p[1])), "neighbours": near,
                        "rate": here["erosion_rate"] if here else None,
                        "scatter": scatter(results[DEFAULT_NAME].get(p), near)}
    rows = []
    for e in spec["economies"]:
        for p in spec["points"]:
            d, w = results[DEFAULT_NAME].get(p), results[e["name"]].get(p)
            if e["with"]:  # the economy's own run is the economical one, the default the complete one
                d, w = w, d
            sc = noise[p]["scatter"] if p in noise else None
            rows.append({"economy": e["name"], "angle_deg": p[0], "velocity_m_s": p[1],
                         "with": d, "without": w, **compare(d, w, spec["tolerances"], sc)})
    return rows, sorted(versions), noise, files


# ------------------------------------------------------------------- reports

def json_safe(x):
    """An infinite change (the complete model lost nothing, the economical one did) as the string 'inf'."""
    if isinstance(x, dict):
        return {k: json_safe(v) for k, v in x.items()}
    if isinstance(x, list):
        return [json_safe(v) for v in x]
    if isinstance(x, float) and math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def pct(x):
    if x is None:
        return "–"
    return "∞" if math.isinf(x) else f"{100 * x:+.1f} %"


def num(x, scale=1.0, fmt="{:.3g}"):
    return fmt.format(x * scale) if sr.finite(x) else "–"


def verdicts(rows, spec):
    """Per economy: 'within' at every point, 'exceeds' at one, else 'incomplete'."""
    out = {}
    for e in spec["economies"]:
        v = [r["verdict"] for r in rows if r["economy"] == e["name"]]
        if "exceeds" in v:
            out[e["name"]] = "exceeds"
        elif not v or "not run" in v:
            out[e["name"]] = "incomplete"
        else:
            out[e["name"]] = "unresolved" if "unresolved" in v else "within"
    return out


def scatter_lines(spec, noise):
    if not noise:
        return []
    d = spec["speed_change"]
    lines = ["", f"Scatter of each measure: the largest relative change of the default run's answer under a "
             f"±{100 * d:g} % change of the impact speed (physically about N × {100 * d:g} % ≈ "
             f"{100 * 2.3 * d:.1g} % for the rate, less for the crater). A change of an economy below it cannot be "
             f"told from noise at this resolution.", "",
             "| point | speeds m/s | rate mg/g (−, 0, +) | scatter rate | scatter crater | scatter σ_x top "
             "| scatter σ_x min |", "|---|---|---|---|---|---|---|"]
    for p, n in noise.items():
        sc = n["scatter"]
        rates = [m["erosion_rate"] if m else None for m in n["neighbours"]]
        if sc is None:
            lines.append(f"| {p[0]:g}°, {p[1]:g} m/s | {n['speeds']} | – | not run | – | – | – |")
            continue
        lines.append(f"| {p[0]:g}°, {p[1]:g} m/s | {n['speeds'][0]:g}, {p[1]:g}, {n['speeds'][1]:g} "
                     f"| {num(rates[0])}, {num(n['rate'])}, {num(rates[1])} | ±{100 * sc['erosion_rate']:.1f} % "
                     f"| ±{100 * sc['crater_depth']:.1f} % | {pct_abs(sc['residual_sigma_x_top'])} "
                     f"| {pct_abs(sc['residual_sigma_x_min'])} |")
    return lines


def pct_abs(x):
    return "–" if x is None else f"±{100 * x:.1f} %"


def markdown(spec, rows, prov, noise=None):
    tol = spec["tolerances"]
    v = verdicts(rows, spec)
    lines = [f"# The price of each economy: {spec['name']}", "", prov["header"], "",
             f"Spec `{spec['path']}`, base `{spec['base_path']}`. Default run: tier {spec['tier']}, params {spec['params']}; each economy is switched off in turn "
             f"(the params under 'without'; an economy beyond the default is switched on by its 'with' params and "
             f"the default run is its 'without'). Changes are (default − without) / |without|: the run without the "
             f"economy is the more complete model. Tolerances: erosion rate ±{100 * tol['erosion_rate']:g} %, "
             f"crater depth ±{100 * tol['crater_depth']:g} %, residual σ_x ±{100 * tol['residual_sigma_x']:g} %.", "",
             "| economy | switched off by | point | wall s (with / without) | saved × | particles | elements "
             "| steps | rate mg/g (with / without) | Δ rate | Δ crater | Δ σ_x top | Δ σ_x min | verdict |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for e in spec["economies"]:
        for r in (r for r in rows if r["economy"] == e["name"]):
            d, w = r["with"], r["without"]
            point = f"{r['angle_deg']:g}°, {r['velocity_m_s']:g} m/s"
            how = f"`{e['without']}`" if not e["with"] else f"on by `{e['with']}`"
            if r["verdict"] == "not run":
                lines.append(f"| {e['economy']} | {how} | {point} | – | – | – | – | – | – | – | – | – | – "
                             f"| not run / not ok |")
                continue
            c = r["changes"]
            lines.append(
                f"| {e['economy']} | {how} | {point} | {num(d['wall_time_s'])} / {num(w['wall_time_s'])} "
                f"| {num(r['saved'], fmt='{:.2f}')} | {d['particles']} / {w['particles']} "
                f"| {d['elements']} / {w['elements']} | {d['steps']} / {w['steps']} "
                f"| {num(d['erosion_rate'])} / {num(w['erosion_rate'])} | {pct(c['erosion_rate'])} "
                f"| {pct(c['crater_depth'])} | {pct(c['residual_sigma_x_top'])} | {pct(c['residual_sigma_x_min'])} "
                f"| {r['verdict']} |")
    lines += ["", "| economy | verdict | note |", "|---|---|---|"]
    for e in spec["economies"]:
        beyond = bool(e["with"])  # not on by default: the verdict says whether it could be
        word = {"within": "within tolerance at every point: " + ("could be the default" if beyond else
                                                                 "kept on by default"),
                "exceeds": "**exceeds a tolerance" + (" at some point: not to be the default**" if beyond else
                                                      " and the scatter: switch off by default**"),
                "unresolved": "beyond a tolerance but within the scatter of the measure: not resolved at this "
                              "resolution" + ("" if beyond else " (kept)"),
                "incomplete": "incomplete (a run missing or not ok)"}[v[e["name"]]]
        lines.append(f"| {e['economy']} | {word} | {e['note']} |")
    lines += scatter_lines(spec, noise)
    return "\n".join(lines) + "\n"


def plot(spec, rows, title_line, path):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    markers = "osD^v<>ph*"
    for i, e in enumerate(spec["economies"]):
        pts = [r for r in rows if r["economy"] == e["name"] and r["verdict"] != "not run"]
        xs = [r["saved"] for r in pts]
        ys = [max(abs(x) for x in r["changes"].values() if x is not None and not math.isinf(x)) * 100
              if any(x is not None and not math.isinf(x) for x in r["changes"].values()) else float("nan")
              for r in pts]
        if pts:
            ax.scatter(xs, ys, marker=markers[i % len(markers)], s=50, label=e["economy"])
    ax.axhline(100 * spec["tolerances"]["erosion_rate"], color="grey", ls="--", lw=1, label="rate tolerance")
    ax.set_xscale("log")
    ax.set_xticks([1, 2, 5, 10, 20, 50])
    ax.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.set_xlabel("wall time without the economy / with it (cost saved ×)")
    ax.set_ylabel("largest |change| of rate, crater, residual σ_x (%)")
    ax.set_title(f"{spec['name']}: price of each economy\n{title_line}", fontsize=9)
    ax.legend(fontsize=7)
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------------- main

def main(argv):
    ap = argparse.ArgumentParser(prog="economy", description="The price of each scene-builder economy.")
    ap.add_argument("spec")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("-j", "--jobs", type=int, default=2)
    ap.add_argument("--only", action="append", default=[], help="run only this economy (repeatable)")
    ap.add_argument("--dry-run", action="store_true", help="list what would run; write nothing")
    a = ap.parse_args(argv)

    def body():
        if a.jobs < 1:
            raise sr.SpecError(f"-j: must be at least 1 (got {a.jobs})")
        spec = read_economy_spec(a.spec)
        known = {DEFAULT_NAME, SCATTER_NAME, *(e["name"] for e in spec["economies"])}
        for n in a.only:
            if n not in known:
                raise sr.SpecError(f"--only {n}: no such economy (known: {', '.join(sorted(known))})")
        with sr.dry_run_dir() as tmp:
            out = tmp if a.dry_run else a.output
            paths = write_specs(spec, out)
            for p in paths.values():
                sr.validate(p)
            todo = [n for n in paths if not a.only or n in a.only or n == DEFAULT_NAME]
            for n in todo:
                run_dir = Path(a.output) / "runs" / n
                if a.dry_run:
                    done, total = sr.cases_done(paths[n], run_dir)
                    print(f"  run  {paths[n]} -> {run_dir}/: {total} cases, {done} already done")
                else:
                    print(f"economy: {n}", flush=True)
                    sr.run_study(paths[n], run_dir, a.jobs)
            if a.dry_run:
                print(f"{len(todo)} runs would run; nothing written (--dry-run)")
                return
        rows, versions, noise, files = collect(spec, a.output)
        prov = rh.provenance(versions, files, "scripts/economy")
        out = Path(a.output)
        sr.write_json(out / "economy.json", {"spec": spec["path"], "base": spec["base_path"],
                                             "machine": prov["machine"], "date": prov["date"],
                                             "date_is": prov["date_is"],
                                             "engine": versions, "verdicts": verdicts(rows, spec),
                                             "scatter": json_safe([{"angle_deg": p[0], "velocity_m_s": p[1], **n}
                                                                   for p, n in noise.items()]),
                                             "rows": json_safe(rows)})
        (out / "economy.md").write_text(markdown(spec, rows, prov, noise))
        plot(spec, rows, prov["short"], out / "economy.png")
        print(f"economy: wrote {out / 'economy.md'}, {out / 'economy.json'}, {out / 'economy.png'}")

    return sr.run_tool("economy", body)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
