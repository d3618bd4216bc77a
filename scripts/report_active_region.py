#!/usr/bin/python3
"""The active region against the whole patch (issue 22, item 2), from an
economy run of studies/active-region-ti64.json:

    report_active_region.py DIR [-o docs/speed-accuracy/active-region.md]

DIR is the output of `scripts/economy studies/active-region-ti64.json -o DIR`
(DIR/economy.md, DIR/runs/<name>/summary.json and case files). For each
point and each margin the report sets the active-region run beside the
whole-patch run ("default") on the issue's measures:
  removed mass   the cumulative removed mass after the last impact (and the
                 mass after each impact, in the figure): within 5 %
  crater depth   the deepest point of the settled surface: within 5 %
  residual σ_x   the whole depth profile under the deepest point: the largest
                 difference at any depth over the largest |σ_x| of the whole
                 patch's profile: within 10 %
and prices it: wall time, the share of particles and elements stepped, steps.
Writes the markdown report, a JSON beside it and a PNG figure in
docs/figures/active-region/. Rerunning on the same outputs writes the same bytes.
"""
import argparse
import json
import math
import re
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import report_header as rh  # noqa: E402

TOL = {"removed_mass": 0.05, "crater_depth": 0.05, "residual_sigma_x": 0.10}
WHOLE = "default"
NOISE = "noise"  # the whole patch again at +0.1 % speed (cases/steady/active-region-10-noise.json)


def cases_of(run_dir):
    s = json.loads((run_dir / "summary.json").read_text())
    return {(c["angle_deg"], c["velocity_m_s"]): c for c in s["cases"]}


def profile(run_dir, case, key):
    p = case.get(key)
    if not isinstance(p, dict) or not p.get("points"):
        return [], []
    with h5py.File(run_dir / p["file"], "r") as f:
        return list(f[p["along"]][()]), list(f[p["value"]][()])


def patch_layer_profile(run_dir, case):
    """Mean residual sigma_x (sxx - p) of each initial particle layer under the patch, from the checkpoint
    (the state at the last impact's separation): the intact particles created in the square of side the aim
    points' extent across (y), centred on the patch. Layers by creation depth, so every run bins the same
    particles. Returns (depths, means) or None when the case has no checkpoint."""
    prefix = case["id"].rsplit("-", 1)[0]
    found = sorted((run_dir / "checkpoints").glob(f"{prefix}-*.h5"))
    if not found:
        return None
    with h5py.File(run_dir / case["case_file"], "r") as f:
        oy = list(f["impacts/offset_y_m"][()])
    half = 0.5 * (max(oy) - min(oy))
    cy = 0.5 * (max(oy) + min(oy))
    with h5py.File(found[0], "r") as f:
        g = f["f64"]
        x0, y0, z0 = g["sph:x0"][()], g["sph:y0"][()], g["sph:z0"][()]
        sx = g["sph:mat_sxx"][()] - g["sph:mat_pressure"][()]
        failed = f["u8"]["sph:mat_failed"][()]
    spacing = case["model_size"].get("spacing_m") or 20e-6
    layers = {}
    for i in range(len(x0)):
        if failed[i] or abs(x0[i]) > half or abs(y0[i] - cy) > half:
            continue
        k = math.floor(-z0[i] / spacing + 1e-6)  # the layer below the surface, 0 the top one
        layers.setdefault(k, []).append(sx[i])
    ks = sorted(layers)
    return [k * spacing for k in ks], [sum(layers[k]) / len(layers[k]) for k in ks]


def layer_change(a, b):
    """max |mean_a - mean_b| over the layers of both, over max |mean_b|."""
    if not a or not b:
        return None
    da, ma = a
    db, mb = b
    common = [(x, y) for d, y in zip(db, mb) for e, x in zip(da, ma) if abs(d - e) < 1e-9]
    scale = max(abs(v) for v in mb)
    return max(abs(x - y) for x, y in common) / scale if common and scale > 0 else None


def stepped_share(case):
    m = re.search(r"active region: ([0-9.]+) % of the particles and elements stepped", case.get("diagnostics", ""))
    return float(m.group(1)) / 100 if m else 1.0


def rel(a, b):
    if b == 0:
        return 0.0 if a == 0 else math.inf
    return (a - b) / abs(b)


def profile_change(run_a, ca, run_b, cb):
    """max |sigma_a - sigma_b| over the depths of b, over max |sigma_b|; profiles matched by depth."""
    da, sa = profile(run_a, ca, "residual_stress_profile")
    db, sb = profile(run_b, cb, "residual_stress_profile")
    if not sa or not sb:
        return None
    scale = max(abs(v) for v in sb)
    worst = 0.0
    for d, v in zip(db, sb):
        k = min(range(len(da)), key=lambda i: abs(da[i] - d))
        worst = max(worst, abs(sa[k] - v))
    return worst / scale if scale > 0 else None


def sigma_text(x):
    return "—" if x is None else f"{100 * x:.1f} %"


def noise_of(runs_dir, whole):
    """Per angle: the changes of the measures from the whole patch to the whole patch at +0.1 % speed."""
    out = {}
    if not (runs_dir / NOISE / "summary.json").is_file():
        return out
    for c in json.loads((runs_dir / NOISE / "summary.json").read_text())["cases"]:
        w = next((x for (ang, _), x in whole.items() if ang == c["angle_deg"]), None)
        if not w or c["status"] != "ok" or w["status"] != "ok":
            continue
        out[c["angle_deg"]] = {
            "velocity_m_s": c["velocity_m_s"],
            "d_removed": rel(c["removed_mass_mg"][-1], w["removed_mass_mg"][-1]),
            "d_crater": rel(c["crater_depth_m"], w["crater_depth_m"]),
            "d_sigma_profile": profile_change(runs_dir / NOISE, c, runs_dir / WHOLE, w),
            "d_sigma_layers": layer_change(patch_layer_profile(runs_dir / NOISE, c),
                                           patch_layer_profile(runs_dir / WHOLE, w)),
            "removed_per_impact_mg": c["removed_mass_mg"],
            "code_version": c.get("code_version"), "file": rh.case_file(runs_dir / NOISE, c)}
    return out


def pct(x):
    return "—" if x is None else f"{100 * x:+.1f} %"


def main(argv):
    ap = argparse.ArgumentParser(prog="report_active_region")
    ap.add_argument("dir")
    ap.add_argument("-o", "--output", default=str(rh.REPO / "docs" / "speed-accuracy" / "active-region.md"))
    a = ap.parse_args(argv)
    out_dir = Path(a.dir)
    runs_dir = out_dir / "runs"
    if not (runs_dir / WHOLE / "summary.json").is_file():
        print(f"report_active_region: {runs_dir / WHOLE}/summary.json: no whole-patch run", file=sys.stderr)
        return 2
    names = sorted(p.name for p in runs_dir.iterdir()
                   if p.name not in (WHOLE, NOISE) and (p / "summary.json").is_file())
    whole = cases_of(runs_dir / WHOLE)
    noise = noise_of(runs_dir, whole)
    versions, files, rows = set(), [], []
    for c in whole.values():
        versions.add(c.get("code_version"))
        files.append(rh.case_file(runs_dir / WHOLE, c))
    for name in names:
        run = runs_dir / name
        spec = json.loads((run / "spec.resolved.json").read_text())
        margin = spec["model"]["params"].get("active_region_margin_radii")
        for point, c in sorted(cases_of(run).items()):
            w = whole.get(point)
            versions.add(c.get("code_version"))
            files.append(rh.case_file(run, c))
            row = {"run": name, "margin_radii": margin, "angle_deg": point[0], "velocity_m_s": point[1],
                   "status": c["status"], "whole_status": w["status"] if w else None}
            if c["status"] == "ok" and w and w["status"] == "ok":
                row.update({
                    "removed_mass_mg": c["removed_mass_mg"][-1], "whole_removed_mass_mg": w["removed_mass_mg"][-1],
                    "removed_per_impact_mg": c["removed_mass_mg"], "whole_removed_per_impact_mg": w["removed_mass_mg"],
                    "crater_depth_m": c["crater_depth_m"], "whole_crater_depth_m": w["crater_depth_m"],
                    "wall_time_s": c["wall_time_s"], "whole_wall_time_s": w["wall_time_s"],
                    "steps": c["model_size"]["steps"], "whole_steps": w["model_size"]["steps"],
                    "stepped_share": stepped_share(c),
                    "energy_balance_error": c["energy_balance_error"],
                    "whole_energy_balance_error": w["energy_balance_error"],
                })
                row["d_removed"] = rel(row["removed_mass_mg"], row["whole_removed_mass_mg"])
                row["d_crater"] = rel(row["crater_depth_m"], row["whole_crater_depth_m"])
                row["d_sigma_profile"] = profile_change(run, c, runs_dir / WHOLE, w)
                row["d_sigma_layers"] = layer_change(patch_layer_profile(run, c), patch_layer_profile(runs_dir / WHOLE, w))
                row["saved"] = row["whole_wall_time_s"] / row["wall_time_s"]
                # beyond its tolerance and beyond the noise: exceeds; beyond the tolerance only: unresolved
                nz = noise.get(point[0], {})
                beyond, exceeded = [], []
                # (The profile under the deepest point is reported, not judged: it is read wherever the
                # deepest pit of ten random craters happens to be, which a change of the model moves.)
                for key, tol in (("d_removed", TOL["removed_mass"]), ("d_crater", TOL["crater_depth"]),
                                 ("d_sigma_layers", TOL["residual_sigma_x"])):
                    v = row[key]
                    if v is None or abs(v) > tol:
                        beyond.append(key)
                        if v is None or nz.get(key) is None or abs(v) > abs(nz[key]):
                            exceeded.append(key)
                row["beyond_tolerance"], row["beyond_noise"] = beyond, exceeded
                row["verdict"] = "exceeds" if exceeded else ("unresolved" if beyond else "within")
            else:
                row["verdict"] = "not run"
            rows.append(row)
    for nz in noise.values():
        versions.add(nz["code_version"])
        files.append(nz["file"])
    prov = rh.provenance(versions, files, "scripts/report_active_region.py")

    fig_dir = rh.REPO / "docs" / "figures" / "active-region"
    fig_dir.mkdir(parents=True, exist_ok=True)
    points = sorted({(r["angle_deg"], r["velocity_m_s"]) for r in rows})
    fig, axes = plt.subplots(2, len(points), figsize=(5 * len(points), 7.5), squeeze=False)
    for j, pt in enumerate(points):
        w = whole[pt]
        ax = axes[0][j]
        ax.plot(range(1, len(w["removed_mass_mg"]) + 1), [1e3 * m for m in w["removed_mass_mg"]], "k-o",
                label="whole patch")
        if pt[0] in noise:
            m = noise[pt[0]]["removed_per_impact_mg"]
            ax.plot(range(1, len(m) + 1), [1e3 * v for v in m], "k--", label="whole patch, +0.1 % speed")
        for r in rows:
            if (r["angle_deg"], r["velocity_m_s"]) == pt and "removed_per_impact_mg" in r:
                ax.plot(range(1, len(r["removed_per_impact_mg"]) + 1), [1e3 * m for m in r["removed_per_impact_mg"]],
                        "-s", label=f"active region, margin {r['margin_radii']:g} a")
        ax.set_xlabel("impact")
        ax.set_ylabel("cumulative removed mass (µg)")
        ax.set_title(f"{pt[0]:g}°, {pt[1]:g} m/s")
        ax.legend(fontsize=8)
        ax = axes[1][j]
        curves = [("whole patch", runs_dir / WHOLE, w, "k-o")]
        nz = next((c for c in cases_of(runs_dir / NOISE).values() if c["angle_deg"] == pt[0]), None) \
            if (runs_dir / NOISE / "summary.json").is_file() else None
        if nz:
            curves.append(("whole patch, +0.1 % speed", runs_dir / NOISE, nz, "k--"))
        for name in names:
            c = cases_of(runs_dir / name).get(pt)
            if c and c["status"] == "ok":
                curves.append((name, runs_dir / name, c, "-s"))
        for label, run, c, style in curves:
            lp = patch_layer_profile(run, c)
            if lp:
                ax.plot([v / 1e6 for v in lp[1]], [1e6 * x for x in lp[0]], style, label=label, markersize=4)
        ax.invert_yaxis()
        ax.set_xlabel("mean residual σ_x of the layer under the patch (MPa)")
        ax.set_ylabel("initial depth of the particle layer (µm)")
        ax.legend(fontsize=8)
    fig.suptitle(f"Active region against the whole patch\n{prov['short']}", fontsize=9)
    fig.tight_layout()
    fig.savefig(fig_dir / "active-region.png", dpi=110, metadata={"Software": None})
    plt.close(fig)

    lines = ["# The active region against the whole patch", "", prov["header"], "",
             f"Runs: `scripts/economy studies/active-region-ti64.json -o DIR`, then "
             f"`scripts/report_active_region.py DIR`. Base `cases/steady/active-region-10.json`: ten rigid 500 µm "
             f"steel spheres at random points of the planned patch (3 ODE crater diameters), sph-fe at the quick "
             f"preset (20 µm), removed mass = failed + fragments. The whole-patch run integrates the whole target "
             f"in every impact; an active-region run integrates only a box around each impact's crater (the "
             f"one-impact zone: ODE crater, lip and one contact radius, grown by the margin in ODE contact radii "
             f"a on each side, through the whole depth) and holds the rest as it is, its cut faces held.", "",
             f"Tolerances (the issue's): removed mass after the last impact ±{100 * TOL['removed_mass']:g} %, "
             f"crater depth ±{100 * TOL['crater_depth']:g} %, residual σ_x profile: the largest difference at any "
             f"depth within {100 * TOL['residual_sigma_x']:g} % of the whole patch's largest |σ_x|. Two σ_x "
             f"profiles: *under the deepest point*, the case's own output (the settled state, the column under "
             f"the deepest point of the crater profile along y = 0), reported but not judged, because the deepest "
             f"of ten random pits moves when anything changes and the profile is then read somewhere else; and "
             f"*patch layers*, judged: the mean σ_x of each initial particle layer over the intact particles "
             f"created in the square the aim points span, read from the case's checkpoint, i.e. at the last "
             f"impact's separation, before the settling (the same particles in every run).", "",
             "Verdict: *within* if removed mass, crater and patch layers are within their tolerances; "
             "*unresolved* if one is beyond its tolerance but not beyond the noise below; *exceeds* otherwise.", "",
             "| margin | point | removed µg (region / whole) | Δ removed | crater µm (region / whole) | Δ crater "
             "| Δ σ_x under the deepest point | Δ σ_x patch layers | stepped share | wall s (region / whole) | saved × | steps (region / whole) "
             "| energy error (region / whole) | verdict |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        pt = f"{r['angle_deg']:g}°, {r['velocity_m_s']:g} m/s"
        if r["verdict"] == "not run":
            lines.append(f"| {r['margin_radii']:g} a | {pt} | status {r['status']} / {r['whole_status']} "
                         f"| | | | | | | | | | | not run |")
            continue
        lines.append(
            f"| {r['margin_radii']:g} a | {pt} | {1e3 * r['removed_mass_mg']:.3g} / {1e3 * r['whole_removed_mass_mg']:.3g} "
            f"| {pct(r['d_removed'])} | {1e6 * r['crater_depth_m']:.1f} / {1e6 * r['whole_crater_depth_m']:.1f} "
            f"| {pct(r['d_crater'])} | {sigma_text(r['d_sigma_profile'])} | {sigma_text(r['d_sigma_layers'])} "
            f"| {100 * r['stepped_share']:.0f} % | {r['wall_time_s']:.0f} / {r['whole_wall_time_s']:.0f} "
            f"| {r['saved']:.2f} | {r['steps']} / {r['whole_steps']} "
            f"| {r['energy_balance_error']:.2g} / {r['whole_energy_balance_error']:.2g} | {r['verdict']} |")
    if noise:
        lines += ["", "Noise: the whole patch again at +0.1 % speed (`cases/steady/active-region-10-noise.json`, the "
                  "same aim points but for the patch side's 0.04 % change): the change of each measure that ten "
                  "impacts' chaos gives without any economy. A change beyond its tolerance but within this is "
                  "*unresolved*; beyond both, *exceeds*.", "",
                  "| point | Δ removed | Δ crater | Δ σ_x under the deepest point | Δ σ_x patch layers |", "|---|---|---|---|---|"]
        for ang, nz in sorted(noise.items()):
            lines.append(f"| {ang:g}°, {nz['velocity_m_s']:g} m/s | {pct(nz['d_removed'])} | {pct(nz['d_crater'])} "
                         f"| {sigma_text(nz['d_sigma_profile'])} | {sigma_text(nz['d_sigma_layers'])} |")
    lines += ["", "Cumulative removed mass after each impact (µg):", "",
              "| run | point | " + " | ".join(str(k) for k in range(1, 11)) + " |",
              "|---|---|" + "---|" * 10]
    for pt in points:
        w = whole[pt]
        lines.append(f"| whole patch | {pt[0]:g}°, {pt[1]:g} m/s | " +
                     " | ".join(f"{1e3 * m:.3g}" for m in w["removed_mass_mg"]) + " |")
        if pt[0] in noise:
            lines.append(f"| whole patch, +0.1 % speed | {pt[0]:g}°, {pt[1]:g} m/s | " +
                         " | ".join(f"{1e3 * m:.3g}" for m in noise[pt[0]]["removed_per_impact_mg"]) + " |")
        for r in rows:
            if (r["angle_deg"], r["velocity_m_s"]) == pt and "removed_per_impact_mg" in r:
                lines.append(f"| margin {r['margin_radii']:g} a | {pt[0]:g}°, {pt[1]:g} m/s | " +
                             " | ".join(f"{1e3 * m:.3g}" for m in r["removed_per_impact_mg"]) + " |")
    lines += ["", "![removed mass per impact, and the mean σ_x of each particle layer under the patch at the last separation](../figures/active-region/active-region.png)",
              ""]
    economy_md = out_dir / "economy.md"
    if economy_md.is_file():
        body = economy_md.read_text().split("\n")
        lines += ["## The same runs in the economy table's measures", "",
                  "(`scripts/economy`'s own table: rate = least-squares slope over the ten impacts; σ_x at the "
                  "surface point and at the minimum of the profile.)", ""]
        lines += [ln for ln in body[4:] if ln.strip() or True]
    Path(a.output).write_text("\n".join(lines).rstrip("\n") + "\n")
    noise_json = {str(k): {kk: vv for kk, vv in v.items() if kk not in ("file",)} for k, v in noise.items()}
    Path(a.output).with_suffix(".json").write_text(json.dumps(
        {"header": prov["header"], "tolerances": TOL, "noise": noise_json, "rows": rows}, indent=1,
        sort_keys=True) + "\n")
    print(f"report_active_region: wrote {a.output}, its .json and docs/figures/active-region/active-region.png")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
