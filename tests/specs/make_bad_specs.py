#!/usr/bin/env python3
"""Writes tests/specs/bad/*.json: one broken sweep spec per rule, each made
from tests/specs/good-small.json by one change. The expected JSON pointer of
each error is in bad/expected.json. Files named semantic-* break rules that
only the C++ loader can check (JSON Schema cannot express them)."""
import copy, json, os

here = os.path.dirname(os.path.abspath(__file__))
good = json.load(open(os.path.join(here, "good-small.json")))
MAT = json.load(open(os.path.join(here, "..", "..", "cases", "materials", "ti6al4v.json")))

def spec(change):
    s = copy.deepcopy(good)
    change(s)
    return s

def setp(path, value):
    def f(s):
        node = s
        for k in path[:-1]:
            node = node[k]
        node[path[-1]] = value
    return f

def delp(path):
    def f(s):
        node = s
        for k in path[:-1]:
            node = node[k]
        del node[path[-1]]
    return f

def inline_material(change):
    def f(s):
        m = copy.deepcopy(MAT)
        change(m)
        s["target"]["material"] = m
    return f

cases = {
    "unknown-top-key": (setp(["colour"], "red"), "/colour"),
    "unknown-erodent-key": (setp(["erodent", "radius_m"], 1e-4), "/erodent/radius_m"),
    "name-wrong-type": (setp(["name"], 42), "/name"),
    "angle-zero": (setp(["grid", "angle_deg"], [0, 30]), "/grid/angle_deg/0"),
    "angle-above-90": (setp(["grid", "angle_deg"], [30, 95]), "/grid/angle_deg/1"),
    "angle-negative-from": (setp(["grid", "angle_deg"], {"from": -15, "to": 90, "step": 15}), "/grid/angle_deg/from"),
    "angle-not-number": (setp(["grid", "angle_deg"], [30, "45"]), "/grid/angle_deg/1"),
    "velocity-zero": (setp(["grid", "velocity_m_s"], [0, 75]), "/grid/velocity_m_s/0"),
    "velocity-negative": (setp(["grid", "velocity_m_s"], [-60]), "/grid/velocity_m_s/0"),
    "grid-empty-angles": (setp(["grid", "angle_deg"], []), "/grid/angle_deg"),
    "grid-missing-velocity": (delp(["grid", "velocity_m_s"]), "/grid/velocity_m_s"),
    "step-zero": (setp(["grid", "velocity_m_s"], {"from": 60, "to": 105, "step": 0}), "/grid/velocity_m_s/step"),
    "one-impact": (setp(["impacts", "count"], 1), "/impacts/count"),
    "impacts-not-integer": (setp(["impacts", "count"], 2.5), "/impacts/count"),
    "pattern-unknown": (setp(["impacts", "pattern"], "spiral"), "/impacts/pattern"),
    "footprint-without-radius": (setp(["impacts", "pattern"], "footprint"), "/impacts/footprint_radius_m"),
    "diameter-negative": (setp(["erodent", "diameter_m"], -5e-4), "/erodent/diameter_m"),
    "density-missing": (delp(["erodent", "density_kg_m3"]), "/erodent/density_kg_m3"),
    "erodent-not-rigid": (setp(["erodent", "rigid"], False), "/erodent/rigid"),
    "shape-cube": (setp(["erodent", "shape"], "cube"), "/erodent/shape"),
    "tier-unknown": (setp(["model", "tier"], "magic"), "/model/tier"),
    "ode-param-out-of-range": (setp(["model", "params"], {"constraint_factor": 0.5}), "/model/params/constraint_factor"),
    "ode-param-unknown": (setp(["model", "params"], {"smoothing": 1.2}), "/model/params/smoothing"),
    "material-missing-field": (inline_material(lambda m: m["johnson_cook"].pop("B_pa")), "/target/material/johnson_cook/B_pa"),
    "material-negative-density": (inline_material(lambda m: m.__setitem__("density_kg_m3", -1)), "/target/material/density_kg_m3"),
    "material-poisson-too-big": (inline_material(lambda m: m["elastic"].__setitem__("poisson_ratio", 0.7)), "/target/material/elastic/poisson_ratio"),
    "material-wrong-type": (setp(["target", "material"], 7), "/target/material"),
    "compare-tier-unknown": (setp(["output", "compare_tiers"], ["hutchings"]), "/output/compare_tiers/0"),
    "resolution-unknown": (setp(["model"], {"tier": "sph-fe", "params": {"resolution": "ultra"}}), "/model/params/resolution"),
    "wave-clearance-unknown": (setp(["model"], {"tier": "sph-fe", "params": {"resolution": "quick", "wave_clearance": "never"}}), "/model/params/wave_clearance"),
    "sph-fe-no-spacing": (setp(["model"], {"tier": "sph-fe", "params": {"growth_ratio": 1.3}}), "/model/params/spacing_m"),
    "snapshot-interval-negative": (setp(["output", "snapshot_interval_s"], -1e-6), "/output/snapshot_interval_s"),
    "semantic-damage-radius-below-spacing": (setp(["model"], {"tier": "sph-fe", "params": {"resolution": "quick", "damage_radius_m": 1e-5}}), "/model/params/damage_radius_m"),
    "semantic-damage-radius-on-fe": (setp(["model"], {"tier": "fe", "params": {"resolution": "quick", "damage_radius_m": 4e-5}}), "/model/params/damage_radius_m"),
    "resolution-on-sph": (setp(["model"], {"tier": "sph", "params": {"resolution": "quick", "spacing_m": 2e-5, "block_half_width_m": 2e-4, "block_depth_m": 2e-4}}), "/model/params/resolution"),
    "semantic-snapshots-on-ode": (setp(["output", "snapshot_interval_s"], 1e-6), "/output/snapshot_interval_s"),
    "semantic-unknown-material": (setp(["target", "material"], "unobtainium"), "/target/material"),
    "semantic-duplicate-angle": (setp(["grid", "angle_deg"], [30, 30]), "/grid/angle_deg/1"),
    "semantic-to-below-from": (setp(["grid", "velocity_m_s"], {"from": 105, "to": 60, "step": 15}), "/grid/velocity_m_s/to"),
    "semantic-melt-below-room": (inline_material(lambda m: m["thermal"].__setitem__("melt_temperature_k", 200)), "/target/material/thermal/melt_temperature_k"),
    "semantic-angle-rounds-to-zero": (setp(["grid", "angle_deg"], [1e-4, 30]), "/grid/angle_deg/0"),
    "semantic-duplicate-compare-tier": (setp(["output", "compare_tiers"], ["finnie", "finnie"]), "/output/compare_tiers/1"),
    "semantic-no-failure-strain": (inline_material(lambda m: m["johnson_cook_damage"].__setitem__("d1", -0.3)), "/target/material/johnson_cook_damage"),
}

out = os.path.join(here, "bad")
os.makedirs(out, exist_ok=True)
expected = {}
for name, (change, pointer) in sorted(cases.items()):
    with open(os.path.join(out, name + ".json"), "w") as f:
        json.dump(spec(change), f, indent=2)
        f.write("\n")
    expected[name] = pointer
with open(os.path.join(out, "expected.json"), "w") as f:
    json.dump(expected, f, indent=2, sort_keys=True)
    f.write("\n")
print(f"wrote {len(cases)} bad specs to {out}")
