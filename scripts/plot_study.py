#!/usr/bin/python3
"""Plot a finished erosion study: plot_study.py DIR [--case ID]

Reads DIR/summary.json (written by sweeps/results_writer.cpp, write_results)
and writes into DIR/plots/:
  erosion_rate_vs_angle.png     rate vs impact angle per velocity, chosen tier
                                and each closed-form comparison tier
  erosion_rate_vs_velocity.png  log-log rate vs velocity per angle with the
                                fitted E = k V^N lines
  cumulative_mass_loss.png      mass loss vs impacting mass near 30 and 90 deg
                                (the reference study's Fig. 4)
with a steady-state measure (rate.steady_state):
  steady_cumulative_removed_mass.png  removed mass vs erodent mass of every
                                replicate, with the incubation and steady segments
  steady_rate_vs_angle.png      steady rate vs angle, 95 % bars over replicates
  steady_rate_vs_velocity.png   log-log steady rate vs velocity, every replicate,
                                the fitted lines and N's 95 % band
and, for the discretised tiers (profiles and histories from DIR/cases/*.h5):
  crater_depth_vs_angle.png     crater depth after all impacts vs angle (Fig. 7)
  crater_profiles.png           surface along the track at the end, per angle
  residual_stress.png           sigma_x under the crater vs depth at the
                                normal-most angle, per velocity (Fig. 8): the
                                raw column and its running mean over a
                                3-spacing depth window, the top 800 um and a
                                zoom on the top 250 um
  energy_history.png            energies vs time of the case nearest 90 deg
                                and 75 m/s (Fig. 9)
With --case ID only plots/energy_history_<ID>.png is written (the energies of
that case); the other plots, energy_history.png included, are left alone. An
unknown ID, or a case without energy histories, fails before anything is
written.
Only the plots of mass loss and erosion rate carry the tier's mass-loss
measure under their title.
Run with Debian's /usr/bin/python3 (matplotlib, numpy, h5py).
"""
import json
import math
import sys
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

COMPARISON_STYLES = ["--", ":", "-.", (0, (5, 1, 1, 1))]
N_TOLERANCE = 1e-6


class Malformed(Exception):
    pass


def arr(values):
    """JSON numbers (null = not computed) as a float array with NaN gaps."""
    return np.array([np.nan if v is None else float(v) for v in values], dtype=float)


def load_table(t, where):
    try:
        angles, vels = arr(t["angles_deg"]), arr(t["velocities_m_s"])
        values = np.array([arr(row) for row in t["values_mg_per_g"]], dtype=float).reshape(len(angles), len(vels))
    except (KeyError, TypeError, ValueError) as e:
        raise Malformed(f"{where}: bad erosion_rate_table ({e!r})")
    return angles, vels, values


def load_summary(directory):
    path = Path(directory) / "summary.json"
    if not path.is_file():
        raise Malformed(f"{path} not found (is DIR a finished study?)")
    try:
        s = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise Malformed(f"{path}: not valid JSON ({e})")
    if not isinstance(s, dict) or s.get("format") != "erosion-summary/1":
        raise Malformed(f"{path}: not an erosion-summary/1 file")
    for key in ("name", "tier", "mass_loss_measure", "cases", "erosion_rate_table", "velocity_exponent"):
        if key not in s:
            raise Malformed(f"{path}: missing key '{key}'")
    s["_table"] = load_table(s["erosion_rate_table"], "erosion_rate_table")
    s["_comparison"] = {name: load_table(c["erosion_rate_table"], f"comparison/{name}")
                        for name, c in (s.get("comparison") or {}).items()}
    return s


def title(s, what, mass_loss=False, width=110):
    """Figure title; mass_loss=True adds the tier's mass-loss measure (plots of mass loss and rates only)."""
    head = f"{s['name']} — {what} ({s['tier']} tier)"
    if not mass_loss:
        return head
    return head + "\n" + "\n".join(textwrap.wrap(f"mass loss: {s['mass_loss_measure']}", width))


def velocity_colours(n):
    return plt.cm.plasma(np.linspace(0.0, 0.85, max(n, 1)))


def plot_rate_vs_angle(s, out):
    angles, vels, values = s["_table"]
    panels = [(s["tier"], "-", s["mass_loss_measure"], (angles, vels, values))]
    for i, (name, table) in enumerate(s["_comparison"].items()):
        measure = s["comparison"][name].get("mass_loss_measure", "")
        panels.append((name, COMPARISON_STYLES[i % len(COMPARISON_STYLES)], measure, table))
    colours = velocity_colours(len(vels))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.8), sharex=True, squeeze=False)
    for ax, (name, style, measure, (a, v, val)) in zip(axes[0], panels):
        for iv, vel in enumerate(v):
            ax.plot(a, val[:, iv], linestyle=style, marker="o" if style == "-" else ".",
                    color=colours[iv % len(colours)], label=f"{vel:g} m/s")
        kind = "chosen tier" if name == s["tier"] else "closed form"
        ax.set_title(f"{name} ({kind})\n" + "\n".join(textwrap.wrap(measure, 48)), fontsize=9)
        ax.set_xlabel("impact angle (deg)")
        ax.set_ylabel("erosion rate (mg/g)")
        ax.set_ylim(bottom=0)
        ax.set_xticks(a)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, title="velocity", title_fontsize=8)
    fig.suptitle(f"{s['name']} — erosion rate vs impact angle ({s['tier']} tier"
                 + (", closed forms on their own axes" if len(panels) > 1 else "") + ")")
    fig.tight_layout()
    return save(fig, out / "erosion_rate_vs_angle.png")


def ls_line(x, y):
    """Least-squares slope and intercept of y on x over finite points (None if < 2)."""
    ok = np.isfinite(x) & np.isfinite(y)
    if ok.sum() < 2:
        return None
    slope, intercept = np.polyfit(x[ok], y[ok], 1)
    return slope, intercept


def rate_samples(s):
    """(angle, velocity, rate) of every case: with replicates, each replicate is one point of the fits."""
    return [(float(c["angle_deg"]), float(c["velocity_m_s"]),
             math.nan if c.get("erosion_rate_mg_per_g") is None else float(c["erosion_rate_mg_per_g"]))
            for c in s["cases"]]


def at_angle(samples, angle):
    v = np.array([x[1] for x in samples if abs(x[0] - angle) < 1e-9], dtype=float)
    e = np.array([x[2] for x in samples if abs(x[0] - angle) < 1e-9], dtype=float)
    ok = np.isfinite(e) & (e > 0)
    return v[ok], e[ok]


def pooled_slope(angles, samples):
    sxx = sxy = 0.0
    for angle in angles:
        v, e = at_angle(samples, angle)
        if len(v) < 2 or np.all(v == v[0]):
            continue
        lx, ly = np.log(v), np.log(e)
        lx, ly = lx - lx.mean(), ly - ly.mean()
        sxx, sxy = sxx + lx @ lx, sxy + lx @ ly
    return sxy / sxx if sxx > 0 else math.nan


def ci_text(f):
    """The interval, or the fit's caveat (e.g. 2 points: no interval, not a measurement); what it left out."""
    lo, hi = f.get("ci95_low"), f.get("ci95_high")
    text = f"[{lo:.2f}, {hi:.2f}]" if lo is not None and hi is not None else f"— no interval, {f['points']} points"
    if f.get("caveat"):
        text += ", not a measurement"
    left = (f.get("points_left_out") or {}).get("total", 0)
    if left:
        text += f"; {left} left out"
    return text


def check_exponent_fits(s):
    """Refit ln E = ln k + N ln V per angle; N must agree with the summary's to N_TOLERANCE.

    Returns (per-angle [(angle, summary fit or None, (N, ln k) or None)], pooled fit or None).
    """
    angles, vels, values = s["_table"]
    fits = s["velocity_exponent"]
    samples = rate_samples(s)
    pooled = next((f for f in fits if f.get("angle_deg") is None), None)
    rows = []
    for ia, angle in enumerate(angles):
        v, e = at_angle(samples, angle)
        fit = next((f for f in fits if f.get("angle_deg") is not None and abs(f["angle_deg"] - angle) < 1e-9), None)
        line = ls_line(np.log(v), np.log(e)) if len(v) >= 2 and not np.all(v == v[0]) else None
        if (fit is None) != (line is None) or (fit is not None and not abs(line[0] - fit["N"]) <= N_TOLERANCE):
            raise AssertionError(f"{angle:g} deg: least-squares N = {line and line[0]} but summary N = "
                                 f"{fit and fit['N']} (tolerance {N_TOLERANCE})")
        rows.append((angle, fit, line))
    if pooled is not None and not abs(pooled_slope(angles, samples) - pooled["N"]) <= N_TOLERANCE:
        raise AssertionError(f"pooled N = {pooled_slope(angles, samples)} but summary N = {pooled['N']}")
    return rows, pooled


def plot_rate_vs_velocity(s, out, fits):
    _, vels, values = s["_table"]
    rows, pooled = fits
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, max(len(rows), 1)))
    fig, ax = plt.subplots(figsize=(7.5, 5.8))
    vgrid = np.geomspace(np.nanmin(vels), np.nanmax(vels), 50)
    for ia, (angle, fit, line) in enumerate(rows):
        e = values[ia]
        positive = np.isfinite(e) & (e > 0)
        label = f"{angle:g}°"
        if fit is not None:
            ax.plot(vgrid, np.exp(line[1]) * vgrid ** line[0], "-", color=colours[ia], lw=1.2)
            label += f": N = {fit['N']:.2f} {ci_text(fit)}"
        ax.plot(vels[positive], e[positive], "o", color=colours[ia])
        ax.plot([], [], "o-" if fit is not None else "o", color=colours[ia], label=label)  # legend entry
    pooled_txt = ""
    if pooled is not None:
        pooled_txt = f"\npooled over all angles: N = {pooled['N']:.2f} {ci_text(pooled)}, {pooled['points']} points"
    if np.any(np.isfinite(values) & (values > 0)):
        ax.set_xscale("log")
        ax.set_yscale("log")
    else:
        ax.text(0.5, 0.5, "no positive erosion rate: nothing to fit", transform=ax.transAxes, ha="center")
    ax.set_xticks(vels, [f"{v:g}" for v in vels])
    ax.minorticks_off()
    ax.set_xlabel("impact velocity V (m/s)")
    ax.set_ylabel("erosion rate E (mg/g)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, title="angle: N [95% CI], line E = k V^N", title_fontsize=8)
    ax.set_title(title(s, "erosion rate vs velocity", mass_loss=True) + pooled_txt, fontsize=9)
    fig.tight_layout()
    return save(fig, out / "erosion_rate_vs_velocity.png")


def plot_cumulative_mass_loss(s, out):
    cases = s["cases"]
    case_angles = sorted({float(c["angle_deg"]) for c in cases})
    if not case_angles:
        raise Malformed("summary.json has no cases")
    chosen = []
    for target in (30.0, 90.0):
        a = min(case_angles, key=lambda x: abs(x - target))
        if a not in chosen:
            chosen.append(a)
    all_vels = sorted({float(c["velocity_m_s"]) for c in cases})
    colours = dict(zip(all_vels, velocity_colours(len(all_vels))))
    fig, axes = plt.subplots(1, len(chosen), figsize=(6.2 * len(chosen), 5.0), squeeze=False)
    for ax, angle in zip(axes[0], chosen):
        for c in sorted((c for c in cases if float(c["angle_deg"]) == angle), key=lambda c: c["velocity_m_s"]):
            loss = arr(c["cumulative_mass_loss_mg"]) * 1e3  # ug
            m = np.arange(1, len(loss) + 1) * float(c["impacting_mass_per_impact_g"]) * 1e3  # mg
            colour = colours[float(c["velocity_m_s"])]
            label = f"{c['velocity_m_s']:g} m/s"
            line = ls_line(m, loss)
            if line is not None:
                xs = np.array([0.0, m[-1]])
                ax.plot(xs, line[1] + line[0] * xs, "-", color=colour, lw=1)
                label += f": slope {line[0]:.3g} mg/g"  # ug per mg = mg per g
            if c.get("status") != "ok":
                label += f" ({c.get('status')})"
            ax.plot(m, loss, "o", color=colour)
            ax.plot([], [], "o-" if line is not None else "o", color=colour, lw=1, label=label)  # legend entry
        ax.set_title(f"impact angle {angle:g}°", fontsize=10)
        ax.set_xlabel("cumulative impacting mass (mg)")
        ax.set_ylabel("cumulative mass loss (µg)")
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.ticklabel_format(style="plain", useOffset=False)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, title="velocity: least-squares slope", title_fontsize=8)
    fig.suptitle(title(s, "cumulative mass loss", mass_loss=True, width=int(12.5 * 6.2 * len(chosen))), fontsize=10)
    fig.tight_layout()
    return save(fig, out / "cumulative_mass_loss.png")


def steady_grid(t):
    rows = lambda key: np.array([arr(r) for r in t[key]], dtype=float)
    return arr(t["angles_deg"]), arr(t["velocities_m_s"]), rows("rate_mg_per_g"), rows("ci95_low"), rows("ci95_high")


def plot_steady_cumulative(s, out):
    """Cumulative removed mass against erodent mass, every replicate, with the measure's two segments."""
    t = s["steady_state"]
    points = sorted({(float(c["angle_deg"]), float(c["velocity_m_s"])) for c in s["cases"]})
    cols = min(4, len(points))
    nrows = math.ceil(len(points) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(max(7.0, 4.4 * cols), 3.6 * nrows + 1.0), squeeze=False)
    for ax in axes.flat[len(points):]:
        ax.axis("off")
    for ax, (angle, vel) in zip(axes.flat, points):
        reps = [c for c in s["cases"] if float(c["angle_deg"]) == angle and float(c["velocity_m_s"]) == vel]
        colours = plt.cm.tab10(np.arange(len(reps)) % 10)
        for colour, c in zip(colours, reps):
            removed = arr(c["removed_mass_mg"]) * 1e3  # ug
            m = np.arange(0, len(removed) + 1) * float(c["impacting_mass_per_impact_g"]) * 1e3  # mg
            y = np.concatenate([[0.0], removed])
            ax.plot(m, y, ".", color=colour, ms=3)
            st = c.get("steady_state")
            label = f"r{c.get('replicate', 1)}"
            if st:
                k = st["incubation_impacts"]
                ax.plot([0, m[k]], [0, y[k]], "--", color=colour, lw=1)  # incubation
                ax.plot([m[k], m[-1]], [y[k], y[k] + st["rate_mg_per_g"] * (m[-1] - m[k])], "-", color=colour, lw=1.2)
                label += f": {st['rate_mg_per_g']:.3g} mg/g, {st['status']}, incubation {k}"
            ax.plot([], [], "o-", color=colour, ms=3, label=label)
        ax.set_title(f"{angle:g}°, {vel:g} m/s", fontsize=9)
        ax.set_xlabel("cumulative erodent mass (mg)", fontsize=8)
        ax.set_ylabel("cumulative removed mass (µg)", fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.suptitle(title(s, "removed mass; incubation dashed, steady slope solid", mass_loss=True,
                       width=int(14 * max(7.0, 4.4 * cols))), fontsize=9)
    fig.tight_layout()
    return save(fig, out / "steady_cumulative_removed_mass.png")


def plot_steady_rate_vs_angle(s, out):
    angles, vels, rate, lo, hi = steady_grid(s["steady_state"])
    colours = velocity_colours(len(vels))
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    for iv, vel in enumerate(vels):
        err = np.vstack([rate[:, iv] - lo[:, iv], hi[:, iv] - rate[:, iv]])
        err = np.where(np.isfinite(err), err, 0.0)
        ax.errorbar(angles + 0.4 * (iv - len(vels) / 2), rate[:, iv], yerr=err, fmt="o-", color=colours[iv],
                    capsize=3, label=f"{vel:g} m/s")
    ax.set_xlabel("impact angle (deg)")
    ax.set_ylabel("steady erosion rate (mg/g)")
    ax.set_xticks(angles)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title="velocity (bars: 95 % t over replicates)", title_fontsize=8)
    ax.set_title(title(s, "steady erosion rate vs angle", mass_loss=True, width=90), fontsize=9)
    fig.tight_layout()
    return save(fig, out / "steady_rate_vs_angle.png")


def plot_steady_rate_vs_velocity(s, out):
    t = s["steady_state"]
    angles, vels, rate, lo, hi = steady_grid(t)
    fits = t["velocity_exponent"]
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, max(len(angles), 1)))
    fig, ax = plt.subplots(figsize=(7.5, 5.8))
    vgrid = np.geomspace(np.nanmin(vels), np.nanmax(vels), 50)
    cases = s["cases"]
    for ia, angle in enumerate(angles):
        pts = [(float(c["velocity_m_s"]), c["steady_state"]["rate_mg_per_g"], c["steady_state"]["status"])
               for c in cases if float(c["angle_deg"]) == angle and c.get("steady_state")]
        for v, e, status in pts:
            if e > 0:
                ax.plot(v, e, "o" if status == "steady" else "x", color=colours[ia], ms=4)
        fit = next((f for f in fits if f.get("angle_deg") is not None and abs(f["angle_deg"] - angle) < 1e-9), None)
        label = f"{angle:g}°"
        if fit is not None:
            k, N = fit["prefactor_mg_per_g_at_1_m_s"], fit["N"]
            ax.plot(vgrid, k * vgrid ** N, "-", color=colours[ia], lw=1.2)
            if fit.get("ci95_low") is not None:
                # The band: N's interval pivoting about the fit at the geometric mean speed.
                vc = math.exp(np.mean(np.log(vels)))
                ec = k * vc ** N
                band = [ec * (vgrid / vc) ** n for n in (fit["ci95_low"], fit["ci95_high"])]
                ax.fill_between(vgrid, np.minimum(*band), np.maximum(*band), color=colours[ia], alpha=0.15)
            label += f": N = {N:.2f} {ci_text(fit)}"
        ax.plot([], [], "o-", color=colours[ia], label=label)
    pooled = next((f for f in fits if f.get("angle_deg") is None), None)
    extra = f"\ncommon N = {pooled['N']:.2f} {ci_text(pooled)}" if pooled else "\nno common N"
    if np.any(np.isfinite(rate) & (rate > 0)):
        ax.set_xscale("log")
        ax.set_yscale("log")
    ax.set_xticks(vels, [f"{v:g}" for v in vels])
    ax.minorticks_off()
    ax.set_xlabel("impact velocity V (m/s)")
    ax.set_ylabel("steady erosion rate E (mg/g)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, title="o steady replicate, x not steady / unresolved; band: N's 95 % interval",
              title_fontsize=7)
    ax.set_title(title(s, "steady erosion rate vs velocity", mass_loss=True, width=90) + extra, fontsize=9)
    fig.tight_layout()
    return save(fig, out / "steady_rate_vs_velocity.png")


def ok_cases(s):
    return [c for c in s["cases"] if c.get("status") == "ok"]


def plot_crater_depth(s, out):
    cases = ok_cases(s)
    vels = sorted({float(c["velocity_m_s"]) for c in cases})
    colours = velocity_colours(len(vels))
    fig, ax = plt.subplots(figsize=(7, 5))
    for iv, v in enumerate(vels):
        pts = sorted((float(c["angle_deg"]), c["crater_depth_m"]) for c in cases
                     if float(c["velocity_m_s"]) == v and c.get("crater_depth_m") is not None)
        if pts:
            a, d = zip(*pts)
            ax.plot(a, np.array(d) * 1e6, "o-", color=colours[iv], label=f"{v:g} m/s")
    ax.set_xlabel("impact angle (deg)")
    ax.set_ylabel("crater depth after all impacts (µm)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title="velocity", title_fontsize=8)
    ax.set_title(title(s, "crater depth vs impact angle"), fontsize=9)
    fig.tight_layout()
    return save(fig, out / "crater_depth_vs_angle.png")


def read_profile(directory, ref):
    import h5py  # only the discretised tiers need it
    with h5py.File(Path(directory) / ref["file"], "r") as f:
        return f[ref["along"]][:], f[ref["value"]][:]


def profiled(s, key):
    return [c for c in ok_cases(s) if c.get(key)]


def plot_crater_profiles(s, directory, out):
    cases = profiled(s, "crater_profile")
    if not cases:
        return None
    vmax = max(float(c["velocity_m_s"]) for c in cases)
    chosen = sorted((c for c in cases if float(c["velocity_m_s"]) == vmax), key=lambda c: c["angle_deg"])
    colours = plt.cm.viridis(np.linspace(0.0, 0.9, max(len(chosen), 1)))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for c, col in zip(chosen, colours):
        x, z = read_profile(directory, c["crater_profile"])
        ax.plot(x * 1e6, z * 1e6, "-", color=col, label=f"{c['angle_deg']:g}°")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("x along the track (µm)")
    ax.set_ylabel("surface height (µm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title=f"{vmax:g} m/s, angle", title_fontsize=8)
    ax.set_title(title(s, "crater profile along the track (y = 0) after all impacts"), fontsize=9)
    fig.tight_layout()
    return save(fig, out / "crater_profiles.png")


RESIDUAL_DEPTH_SHOWN_UM = 800  # the mesh below is coarse and the stress there small
RESIDUAL_ZOOM_UM = 250          # where the particles are: the zoom panel
RESIDUAL_WINDOW_SPACINGS = 3    # running-mean window, in particle spacings


def running_mean_by_depth(depth, values, window):
    """Mean of the values whose depth lies within window/2 of each point's depth (a centred running mean in depth).

    The column under the crater holds particles one spacing apart near the top,
    alternating in sign from one layer to the next, and element centres further
    apart below; a window of a few spacings averages the layers and leaves the
    coarser points below as they are.
    """
    depth, values = np.asarray(depth, float), np.asarray(values, float)
    out = np.empty_like(values)
    for i, d in enumerate(depth):
        near = np.abs(depth - d) <= window / 2
        out[i] = np.nanmean(values[near])
    return out


def plot_residual_stress(s, directory, out):
    cases = profiled(s, "residual_stress_profile")
    if not cases:
        return None
    angle = max(float(c["angle_deg"]) for c in cases)
    chosen = sorted((c for c in cases if float(c["angle_deg"]) == angle), key=lambda c: c["velocity_m_s"])
    colours = velocity_colours(len(chosen))
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(11, 5.4), gridspec_kw={"width_ratios": [1, 1.25]})
    windows, in_zoom = set(), [np.zeros(1)]
    for c, col in zip(chosen, colours):
        depth, sx = read_profile(directory, c["residual_stress_profile"])
        d_um, s_mpa = depth * 1e6, sx / 1e6
        in_zoom.append(s_mpa[d_um <= RESIDUAL_ZOOM_UM])
        spacing = (c.get("model_size") or {}).get("spacing_m")
        for a in (ax, zoom):
            a.plot(s_mpa, d_um, "o-", ms=2.5, lw=0.6, alpha=0.45, color=col)
        label = f"{c['velocity_m_s']:g} m/s"
        if spacing:
            window_um = RESIDUAL_WINDOW_SPACINGS * spacing * 1e6
            windows.add(f"{window_um:g} µm")
            smooth = running_mean_by_depth(d_um, s_mpa, window_um)
            for a in (ax, zoom):
                a.plot(smooth, d_um, "-", lw=2.2, color=col)
        for a in (ax, zoom):
            a.plot([], [], "-", lw=2.2, color=col, label=label)  # one legend entry per velocity
    for a, depth_um, what in ((ax, RESIDUAL_DEPTH_SHOWN_UM, f"top {RESIDUAL_DEPTH_SHOWN_UM} µm"),
                              (zoom, RESIDUAL_ZOOM_UM, f"zoom: top {RESIDUAL_ZOOM_UM} µm")):
        a.axvline(0, color="k", lw=0.5)
        a.set_ylim(depth_um, 0)
        a.set_xlabel("residual σ_x (MPa, tension positive)")
        a.set_ylabel("depth below the original surface (µm)")
        a.grid(alpha=0.3)
        a.set_title(what, fontsize=9)
    shown = np.concatenate(in_zoom)  # the zoom's stress range: the points it shows, and 0
    shown = shown[np.isfinite(shown)]
    pad = 0.05 * ((shown.max() - shown.min()) or 1.0)
    zoom.set_xlim(shown.min() - pad, shown.max() + pad)
    smooth_txt = (f"thin: the column as stored; thick: running mean over {RESIDUAL_WINDOW_SPACINGS} particle spacings "
                  f"({', '.join(sorted(windows))}) in depth" if windows else "the column as stored")
    zoom.legend(fontsize=8, title=f"{angle:g}°, velocity", title_fontsize=8, loc="lower left")
    fig.suptitle(title(s, "residual σ_x under the crater after all impacts") + "\n" + smooth_txt, fontsize=9)
    fig.tight_layout()
    return save(fig, out / "residual_stress.png")


ENERGY_CURVES = [("kinetic_spheres_j", "kinetic, spheres"), ("kinetic_target_j", "kinetic, target"),
                 ("internal_j", "internal"), ("contact_j", "contact"), ("viscous_j", "viscous + art. stress"),
                 ("hourglass_j", "hourglass"), ("boundary_j", "absorbed by the dampers"),
                 ("eroded_j", "eroded"), ("settling_j", "settling"), ("total_j", "total")]


DISCRETISED_TIERS = ("sph", "fe", "sph-fe")  # the tiers with energy histories and profiles


def energy_case(s, directory, case_id=None):
    """The case whose energy history is drawn: case_id, checked (Malformed naming it if it is no
    such case or has no history), else the case nearest 90 deg and 75 m/s (None if there is none)."""
    if case_id is None:
        cases = [c for c in s["cases"] if c["tier"] in DISCRETISED_TIERS
                 and (c.get("crater_profile") is not None or c.get("status") == "ok")]
        return min(cases, key=lambda c: (abs(float(c["angle_deg"]) - 90), abs(float(c["velocity_m_s"]) - 75)),
                   default=None)
    match = [c for c in s["cases"] if c["id"] == case_id]
    if not match:
        ids = [c["id"] for c in s["cases"]]
        few = ", ".join(ids[:5]) + (f", ... ({len(ids)} cases in all)" if len(ids) > 5 else "")
        raise Malformed(f"no case with id '{case_id}' in {Path(directory) / 'summary.json'}; valid ids: {few}")
    c = match[0]
    if c["tier"] not in DISCRETISED_TIERS:
        raise Malformed(f"case '{case_id}' is of the {c['tier']} tier, which has no energy history "
                        f"(only {', '.join(DISCRETISED_TIERS)} have one)")
    if not (Path(directory) / c["case_file"]).is_file():
        raise Malformed(f"case '{case_id}': its file {Path(directory) / c['case_file']} is missing")
    return c


def plot_energy_history(s, directory, c, path):
    import h5py
    with h5py.File(Path(directory) / c["case_file"], "r") as f:
        t = f["energy/time_s"][:]
        curves = [(label, f["energy/" + key][:]) for key, label in ENERGY_CURVES if "energy/" + key in f]
    fig, ax = plt.subplots(figsize=(8, 5))
    for label, e in curves:
        if e.size and np.nanmax(np.abs(e)) > 0:
            ax.plot(t * 1e6, e * 1e3, "-", lw=2 if label == "total" else 1.2, label=label)
    for im in c["impacts"]:
        if im.get("contact_start_s") is not None:
            ax.axvline(im["contact_start_s"] * 1e6, color="grey", lw=0.5, ls=":")
    ax.set_xlabel("time (µs); dotted: first contact of each sphere")
    ax.set_ylabel("energy, whole target (mJ)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    err = c.get("energy_balance_error")
    ax.set_title(title(s, f"energies of {c['id']}") +
                 (f"\nworst balance error {100 * err:.2f} % of the energy brought in" if err is not None else ""),
                 fontsize=9)
    fig.tight_layout()
    return save(fig, path)


def save(fig, path):
    fig.savefig(path, dpi=130)
    plt.close(fig)
    print(f"wrote {path}")
    return path


def main(argv):
    case_id = None
    if len(argv) == 4 and argv[2] == "--case":
        case_id = argv[3]
    elif len(argv) != 2:
        sys.exit("usage: plot_study.py DIR [--case ID]")
    directory = argv[1]
    try:
        s = load_summary(directory)
        out = Path(directory) / "plots"
        if case_id is not None:  # one case's energies, beside the default plots
            c = energy_case(s, directory, case_id)  # before writing anything
            out.mkdir(exist_ok=True)
            plot_energy_history(s, directory, c, out / f"energy_history_{case_id}.png")
            return
        fits = check_exponent_fits(s)  # before writing anything
        out.mkdir(exist_ok=True)
        plot_rate_vs_angle(s, out)
        plot_rate_vs_velocity(s, out, fits)
        plot_cumulative_mass_loss(s, out)
        if s.get("steady_state"):
            plot_steady_cumulative(s, out)
            plot_steady_rate_vs_angle(s, out)
            plot_steady_rate_vs_velocity(s, out)
        if any(c["tier"] in DISCRETISED_TIERS for c in s["cases"]):
            plot_crater_depth(s, out)
            plot_crater_profiles(s, directory, out)
            plot_residual_stress(s, directory, out)
            c = energy_case(s, directory)
            if c is not None:
                plot_energy_history(s, directory, c, out / "energy_history.png")
    except Malformed as e:
        sys.exit(f"plot_study.py: error: {e}")
    except (KeyError, TypeError, ValueError, IndexError, OSError) as e:
        sys.exit(f"plot_study.py: malformed {Path(directory) / 'summary.json'}: {type(e).__name__}: {e}")
    except AssertionError as e:
        sys.exit(f"plot_study.py: fit check failed: {e}")


if __name__ == "__main__":
    main(sys.argv)
