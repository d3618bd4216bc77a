#!/usr/bin/python3
"""Checks the output of cases/verify/patch-steady-sph.json (patch_steady_test.sh)."""
import json
import sys
from pathlib import Path

import h5py
import jsonschema
import numpy as np

run = Path(sys.argv[1])
s = json.loads((run / "summary.json").read_text())
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


cases = s["cases"]
check(s["replicates"] == 2 and len(cases) == 2, "two replicates of the one grid point")
check([c["id"][:12] for c in cases] == ["a90_v105_r1-", "a90_v105_r2-"], "replicate ids a90_v105_r1-, _r2-")
check(cases[0]["seed"] == 3 and cases[1]["seed"] != 3, "replicate 1 keeps the spec's seed, replicate 2 has its own")
for c in cases:
    with h5py.File(run / c["case_file"], "r") as f:
        ox, oy = f["impacts/offset_x_m"][()], f["impacts/offset_y_m"][()]
    check(len(ox) == 8 and np.all(np.abs(ox) <= 150e-6) and np.all(np.abs(oy) <= 150e-6),
          f"{c['id']}: 8 aim points in the 300 um patch")
    removed = np.array(c["removed_mass_mg"])
    check(np.allclose(removed, np.array(c["failed_mass_mg"]) + np.array(c["detached_mass_mg"]), rtol=1e-12, atol=0),
          f"{c['id']}: removed = failed + detached after every impact")
    st = c["steady_state"]
    check(st is not None and st["status"] in ("steady", "not steady", "unresolved"), f"{c['id']}: a steady-state status")
    # The rate by hand: the last batches x batch_size increments after the join, over one sphere's mass.
    inc = np.diff(np.concatenate([[0.0], removed]))
    k, b, m = st["incubation_impacts"], st["batches"], st["batch_size"]
    check(b == min(10, 8 - k) and m == (8 - k) // b, f"{c['id']}: batches of the steady increments ({b} x {m})")
    by_hand = inc[8 - b * m:].mean() / c["impacting_mass_per_impact_g"]
    check(abs(st["rate_mg_per_g"] - by_hand) <= 1e-12 * max(1.0, by_hand),
          f"{c['id']}: steady rate {st['rate_mg_per_g']:.6g} = mean increment / sphere mass {by_hand:.6g}")
    q, rho = c["loss_quantum_mg"], s["spec"]["target"]["material"]["density_kg_m3"]
    check(abs(q - rho * 4e-5 ** 3 * 1e6) < 1e-9 * q, f"{c['id']}: loss quantum = rho s^3 (full model)")

t = s["steady_state"]
rates = [c["steady_state"]["rate_mg_per_g"] for c in cases]
check(abs(t["rate_mg_per_g"][0][0] - np.mean(rates)) <= 1e-12 * max(rates), "table: mean of the replicates' steady rates")
check(t["replicates"][0][0] == 2 and t["ci95_low"][0][0] <= t["rate_mg_per_g"][0][0] <= t["ci95_high"][0][0],
      "table: two replicates, the mean inside its interval")
half = 12.706 * np.std(rates, ddof=1) / np.sqrt(2)
check(abs((t["ci95_high"][0][0] - t["ci95_low"][0][0]) / 2 - half) <= 1e-3 * half, "table: t(0.975, 1) interval")
check(t["velocity_exponent"] == [], "no exponent from one speed")

schema_dir = Path(__file__).resolve().parents[2] / "results-schema"
store = {p.as_uri(): json.loads(p.read_text()) for p in schema_dir.glob("*.schema.json")}
summary_path = schema_dir / "summary.schema.json"
resolver = jsonschema.RefResolver(base_uri=summary_path.as_uri(), referrer=store[summary_path.as_uri()], store=store)
validator = jsonschema.Draft202012Validator(store[summary_path.as_uri()], resolver=resolver)
problems = [e.message[:160] for e in validator.iter_errors(s)]
check(not problems, f"summary.json valid against the schema {problems[:2]}")
with h5py.File(run / "results.h5", "r") as f:
    check("steady_state" in f and "erosion_rate_mg_per_g" in f["steady_state"], "results.h5: /steady_state table")
    g = f["cases"][cases[0]["id"]]
    check("steady_state" in g and "cumulative_removed_mass_mg" in g, "results.h5: the case's steady state and removed mass")

sys.exit(1 if failures else 0)
