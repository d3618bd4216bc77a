#!/usr/bin/python3
"""How the SPH target moves between impacts, from a case's snapshot file.

Usage: snapshot_motion.py SNAPSHOTS.h5 [--every K]
Prints one line per snapshot: time, spheres launched, failed particles, the
sum of damage and of plastic strain over the intact particles, the fastest
intact particle, the rms speed of the crater floor (intact particles within
100 um of the axis, 30-120 um deep) and, for the fastest particle, its
speed relative to the mean of its neighbours (within 1.5 spacings). A
relative speed close to its own speed is particle-scale motion (a mode of
the discretisation), not a coherent motion of the crater floor.
The file may be one a run is still writing: it is copied first.
"""
import argparse
import shutil
import tempfile

import h5py
import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("snapshots")
    ap.add_argument("--every", type=int, default=1, help="print every K-th snapshot")
    a = ap.parse_args()
    with tempfile.NamedTemporaryFile(suffix=".h5") as tmp:
        shutil.copy(a.snapshots, tmp.name)
        with h5py.File(tmp.name, "r") as h:
            keys = sorted(k for k in h.keys() if k.startswith("snapshot"))
            print(f"{'snapshot':>15} {'t_us':>6} {'spheres':>7} {'failed':>6} {'sum_D':>8} {'sum_eps':>8} "
                  f"{'vmax':>6} {'floor_rms':>9} {'v_rel_nb':>8}")
            for k in keys[:: a.every]:
                g = h[k]
                P = g["particles"]
                x, V = P["xyz"][:], P["velocity"][:]
                intact = P["failed"][:] == 0
                v = np.linalg.norm(V, axis=1)
                spheres = len(g["spheres"]["xyz"]) if "spheres" in g else 0
                r = np.hypot(x[:, 0], x[:, 1])
                floor = intact & (x[:, 2] < -30e-6) & (x[:, 2] > -120e-6) & (r < 100e-6)
                floor_rms = np.sqrt((v[floor] ** 2).mean()) if floor.any() else 0.0
                i = int(np.argmax(np.where(intact, v, -1.0)))
                spacing = np.sort(np.linalg.norm(x[intact] - x[i], axis=1))[1] if intact.sum() > 1 else 0.0
                d = np.linalg.norm(x - x[i], axis=1)
                nb = (d > 0) & (d < 1.5 * spacing) & intact
                rel = np.linalg.norm(V[i] - V[nb].mean(axis=0)) if nb.any() else float("nan")
                print(f"{k:>15} {1e6 * g.attrs.get('time_s', 0.0):6.2f} {spheres:7d} {int((~intact).sum()):6d} "
                      f"{P['damage'][:][intact].sum():8.2f} {P['plastic_strain'][:][intact].sum():8.2f} "
                      f"{v[intact].max():6.2f} {floor_rms:9.2f} {rel:8.2f}")


if __name__ == "__main__":
    main()
