"""Shared pieces of scripts/ladder.py and scripts/stability_map.py.

Both tools write ordinary sweep specs (one per tier and resolution), run each
with `erosion run SPEC -o DIR -j N -q --no-plots` (which resumes: cases whose
files exist with a matching parameter hash are not recomputed) and read back
DIR/summary.json. This module holds what they share: reading and checking
their own spec files, building the generated study specs from a base spec,
running the engine, and naming the machine and commit for plot titles.
Run with Debian's /usr/bin/python3 (numpy, matplotlib); no other packages.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import spec_schema

REPO = Path(__file__).resolve().parent.parent
# How the tools treat the tiers; which tiers exist is the schema's to say.
CLOSED_FORM_TIERS = ("finnie", "bitter", "ode")
DISCRETE_TIERS = ("sph", "fe", "sph-fe")
assert sorted(CLOSED_FORM_TIERS + DISCRETE_TIERS) == sorted(spec_schema.tiers()), \
    "study_runs.py: the tiers differ from results-schema/sweep-spec.schema.json"


class SpecError(Exception):
    """A problem with a tool's own spec file or options: reported, exit 2."""


class EngineError(Exception):
    """`erosion` could not be run or reported bad input / an I/O error."""


# ---------------------------------------------------------------- spec reading

def read_json(path, what):
    try:
        return json.loads(Path(path).read_text())
    except OSError as e:
        raise SpecError(f"{what} {path}: cannot read ({e.strerror})")
    except ValueError as e:
        raise SpecError(f"{what} {path}: not valid JSON ({e})")


def field(obj, key, pointer, kind=None, default=None, required=True):
    """obj[key] checked for its type; errors name the JSON pointer of the field."""
    where = f"{pointer}/{key}"
    if key not in obj:
        if required:
            raise SpecError(f"{where}: missing")
        return default
    value = obj[key]
    if kind == "number":
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    elif kind == "positive":
        ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value) and value > 0
    elif kind == "integer":
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif kind == "string":
        ok = isinstance(value, str) and value != ""
    elif kind == "object":
        ok = isinstance(value, dict)
    elif kind == "list":
        ok = isinstance(value, list) and len(value) > 0
    else:
        ok = True
    if not ok:
        raise SpecError(f"{where}: must be {'a non-empty list' if kind == 'list' else 'a ' + kind} (got {value!r})")
    return value


def positive_list(obj, key, pointer):
    values = field(obj, key, pointer, "list")
    for i, v in enumerate(values):
        field({str(i): v}, str(i), f"{pointer}/{key}", "positive")
    return [float(v) for v in values]


def reject_unknown(obj, allowed, pointer):
    """Unknown keys are rejected, as the engine does: a typo must not pass silently."""
    for key in obj:
        if key not in allowed:
            raise SpecError(f"{pointer}/{key}: unknown key (allowed: {', '.join(sorted(allowed))})")


def check_against_spec_schema(value, subschema, where):
    """value must satisfy the sweep-spec schema's rule at `subschema` (e.g. a
    tool's cfl list item against "/$defs/particle_params/properties/cfl"):
    the tool says so before anything is written, in the schema's words."""
    found = spec_schema.problems(value, subschema=subschema)
    if found:
        raise SpecError(f"{where}: {found[0].split(': ', 1)[1]} (results-schema/sweep-spec.schema.json#{subschema})")
    return value


def check_halving(spacings, pointer):
    """Each spacing must be half the one before (the observed order assumes a ratio of 2)."""
    for i in range(1, len(spacings)):
        if not math.isclose(spacings[i], spacings[i - 1] / 2, rel_tol=1e-9):
            raise SpecError(f"{pointer}/{i}: must be half of {pointer}/{i - 1} "
                            f"({spacings[i - 1]:g} m / 2 = {spacings[i - 1] / 2:g} m; got {spacings[i]:g} m)")


# ------------------------------------------------------------- the base spec

def load_base(tool_spec_path, tool_spec):
    """The base study spec named by "base" (relative to the tool spec's folder), as
    `erosion validate --resolved` gives it: checked, its material inlined.

    The generated specs live under the output folder, where the engine cannot
    find materials/<name>.json; an inline material object resolves to the same
    material and so to the same case hashes.
    """
    base_path = (Path(tool_spec_path).resolve().parent / field(tool_spec, "base", "", "string")).resolve()
    read_json(base_path, "base spec")  # a clear error for a missing or broken file
    r = engine(["validate", "--resolved", str(base_path)])
    if r.returncode == 2:
        raise SpecError(f"base spec rejected by `erosion validate`: {r.stderr.strip()}")
    if r.returncode != 0:
        raise EngineError(f"erosion validate --resolved {base_path} exited {r.returncode}: {r.stderr.strip()}")
    return base_path, json.loads(r.stdout)


def spacing_label(spacing_m):
    """Stable text for a spacing in micrometres: 8e-05 -> '80um', 2.5e-06 -> '2.5um'."""
    return f"{spacing_m * 1e6:.6g}um"


def sph_block(spacing_m, rule):
    """Block sizes of the sph tier, which the scene builder does not plan:
    the larger of a fixed size and a number of spacings (so that coarse rungs
    still hold enough particles and satisfy the engine's 4 x / 6 x spacing floors)."""
    n = rule["spacings"]
    return (max(rule["min_half_width_m"], n * spacing_m), max(rule["min_depth_m"], n * spacing_m))


def read_sph_block_rule(tool_spec, pointer):
    r = field(tool_spec, "sph_block", pointer, "object", required=False,
              default={"min_half_width_m": 240e-6, "min_depth_m": 240e-6, "spacings": 12})
    reject_unknown(r, {"min_half_width_m", "min_depth_m", "spacings"}, f"{pointer}/sph_block")
    for key in ("min_half_width_m", "min_depth_m", "spacings"):
        field(r, key, f"{pointer}/sph_block", "positive")
    return r  # blocks too small for their spacing are caught by validate() on the generated specs


def model_params(tier, spacing_m, extra, sph_rule):
    """model.params of one generated spec (None for the closed-form tiers without extras)."""
    params = dict(extra or {})
    if tier in DISCRETE_TIERS:
        params["spacing_m"] = spacing_m
        if tier == "sph":
            params["block_half_width_m"], params["block_depth_m"] = sph_block(spacing_m, sph_rule)
    return params or None


def study_spec(base, name, description, grid, tier, params, impacts=None):
    """A sweep spec: the base spec's target, erodent, impacts and rate measure, our grid and model."""
    spec = {"name": name, "description": description,
            "target": base["target"], "erodent": base["erodent"],
            "impacts": impacts if impacts is not None else base.get("impacts", {"count": 5, "pattern": "same-point"}),
            "grid": grid,
            "model": {"tier": tier, **({"params": params} if params else {})},
            "output": {"plots": False}}
    if "rate" in base:  # the base's measure of removed mass (and steady state), not the default's
        spec["rate"] = base["rate"]
    return spec


def write_json(path, obj):
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(obj, indent=2) + "\n"
    if not path.is_file() or path.read_text() != text:  # unchanged files keep their time stamps
        path.write_text(text)
    return path


# ---------------------------------------------------------------- the engine

def erosion_binary():
    build = os.environ.get("EROSION_BUILD_DIR", str(REPO / "build"))
    return Path(build) / "sweeps" / "erosion"


def engine(args, capture=True):
    exe = erosion_binary()
    try:
        return subprocess.run([str(exe), *args], text=True, capture_output=capture)
    except OSError as e:  # e.g. the binary is being relinked
        raise EngineError(f"cannot run {exe}: {e.strerror}")


def validate(spec_path):
    """Bad generated specs stop the tool before anything runs: the schema's
    rules here, then `erosion validate` (rules across fields, exit 2)."""
    found = spec_schema.problems(read_json(spec_path, "generated spec"))
    if found:
        raise SpecError(f"generated spec {spec_path} breaks results-schema/sweep-spec.schema.json at {found[0]}")
    r = engine(["validate", str(spec_path)])
    if r.returncode == 2:  # the engine's own rule on a field we passed through (e.g. a tier's params)
        raise SpecError(f"generated spec rejected by `erosion validate`: {(r.stderr or r.stdout).strip()}")
    if r.returncode != 0:
        raise EngineError(f"erosion validate {spec_path} exited {r.returncode}: {(r.stderr or r.stdout).strip()}")


def expected_cases(spec_path):
    """{(angle, velocity): case id} of a spec, from `erosion expand` (ids carry the parameter hash)."""
    r = engine(["expand", str(spec_path), "--format", "json"])
    if r.returncode != 0:
        raise EngineError(f"erosion expand {spec_path}: {(r.stderr or r.stdout).strip()}")
    return {(c["angle_deg"], c["velocity_m_s"]): c["id"] for c in json.loads(r.stdout)}


def cases_done(spec_path, run_dir):
    """How many of a spec's cases already have their result file in run_dir (for --dry-run)."""
    ids = expected_cases(spec_path).values()
    return sum((Path(run_dir) / "cases" / f"{i}.h5").is_file() for i in ids), len(ids)


def run_study(spec_path, run_dir, jobs):
    """erosion run; exit 1 (a case failed or went unstable) is a result, not an error."""
    r = engine(["run", str(spec_path), "-o", str(run_dir), "-j", str(jobs), "-q", "--no-plots"], capture=False)
    if r.returncode == 130:
        raise KeyboardInterrupt
    if r.returncode not in (0, 1):
        raise EngineError(f"erosion run {spec_path} -o {run_dir} exited {r.returncode}")


def load_cases(run_dir):
    """The cases of run_dir/summary.json by id, and the engine's code version ({} and None if not run)."""
    path = Path(run_dir) / "summary.json"
    if not path.is_file():
        return {}, None
    s = read_json(path, "summary")
    return {c["id"]: c for c in s.get("cases", [])}, s.get("code_version")


def case_code_version(run_dir, case):
    """The engine version that computed a case, from its case file (a resumed
    summary names only the newest engine); None when there is no file."""
    if not case or not case.get("case_file"):
        return None
    import h5py
    path = Path(run_dir) / case["case_file"]
    if not path.is_file():
        return None
    with h5py.File(path, "r") as f:
        return str(f.attrs.get("code_version", "unknown"))


def dry_run_dir():
    return tempfile.TemporaryDirectory(prefix="erosion-plan-")


# ------------------------------------------------------------ machine and commit

def machine_line():
    """'AMD EPYC, 2 cores, commit 23b1be9-dirty': what a timing plot must say about itself."""
    model = "unknown CPU"
    try:
        for line in subprocess.run(["lscpu"], text=True, capture_output=True).stdout.splitlines():
            if line.startswith("Model name:"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    cores = os.cpu_count()
    try:
        cores = int(subprocess.run(["nproc"], text=True, capture_output=True).stdout.strip())
    except (OSError, ValueError):
        pass
    commit = subprocess.run(["git", "-C", str(REPO), "describe", "--always", "--dirty"],
                            text=True, capture_output=True).stdout.strip() or "unknown commit"
    return f"{model}, {cores} cores, commit {commit}"


def finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def run_tool(tool, body):
    """Runs body() and maps its outcome to the tools' exit codes: 0 done,
    2 bad spec or options, 3 the engine could not run, 130 interrupted."""
    try:
        body()
    except SpecError as e:
        print(f"{tool}: error: {e}", file=sys.stderr)
        return 2
    except EngineError as e:
        print(f"{tool}: engine error: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print(f"{tool}: interrupted (finished cases are kept; rerun to resume)", file=sys.stderr)
        return 130
    return 0
