#!/usr/bin/python3
"""The economy table's verdicts: a change beyond the tolerance is 'exceeds'
only when it is also beyond the scatter of the measure; within the scatter it
is 'unresolved'. Hand-made measures, so each verdict is known in advance."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "scripts"))
import economy  # noqa: E402

TOL = {"erosion_rate": 0.10, "crater_depth": 0.05, "residual_sigma_x": 0.10}


def measures(rate, crater=50e-6, top=-300e6, low=-600e6, wall=10.0):
    return {"wall_time_s": wall, "erosion_rate": rate, "crater_depth": crater,
            "residual_sigma_x_top": top, "residual_sigma_x_min": low}


def main():
    complete = measures(1.00, wall=40.0)
    # 30 % off in rate, everything else equal
    off = measures(1.30)
    r = economy.compare(off, complete, TOL)
    assert r["verdict"] == "exceeds" and r["exceeded"] == ["erosion_rate"], r
    assert abs(r["changes"]["erosion_rate"] - 0.30) < 1e-12 and abs(r["saved"] - 4.0) < 1e-12, r
    # the same change inside a +-40 % scatter of the rate: not resolved
    noise = economy.scatter(measures(1.0), [measures(0.6), measures(1.25)])
    assert abs(noise["erosion_rate"] - 0.40) < 1e-12 and noise["crater_depth"] == 0.0, noise
    r = economy.compare(off, complete, TOL, noise)
    assert r["verdict"] == "unresolved" and r["unresolved"] == ["erosion_rate"], r
    # beyond the scatter: exceeds again
    r = economy.compare(measures(1.5), complete, TOL, noise)
    assert r["verdict"] == "exceeds", r
    # inside the tolerance: within, whatever the scatter
    assert economy.compare(measures(1.05), complete, TOL, noise)["verdict"] == "within"
    # a crater change beyond 5 % is not hidden by the rate's scatter
    r = economy.compare(measures(1.0, crater=56e-6), complete, TOL, noise)
    assert r["verdict"] == "exceeds" and r["exceeded"] == ["crater_depth"], r
    # a missing neighbour: no scatter
    assert economy.scatter(measures(1.0), [None, measures(1.1)]) is None
    assert economy.compare(None, complete, TOL)["verdict"] == "not run"
    print("economy verdicts: 7 checks passed")


if __name__ == "__main__":
    main()
