"""Statistics of a set of runs (a DataFrame of records.load_runs()).

- quantile(p): linear interpolation between order statistics, Hyndman & Fan type 7 (the R /
  NumPy default): h = (n - 1) p, Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])
  on the sorted values. NaN values are dropped; +inf ("never") is kept and sorts last, and an
  interpolation that touches +inf with a non-zero weight is +inf.
- time to a coverage level: a run that never reached it counts as +inf.
- coverage at a time: the last coverage_over_time sample at or before it; a run that ended
  early by grounding keeps its final coverage; a run whose duration is shorter than the time
  has no value (NaN, dropped).
- tracking success: coverage >= `tracking_coverage` within `tracking_window_s` after the first
  detection; search success: any detection. Runs with an error never succeed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

NAN = float("nan")
INF = float("inf")
MAX_GRID_POINTS = 2001


@dataclass(frozen=True)
class Success:
    """The definition of tracking success (config/results/claims.yaml, "definitions")."""

    tracking_coverage: float = 0.8
    tracking_window_s: float = 8 * 3600.0


def quantile_sorted(x, p: float) -> float:
    n = len(x)
    if n == 0 or not 0.0 <= p <= 1.0:
        return NAN
    h = (float(n) - 1.0) * p
    lo = math.floor(h)
    frac = h - lo
    if lo + 1 >= n or frac == 0.0:
        return float(x[lo])
    a, b = float(x[lo]), float(x[lo + 1])
    if math.isinf(a) or math.isinf(b):
        return a if a == b else (b if math.isinf(b) else a)
    return a + frac * (b - a)


@dataclass(frozen=True)
class Quartiles:
    n: int = 0
    q1: float = NAN
    median: float = NAN
    q3: float = NAN


def quartiles(values) -> Quartiles:
    v = np.asarray(values, dtype=float)
    v = np.sort(v[~np.isnan(v)])
    if v.size == 0:
        return Quartiles()
    return Quartiles(
        int(v.size), quantile_sorted(v, 0.25), quantile_sorted(v, 0.5), quantile_sorted(v, 0.75)
    )


@dataclass(frozen=True)
class Rate:
    successes: int = 0
    total: int = 0

    @property
    def value(self) -> float:
        return self.successes / self.total if self.total > 0 else NAN

    @property
    def failures(self) -> int:
        return self.total - self.successes


@dataclass(frozen=True)
class TimeTo:
    """Times [s] to one coverage level over a set of runs (never = +inf)."""

    quartiles_s: Quartiles = Quartiles()
    reached: int = 0
    runs: int = 0

    @property
    def median_s(self) -> float:
        return self.quartiles_s.median


# ---------------------------------------------------------------------------------------------
# Per run.
# ---------------------------------------------------------------------------------------------


def sample_coverage_time(run, level: float) -> float:
    t, v = run.cov_t, run.cov_v
    if t.size == 0:
        return NAN
    hit = np.nonzero(v >= level)[0]
    return float(t[hit[0]]) * 3600.0 if hit.size else INF


def time_to_coverage_s(run, level: float) -> float:
    """The record's time to `level` [s] (+inf never), else from coverage_over_time (NaN when
    that is empty)."""
    if not run.ok:
        return INF
    for lv, t in run.time_to_coverage.items():
        if abs(lv - level) < 1e-9:
            return t
    return sample_coverage_time(run, level)


def limit_h(run) -> float:
    if math.isfinite(run.duration_s):
        return run.duration_s / 3600.0
    if run.grounded:
        return INF
    return float(run.cov_t[-1])


def coverage_at(run, times_h) -> np.ndarray:
    """Coverage of one run at each of `times_h` (NaN: not run that long / an error)."""
    times_h = np.asarray(times_h, dtype=float)
    if not run.ok or run.cov_t.size == 0:
        return np.full(times_h.shape, NAN)
    counts = np.searchsorted(run.cov_t, times_h + 1e-9, side="right")
    v = np.where(counts > 0, run.cov_v[np.maximum(counts - 1, 0)], 0.0)
    bad = ~np.isfinite(times_h) | (times_h > limit_h(run) + 1e-6)
    return np.where(bad, NAN, v)


def tracking_success(run, success: Success) -> bool:
    if not run.ok or not run.detected:
        return False
    t = time_to_coverage_s(run, success.tracking_coverage)
    return math.isfinite(t) and t - run.first_detection_s <= success.tracking_window_s + 1e-6


def tracking_censored(run, success: Success) -> bool:
    """Less than the window after the first detection, not succeeded, not grounded."""
    if not run.ok or not run.detected or tracking_success(run, success) or run.grounded:
        return False
    return (
        math.isfinite(run.duration_s)
        and run.duration_s - run.first_detection_s < success.tracking_window_s - 1e-6
    )


# ---------------------------------------------------------------------------------------------
# Over a set of runs (a DataFrame).
# ---------------------------------------------------------------------------------------------


def rows(runs: pd.DataFrame):
    return runs.itertuples(index=False)


def ok_runs(runs: pd.DataFrame) -> pd.DataFrame:
    return runs[runs["ok"].astype(bool)]


def ok_count(runs: pd.DataFrame) -> int:
    return int(runs["ok"].astype(bool).sum())


def tracking_rate(runs: pd.DataFrame, success: Success) -> Rate:
    return Rate(sum(tracking_success(r, success) for r in rows(runs)), len(runs))


def search_rate(runs: pd.DataFrame) -> Rate:
    ok = runs["ok"].astype(bool) & runs["detected"].astype(bool)
    return Rate(int(ok.sum()), len(runs))


def metric(runs: pd.DataFrame, column: str) -> Quartiles:
    """Quartiles of one column over the runs without error."""
    return quartiles(ok_runs(runs)[column].astype(float).to_numpy())


def time_to(runs: pd.DataFrame, level: float) -> TimeTo:
    t = [time_to_coverage_s(r, level) for r in rows(ok_runs(runs))]
    t = [v for v in t if not math.isnan(v)]
    return TimeTo(quartiles(t), sum(math.isfinite(v) for v in t), len(t))


def time_to_after_detection(runs: pd.DataFrame, level: float) -> TimeTo:
    t = []
    reached = 0
    for r in rows(ok_runs(runs)):
        if not r.detected:
            continue
        v = time_to_coverage_s(r, level)
        if math.isnan(v):
            continue
        if math.isfinite(v):
            reached += 1
            t.append(max(0.0, v - r.first_detection_s))
        else:
            t.append(INF)
    return TimeTo(quartiles(t), reached, len(t))


def coverage_matrix(runs: pd.DataFrame, times_h, after_detection: bool = False) -> np.ndarray:
    """runs x times: coverage at each time (after each run's first detection when asked)."""
    times_h = np.asarray(times_h, dtype=float)
    out = []
    for r in rows(ok_runs(runs)):
        if after_detection:
            if not r.detected:
                out.append(np.full(times_h.shape, NAN))
                continue
            out.append(coverage_at(r, r.first_detection_s / 3600.0 + times_h))
        else:
            out.append(coverage_at(r, times_h))
    return np.array(out).reshape(len(out), times_h.size)


def coverage_quartiles_at(runs: pd.DataFrame, t_h: float) -> Quartiles:
    return quartiles(coverage_matrix(runs, [t_h])[:, 0])


def coverage_after_detection(runs: pd.DataFrame, dt_h: float) -> Quartiles:
    return quartiles(coverage_matrix(runs, [dt_h], after_detection=True)[:, 0])


@dataclass
class Curve:
    t_h: np.ndarray
    q1: np.ndarray
    median: np.ndarray
    q3: np.ndarray
    n: np.ndarray


def coverage_curve(runs: pd.DataFrame, grid, after_detection: bool = False) -> Curve:
    m = coverage_matrix(runs, grid, after_detection)
    qs = [quartiles(m[:, j]) for j in range(m.shape[1])]
    return Curve(
        np.asarray(grid, dtype=float),
        np.array([q.q1 for q in qs]),
        np.array([q.median for q in qs]),
        np.array([q.q3 for q in qs]),
        np.array([q.n for q in qs], dtype=int),
    )


def time_grid(end_h: float, step_h: float) -> list[float]:
    """0, step, 2 step, ... up to end_h (inclusive within 1e-9; at most 2001 points)."""
    if not (math.isfinite(end_h) and math.isfinite(step_h)) or end_h < 0.0 or step_h <= 0.0:
        return []
    step_h = max(step_h, end_h / float(MAX_GRID_POINTS - 1))
    g = []
    for k in range(MAX_GRID_POINTS):
        t = float(k) * step_h
        if t > end_h + 1e-9:
            break
        g.append(t)
    return g


def max_duration_h(runs: pd.DataFrame) -> float:
    d = 0.0
    for r in rows(ok_runs(runs)):
        if math.isfinite(r.duration_s):
            d = max(d, r.duration_s / 3600.0)
        if r.cov_t.size:
            d = max(d, float(r.cov_t[-1]))
    return d


# ---------------------------------------------------------------------------------------------
# Grouping: groups in order of first appearance, runs in input order.
# ---------------------------------------------------------------------------------------------


def axis_value(run_axes: dict, name: str) -> str:
    return run_axes.get(name, "")


def group_by(runs: pd.DataFrame, key) -> list[tuple[str, pd.DataFrame]]:
    """`key`: a column name or a function of one row's tuple."""
    if runs.empty:
        return []
    if isinstance(key, str):
        keys = runs[key]
    else:
        keys = pd.Series([key(r) for r in rows(runs)], index=runs.index)
    return [(k, g) for k, g in runs.groupby(keys, sort=False)]


def group_by_axis(runs: pd.DataFrame, axis: str) -> list[tuple[str, pd.DataFrame]]:
    return group_by(runs, lambda r: axis_value(r.axes, axis))


def axis_names(runs: pd.DataFrame) -> list[str]:
    names: list[str] = []
    for axes in runs["axes"]:
        for k in axes:
            if k not in names:
                names.append(k)
    return names


def ordered(groups, preferred: list[str]):
    """Groups in the preferred order first, the rest in their order (stable)."""
    rank = {k: i for i, k in enumerate(preferred)}
    return sorted(groups, key=lambda g: rank.get(g[0], len(preferred)))
