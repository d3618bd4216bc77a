#!/usr/bin/python3
"""Plot an export of `erosion export` against the study's data: plot_export.py EXPORT.json

Writes EXPORT.png beside the JSON: left, the measured rates (markers) and the
fitted model at the same points (lines) against the impact angle, one colour
per speed; right, fitted against measured on log axes with the 1:1 line.
A generic export (the table itself) draws the left panel only.
"""
import json
import sys
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: plot_export.py EXPORT.json")
    path = Path(argv[1])
    try:
        e = json.loads(path.read_text())
        pts = e["points"]
        model = e["model"]
    except (OSError, ValueError, KeyError) as err:
        sys.exit(f"plot_export.py: {path}: not an erosion export ({err})")
    fitted = model != "generic"
    fig, axes = plt.subplots(1, 2 if fitted else 1, figsize=(12 if fitted else 6.5, 5.0), squeeze=False)
    ax = axes[0][0]
    speeds = sorted({p["velocity_m_s"] for p in pts})
    colours = plt.cm.plasma(np.linspace(0.0, 0.85, max(len(speeds), 1)))
    for colour, v in zip(colours, speeds):
        at = sorted((p for p in pts if p["velocity_m_s"] == v), key=lambda p: p["angle_deg"])
        a = [p["angle_deg"] for p in at]
        ax.plot(a, [p["measured_mg_per_g"] for p in at], "o", color=colour, label=f"{v:g} m/s")
        if fitted:
            ax.plot(a, [p["fitted_mg_per_g"] for p in at], "-", color=colour, lw=1.2)
    ax.set_xlabel("impact angle (deg)")
    ax.set_ylabel("erosion rate (mg/g)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, title="markers: study; lines: fit" if fitted else "speed", title_fontsize=8)
    if fitted:
        ax = axes[0][1]
        m = np.array([p["measured_mg_per_g"] for p in pts])
        f = np.array([p["fitted_mg_per_g"] for p in pts])
        ax.loglog(m, f, "o", ms=4)
        lo, hi = min(m.min(), f.min()) / 1.5, max(m.max(), f.max()) * 1.5
        ax.plot([lo, hi], [lo, hi], "k--", lw=0.8, label="1:1")
        ax.set_xlabel("study (mg/g)")
        ax.set_ylabel("fit (mg/g)")
        ax.grid(alpha=0.3, which="both")
        coeffs = ", ".join(f"{c['name']} = {c['value']:.3g}" for c in e["coefficients"][:4])
        ax.set_title(f"{coeffs}; rms ln residual {e.get('rms_ln_residual') or float('nan'):.3g}", fontsize=8)
        ax.legend(fontsize=8)
    ctx = e["applies_to"]
    left = len(e.get("left_out", []))
    fig.suptitle("\n".join(textwrap.wrap(
        f"{ctx['study']} — export for {model}: {e['form']} ({ctx['rates']}; {left} points left out)", 130)), fontsize=9)
    fig.tight_layout()
    out = path.with_suffix(".png")
    fig.savefig(out, dpi=130)
    print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv)
