"""The run records of batch sweeps: <dir>/<sweep>[.shard-k-of-N].jsonl, one JSON object a line
(the keys are listed in docs/SWEEPS.md). One row a run in a pandas DataFrame, in file order
(files sorted by name).

Columns: source ("file:line"), file, run_index, run_id, sweep, world, family (a generated world
"<key>.w<seed>" belongs to the family "<key>"), mission_file, axes and overrides (dicts in file
order), seed, start_north_m, start_east_m, start_compass_heading_deg,
start_distance_to_contour_m, duration_s, error ("" when the run ran), ok, behavior, the metric
scalars (contour_coverage, feature_precision, time_on_target, path_length_m, revisit_ratio,
nav_error_final_m, nav_error_max_m, grounded), features_lost, first_detection_s (+inf: never),
detected, time_to_coverage (dict level -> s, +inf never), cov_t / cov_v (numpy arrays of the
coverage_over_time samples).

A number written as null reads as NaN; a time to a coverage level written as null reads as +inf.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

NAN = float("nan")
INF = float("inf")
MAX_ERRORS = 20

# Keys of a record that the analysis uses, with the value a record without them gets.
METRIC_DEFAULTS = {
    "feature_precision": NAN,
    "time_on_target": 0.0,
    "path_length_m": 0.0,
    "revisit_ratio": 0.0,
    "nav_error_final_m": 0.0,
    "nav_error_max_m": 0.0,
}
BEHAVIOR_SUFFIXES = {
    "reactive_baseline": "reactive",
    "sclc_baseline": "sclc",
    "lawnmower_survey": "lawnmower",
}


class RecordError(ValueError):
    """A malformed record: the message names the key."""


@dataclass
class Loaded:
    files: list[str] = field(default_factory=list)
    runs: pd.DataFrame | None = None
    errors: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def world_family(world: str) -> str:
    """ "<key>.w<digits>" -> "<key>"; any other name is its own family."""
    p = world.rfind(".w")
    if p <= 0 or p + 2 >= len(world) or not world[p + 2 :].isdigit():
        return world
    return world[:p]


def list_run_files(directory: str) -> list[str]:
    """The *.jsonl files of `directory`, sorted by name; a sweep's merged "<sweep>.jsonl" hides
    its shards "<sweep>.shard-k-of-N.jsonl". Raises OSError when it is not a folder."""
    if not os.path.isdir(directory):
        raise OSError(f"'{directory}' is not a folder")
    names = sorted(
        n
        for n in os.listdir(directory)
        if len(n) > 6 and n.endswith(".jsonl") and os.path.isfile(os.path.join(directory, n))
    )
    merged = {n[:-6] for n in names if ".shard-" not in n}
    files = []
    for n in names:
        shard = n.find(".shard-")
        if shard >= 0 and n[:shard] in merged:
            continue
        files.append(os.path.join(directory, n))
    return files


def _number(rec: dict, key: str, required: bool, default: float = NAN) -> float:
    if key not in rec:
        if required:
            raise RecordError(f"missing key '{key}'")
        return default
    v = rec[key]
    if v is None:
        return NAN
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise RecordError(f"key '{key}': expected a number")
    return float(v)


def _text(rec: dict, key: str, required: bool) -> str:
    if key not in rec:
        if required:
            raise RecordError(f"missing key '{key}'")
        return ""
    v = rec[key]
    if not isinstance(v, str):
        raise RecordError(f"key '{key}': expected a string")
    return v


def _integer(rec: dict, key: str, required: bool, default: int = 0) -> int:
    if key not in rec:
        if required:
            raise RecordError(f"missing key '{key}'")
        return default
    v = rec[key]
    if isinstance(v, bool) or not isinstance(v, int):
        if isinstance(v, float) and v.is_integer():
            return int(v)
        raise RecordError(f"key '{key}': expected an integer")
    return v


def _scalar_map(rec: dict, key: str, required: bool) -> dict:
    if key not in rec:
        if required:
            raise RecordError(f"missing key '{key}'")
        return {}
    v = rec[key]
    if not isinstance(v, dict):
        raise RecordError(f"key '{key}': expected an object")
    out = {}
    for k, x in v.items():  # as the batch's own reader (json.cc, scalarMap) writes them
        if isinstance(x, str):
            out[k] = x
        elif isinstance(x, bool):
            out[k] = "true" if x else "false"
        elif isinstance(x, (int, float)):
            out[k] = "%.10g" % float(x)
        elif x is None:
            out[k] = "null"
        else:
            raise RecordError(f"key '{key}': member '{k}' is not a string, number, bool or null")
    return out


def parse_record(rec: object) -> dict:
    """One record as a row dict. Raises RecordError naming the key."""
    if not isinstance(rec, dict):
        raise RecordError("a run record must be a JSON object")
    row = {
        "run_index": _integer(rec, "run_index", True),
        "run_id": _text(rec, "run_id", True),
        "sweep": _text(rec, "sweep", True),
        "world": _text(rec, "world", True),
        "mission_file": _text(rec, "mission_file", False),
        "axes": _scalar_map(rec, "axes", True),
        "overrides": _scalar_map(rec, "overrides", False),
        "seed": _integer(rec, "seed", True),
        "start_north_m": NAN,
        "start_east_m": NAN,
        "start_compass_heading_deg": NAN,
    }
    if row["seed"] < 0:
        raise RecordError("key 'seed': must not be negative")
    start = rec.get("start")
    if start is not None:
        if not isinstance(start, dict):
            raise RecordError("key 'start': expected an object")
        for k in ("north_m", "east_m", "compass_heading_deg"):
            row["start_" + k] = _number(start, k, False)
    row["start_distance_to_contour_m"] = _number(rec, "start_distance_to_contour_m", False)
    row["duration_s"] = _number(rec, "duration_s", False)
    if "error" not in rec:
        raise RecordError("missing key 'error'")
    err = rec["error"]
    if err is not None and not isinstance(err, str):
        raise RecordError("key 'error': expected null or a string")
    row["error"] = "" if err is None else (err or "error")
    row["ok"] = row["error"] == ""
    behavior = row["axes"].get("behavior", "")
    adaptive = _text(rec, "adaptive_behavior", False) if row["ok"] else ""
    if not behavior:
        behavior = BEHAVIOR_SUFFIXES.get(adaptive, adaptive) or "unknown"
    row["behavior"] = behavior
    row["family"] = world_family(row["world"])
    if not row["ok"]:
        row.update(
            contour_coverage=NAN,
            grounded=False,
            features_lost=0,
            first_detection_s=INF,
            detected=False,
            time_to_coverage={},
            cov_t=np.empty(0),
            cov_v=np.empty(0),
            **{k: NAN for k in METRIC_DEFAULTS},
        )
        return row
    row["contour_coverage"] = _number(rec, "contour_coverage", True)
    for k, d in METRIC_DEFAULTS.items():
        row[k] = _number(rec, k, False, d)
    grounded = rec.get("grounded", False)
    if not isinstance(grounded, bool):
        raise RecordError("key 'grounded': expected true or false")
    row["grounded"] = grounded
    row["features_lost"] = _integer(rec, "features_lost", False)
    t = _number(rec, "time_to_first_detection_s", True)
    row["first_detection_s"] = t if math.isfinite(t) and t >= 0.0 else INF
    row["detected"] = math.isfinite(row["first_detection_s"])
    times = {}
    tc = rec.get("time_to_coverage_s", {})
    if not isinstance(tc, dict):
        raise RecordError("key 'time_to_coverage_s': expected an object")
    for k, v in tc.items():
        try:
            level = float(k)
        except ValueError:
            raise RecordError(f"key 'time_to_coverage_s': level '{k}' is not a number") from None
        if not math.isfinite(level):
            raise RecordError(f"key 'time_to_coverage_s': level '{k}' is not a number")
        if v is None:
            times[level] = INF
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            times[level] = float(v)
        else:
            raise RecordError(f"key 'time_to_coverage_s': level '{k}': expected a number or null")
    row["time_to_coverage"] = times
    if "coverage_over_time" not in rec:
        raise RecordError("missing key 'coverage_over_time'")
    cov = rec["coverage_over_time"]
    if not isinstance(cov, list):
        raise RecordError("key 'coverage_over_time': expected an array")
    ts, vs = [], []
    for i, p in enumerate(cov):
        ok = (
            isinstance(p, list)
            and len(p) == 2
            and isinstance(p[0], (int, float))
            and (p[1] is None or isinstance(p[1], (int, float)))
        )
        if not ok:
            raise RecordError(f"key 'coverage_over_time': element {i} is not [t_h, coverage]")
        if ts and float(p[0]) < ts[-1]:
            raise RecordError(f"key 'coverage_over_time': times go backwards at element {i}")
        ts.append(float(p[0]))
        vs.append(NAN if p[1] is None else float(p[1]))
    row["cov_t"] = np.array(ts, dtype=float)
    row["cov_v"] = np.array(vs, dtype=float)
    return row


def read_jsonl(path: str, rows: list[dict], errors: list[str]) -> None:
    """Appends the records of one file; each malformed line adds "path:line[:col]: message" to
    `errors` (at most MAX_ERRORS, then one "... more" line)."""
    bad = 0
    try:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
    except OSError as e:
        errors.append(f"{path}: cannot open ({e.strerror})")
        return
    if lines and lines[-1] == "":
        lines.pop()
    for number, line in enumerate(lines, start=1):
        line = line.rstrip("\r")
        if not line.strip(" \t"):
            continue
        where = f"{path}:{number}"
        try:
            rec = json.loads(line)
            row = parse_record(rec)
        except json.JSONDecodeError as e:
            bad += 1
            if bad <= MAX_ERRORS:
                errors.append(f"{where}:{e.colno}: {e.msg}")
            continue
        except RecordError as e:
            bad += 1
            if bad <= MAX_ERRORS:
                errors.append(f"{where}: {e}")
            continue
        row["source"] = where
        row["file"] = path
        rows.append(row)
    if bad > MAX_ERRORS:
        errors.append(f"{path}: ... {bad - MAX_ERRORS} more malformed lines")


COLUMNS = [
    "source", "file", "run_index", "run_id", "sweep", "world", "family", "mission_file", "axes",
    "overrides", "seed", "start_north_m", "start_east_m", "start_compass_heading_deg",
    "start_distance_to_contour_m", "duration_s", "error", "ok", "behavior", "contour_coverage",
    *METRIC_DEFAULTS, "grounded", "features_lost", "first_detection_s", "detected",
    "time_to_coverage", "cov_t", "cov_v",
]  # fmt: skip


def load_runs(directory: str) -> Loaded:
    """Every list_run_files() file. A (sweep, run_index) seen before is dropped with a warning.
    Errors (an unreadable folder, malformed lines) are in `errors`; the good records are read."""
    out = Loaded()
    try:
        out.files = list_run_files(directory)
    except OSError as e:
        out.errors.append(str(e))
        out.runs = pd.DataFrame(columns=COLUMNS)
        return out
    rows: list[dict] = []
    for path in out.files:
        read_jsonl(path, rows, out.errors)
    seen = set()
    kept = []
    for r in rows:
        key = (r["sweep"], r["run_index"])
        if key in seen:
            out.warnings.append(
                f"{r['source']}: duplicate run_index {r['run_index']} of sweep '{r['sweep']}' dropped"
            )
            continue
        seen.add(key)
        kept.append(r)
    out.runs = pd.DataFrame(kept, columns=COLUMNS)
    return out
