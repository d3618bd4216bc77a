#!/usr/bin/python3
"""Checks of erosion_case_test.sh on two output directories of the same spec."""
import json
import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import h5py
import numpy as np

failures = []


def check(ok, what):
    print(("PASS " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def case_of(d):
    s = json.loads((Path(d) / "summary.json").read_text())
    assert len(s["cases"]) == 1, "the spec must hold one case"
    return s["cases"][0]


a_dir, b_dir = sys.argv[1], sys.argv[2]
a, b = case_of(a_dir), case_of(b_dir)
check(a["status"] == "ok", f"status ok ({a['status']}: {a['diagnostics']})")
rate = a["erosion_rate_mg_per_g"]
check(rate is not None and math.isfinite(rate) and rate > 0, f"erosion rate finite and positive ({rate} mg/g)")
err = a["energy_balance_error"]
check(err is not None and abs(err) < 0.02, f"energy balance error {err} under 2 %")

loss = np.array(a["failed_mass_mg"], dtype=float)
check(len(loss) == 5, f"five cumulative masses ({len(loss)})")
check(bool(np.all(loss >= 0)), "mass loss never negative")
check(bool(np.all(np.diff(loss) >= 0)), "mass loss never decreases")
detached = np.array(a["detached_mass_mg"], dtype=float)
check(len(detached) == 5 and bool(np.all(detached >= 0)), "detached mass: five values, none negative")

# The erosion rate: least-squares slope of cumulative mass loss [mg] on cumulative impacting mass [g].
m = np.arange(1, len(loss) + 1) * a["impacting_mass_per_impact_g"]
mx, my = m.mean(), loss.mean()
slope = float(((m - mx) * (loss - my)).sum() / ((m - mx) ** 2).sum())
check(rate is not None and abs(slope - rate) <= 1e-9 * abs(slope), f"rate {rate} = hand slope {slope}")


def numbers(c):
    """Every number of a case except the wall times (the case's and its phases'), flattened."""
    out = []

    def walk(x, key):
        if key in ("wall_time_s", "phase_time_s"):
            return
        if isinstance(x, dict):
            for k in sorted(x):
                walk(x[k], k)
        elif isinstance(x, list):
            for v in x:
                walk(v, key)
        elif isinstance(x, (int, float)) and not isinstance(x, bool):
            out.append((key, x))

    walk(c, "")
    return out


# The summary of the coupled tier against its schema (its $refs resolved in
# results-schema/, nothing fetched).
import jsonschema  # noqa: E402

schema_dir = Path(__file__).resolve().parents[2] / "results-schema"
store = {p.as_uri(): json.loads(p.read_text()) for p in schema_dir.glob("*.schema.json")}
summary_path = schema_dir / "summary.schema.json"
resolver = jsonschema.RefResolver(base_uri=summary_path.as_uri(), referrer=store[summary_path.as_uri()], store=store)
validator = jsonschema.Draft202012Validator(store[summary_path.as_uri()], resolver=resolver)
problems = [e.message[:160] for e in validator.iter_errors(json.loads((Path(a_dir) / "summary.json").read_text()))]
check(not problems, f"summary.json valid against results-schema/summary.schema.json {problems[:2]}")

na, nb = numbers(a), numbers(b)
same = len(na) == len(nb) and all(x == y for x, y in zip(na, nb))
check(same, f"second run gives the same {len(na)} numbers")

# ParaView: every HDF dataset the XDMF names exists with the shape it names.
xmf = Path(a_dir) / "snapshots" / (a["id"] + ".xmf")
check(xmf.is_file(), f"{xmf.name} written")
if xmf.is_file():
    root = ET.parse(xmf).getroot()
    times = root.findall(".//Time")
    check(len(times) >= 3, f"{len(times)} snapshots in time")
    items = root.findall(".//DataItem")
    bad = []
    for it in items:
        file_name, path = it.text.strip().split(":", 1)
        dims = tuple(int(v) for v in it.get("Dimensions").split())
        with h5py.File(xmf.parent / file_name, "r") as f:
            if path not in f:
                bad.append(f"{path} missing")
                continue
            shape = f[path].shape
            if shape != dims and not (len(dims) == 1 and shape == (dims[0], 1)):
                bad.append(f"{path} {shape} != {dims}")
    check(not bad and len(items) > 0, f"{len(items)} datasets with the named shapes {bad[:3]}")
    grids = {g.get("Name") for g in root.findall(".//Grid")}
    check({"particles", "mesh", "spheres"} <= grids, f"particles, mesh and spheres grids ({sorted(grids)[:6]})")

sys.exit(1 if failures else 0)
