#!/usr/bin/python3
"""Exit 0 when two runs' summary.json are equal but for wall times, else 1.

    same_summary.py DIR_A DIR_B

Resumed, sharded and MPI runs must give an uninterrupted run's summary; only
the cases' and the run's wall times (and the cases' wall time per phase) may differ.
"""
import json
import sys


def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in ("wall_time_s", "phase_time_s")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x


a, b = (strip(json.load(open(f"{d}/summary.json"))) for d in sys.argv[1:3])
sys.exit(0 if a == b else f"summaries differ: {sys.argv[1]} and {sys.argv[2]}")
