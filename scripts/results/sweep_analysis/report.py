"""docs/RESULTS.md: the sections' numbers computed here, laid out by templates/RESULTS.md.j2.

Sweeps, by the records' "sweep" name:
  main        behaviors (trench_finder, reactive, sclc) x worlds x random starts
  lawnmower   the lawnmower survey baseline, same starts
  navigation  trench_finder (and whichever behaviors it has) x navigation-error levels
  parameters  (any name starting with "param") one table and plot per axis
  others      a generic table per axis
The behavior comparison uses the main and lawnmower runs whose other axes are at their NOMINAL
value (the first value of the axis in run order; a run without the axis counts as nominal).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

import jinja2
import numpy as np
import pandas as pd

from . import claims as claims_mod
from . import stats, text
from .figures import FigureWriter, Series
from .text import code, fmt, quart, rate, time_text

BEHAVIOR_ORDER = ["trench_finder", "reactive", "sclc", "lawnmower"]
WORLD_ORDER = ["basin", "merimbula"]
BEHAVIOR_TITLES = {
    "trench_finder": "trench_finder",
    "reactive": "reactive (Fig. 5)",
    "sclc": "SCLC (Fig. 8)",
    "lawnmower": "lawnmower survey",
}
BEHAVIOR_COLOURS = {"trench_finder": 0, "reactive": 1, "sclc": 2, "lawnmower": 3}
WORLD_TITLES = {"basin": "bundled basin (synthetic Charles River basin)", "merimbula": "Merimbula"}
TEMPLATES = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "templates")


def behavior_title(b: str) -> str:
    return BEHAVIOR_TITLES.get(b, b)


def behavior_colour(b: str, fallback: int) -> int:
    return BEHAVIOR_COLOURS.get(b, 4 + fallback)


def world_title(w: str) -> str:
    return WORLD_TITLES.get(w, w)


def family_label(family: str, runs: pd.DataFrame) -> str:
    worlds = set(runs["world"])
    if len(worlds) == 1 and family in worlds:
        return family
    return f"{family} ({len(worlds)} generated worlds)"


def family_title(family: str, runs: pd.DataFrame) -> str:
    label = family_label(family, runs)
    return world_title(family) if label == family else label


def is_parameter_sweep(name: str) -> bool:
    return name.startswith("param")


def value_name(v: str) -> str:
    return v if v else "(none)"


@dataclass
class Inputs:
    runs_dir: str = "out/sweeps"
    report_path: str = "docs/RESULTS.md"
    figures_dir: str = "docs/results"  # "" -> no figures
    command: str = ""
    files: list = field(default_factory=list)
    warnings: list = field(default_factory=list)


class Builder:
    def __init__(self, inputs: Inputs, runs: pd.DataFrame, config: claims_mod.Config):
        self.inp = inputs
        self.runs = runs
        self.cfg = config
        self.success = config.success
        self.defs = config.definitions
        self.figures = FigureWriter(inputs.figures_dir, inputs.report_path)
        self.by_sweep = stats.group_by(runs, "sweep")

    # -- helpers ----------------------------------------------------------------------------

    def sweep_runs(self, name: str) -> pd.DataFrame:
        for k, g in self.by_sweep:
            if k == name:
                return g
        return self.runs.iloc[0:0]

    def has_sweep(self, name: str) -> bool:
        return not self.sweep_runs(name).empty

    def batch_command(self, sweep: str) -> str:
        return self.cfg.data["commands"]["batch"].format(sweep=sweep, runs_dir=self.inp.runs_dir)

    def reproduce_command(self, r) -> str:
        runner = self.cfg.data["commands"]["mission_runner"]
        q = text.shell_quote
        c = f"{runner} --mission {q(r.mission_file or 'MISSION')} --seed {r.seed}"

        def add(k: str, v: str) -> None:
            nonlocal c
            c += " --set " + q(f"{k}={v}")

        def num(v: float) -> str:
            return "%.10g" % v

        if math.isfinite(r.duration_s):
            add("duration_s", num(r.duration_s))
        if r.family != r.world:
            add("world.seed", r.world[len(r.family) + 2 :])
        for k in ("north_m", "east_m", "compass_heading_deg"):
            v = getattr(r, "start_" + k)
            if math.isfinite(v):
                add("start." + k, num(v))
        for k, v in r.overrides.items():
            add(k, v)
        return c

    def source(self, sweeps: list[str], runs: pd.DataFrame) -> dict:
        first = next(stats.rows(runs), None)
        return {
            "commands": [self.batch_command(s) for s in sweeps],
            "generator": self.inp.command,
            "n": len(runs),
            "reproduce": None if first is None else (first.run_id, self.reproduce_command(first)),
        }

    def coverage_series(self, label, runs, grid, colour, after_detection=False) -> Series:
        c = stats.coverage_curve(runs, grid, after_detection)
        return Series(label, c.t_h, c.median, c.q1, c.q3, colour)

    def q(self, runs, column, decimals, scale=1.0) -> str:
        return quart(stats.metric(runs, column), decimals, scale)

    # -- sections ---------------------------------------------------------------------------

    def inputs(self) -> dict:
        counts = {f: 0 for f in self.inp.files}
        for f in self.runs["file"]:
            counts[f] = counts.get(f, 0) + 1
        sweeps = []
        for name, g in self.by_sweep:
            worlds = ", ".join(family_label(k, w) for k, w in stats.group_by(g, "family"))
            axes = "; ".join(
                f"{a} ({len(stats.group_by_axis(g, a))})" for a in stats.axis_names(g)
            )
            sweeps.append(
                [name, str(len(g)), str(int((~g["ok"].astype(bool)).sum())), worlds, axes,
                 code(self.batch_command(name))]  # fmt: skip
            )
        expected = self.cfg.data["expected_sweeps"]
        return {
            "files": [(f, counts[f]) for f in self.inp.files],
            "sweeps": sweeps,
            "expected": ", ".join(expected),
            "missing": ", ".join(s for s in expected if not self.has_sweep(s)),
            "missing_command": self.batch_command("<name>"),
            "warnings": self.inp.warnings,
        }

    def comparison_pool(self) -> pd.DataFrame:
        return pd.concat([self.sweep_runs("main"), self.sweep_runs("lawnmower")])

    @staticmethod
    def nominal_values(runs: pd.DataFrame) -> dict:
        nominal: dict = {}
        for axes in runs["axes"]:
            for k, v in axes.items():
                nominal.setdefault(k, v)
        return nominal

    def comparison_runs(self) -> pd.DataFrame:
        pool = self.comparison_pool()
        nominal = self.nominal_values(pool)

        def at_nominal(axes: dict) -> bool:
            return all(k == "behavior" or nominal.get(k, v) == v for k, v in axes.items())

        return pool[[at_nominal(a) for a in pool["axes"]]] if len(pool) else pool

    def nominal_text(self) -> str:
        nominal = self.nominal_values(self.comparison_pool())
        s = ", ".join(f"{k} = {v}" for k, v in sorted(nominal.items()) if k != "behavior")
        return s or "no other axes"

    def group(self, key: str, runs: pd.DataFrame) -> claims_mod.Group:
        return claims_mod.Group(key, runs, self.success)

    def claim_rows(self) -> list:
        rows: list = []
        scopes: list[str] = []
        for c in self.cfg.claims:
            if c["scope"] not in scopes:
                scopes.append(c["scope"])
        for scope in scopes:
            cl = [c for c in self.cfg.claims if c["scope"] == scope]
            units = self.world_units() if scope == "world" else self.navigation_units()
            for world, names in units:
                rows += [claims_mod.evaluate(c, names, world, self.cfg.few_runs) for c in cl]
            if not units:
                rows.append(claims_mod.Row(**self.cfg.data["absent"][scope]))
        rows += [claims_mod.Row(**r) for r in self.cfg.data["references"]]
        return rows

    def world_units(self) -> list:
        units = []
        cmp = self.comparison_runs()
        for world, w in stats.ordered(stats.group_by(cmp, "world"), WORLD_ORDER):
            names = {b: None for b in BEHAVIOR_ORDER}
            for b, g in stats.group_by(w, "behavior"):
                names[b] = self.group(b, g)
            units.append((world, names))
        return units

    def navigation_runs(self) -> pd.DataFrame:
        nav = self.sweep_runs("navigation")
        if not nav.empty:
            return nav
        main = self.sweep_runs("main")
        with_axis = main[[bool(a.get("navigation", "")) for a in main["axes"]]]
        return main if len(stats.group_by_axis(with_axis, "navigation")) > 1 else main.iloc[0:0]

    def navigation_units(self) -> list:
        nav = self.navigation_runs()
        nav = nav[[r.behavior == "trench_finder" and bool(r.axes.get("navigation", ""))
                   for r in stats.rows(nav)]]  # fmt: skip
        units = []
        for world, w in stats.ordered(stats.group_by(nav, "world"), WORLD_ORDER):
            levels = stats.group_by_axis(w, "navigation")
            ref = self.group(*levels[0])
            for key, g in levels[1:]:
                units.append((world, {"level": self.group(key, g), "reference": ref}))
        return units

    def behavior_comparison(self) -> dict:
        sweeps = [s for s in ("main", "lawnmower") if self.has_sweep(s)]
        out = {
            "main": self.has_sweep("main"),
            "lawnmower": self.has_sweep("lawnmower"),
            "any": bool(sweeps),
            "worlds": [],
        }
        if not sweeps:
            return out
        out["nominal"] = self.nominal_text()
        cmp = self.comparison_runs()
        for world, w in stats.ordered(stats.group_by(cmp, "world"), WORLD_ORDER):
            out["worlds"].append(self.world_section(world, w, sweeps))
        return out

    def world_section(self, world: str, w: pd.DataFrame, sweeps: list[str]) -> dict:
        d = self.defs
        behaviors = stats.ordered(stats.group_by(w, "behavior"), BEHAVIOR_ORDER)
        s: dict = {"title": world_title(world), "source": self.source(sweeps, w)}
        outcome, coverage, times, efficiency = [], [], [], []
        for b, g in behaviors:
            ok = g["ok"].astype(bool)
            grounded = int((ok & g["grounded"].astype(bool)).sum())
            censored = sum(stats.tracking_censored(r, self.success) for r in stats.rows(g))
            lost = self.q(g, "features_lost", 0) if b in ("reactive", "sclc") else "-"
            outcome.append([behavior_title(b), str(len(g)), str(int((~ok).sum())),
                            rate(stats.tracking_rate(g, self.success)), str(censored),
                            rate(stats.search_rate(g)), str(grounded), lost])  # fmt: skip
            n = stats.ok_count(g)
            coverage.append(
                [behavior_title(b)]
                + [quart(stats.coverage_quartiles_at(g, t), 2, 1.0, n) for t in d["coverage_times_h"]]
                + [self.q(g, "contour_coverage", 2)]
            )
            times.append(
                [behavior_title(b)] + [time_text(stats.time_to(g, l)) for l in d["coverage_levels"]]
            )
            efficiency.append([behavior_title(b), self.q(g, "path_length_m", 1, 1e-3),
                               self.q(g, "revisit_ratio", 2), self.q(g, "time_on_target", 2),
                               self.q(g, "feature_precision", 2)])  # fmt: skip
        s.update(outcome=outcome, coverage=coverage, times=times, efficiency=efficiency)
        # The adaptive behaviors' mission length: a longer lawnmower survey (48 h) would squash
        # their curves; its later coverage is in the tables.
        adaptive = w[w["behavior"] != "lawnmower"]
        grid = stats.time_grid(stats.max_duration_h(w if adaptive.empty else adaptive), 0.1)
        series = [
            self.coverage_series(f"{behavior_title(b)} ({len(g)})", g, grid, behavior_colour(b, k))
            for k, (b, g) in enumerate(behaviors)
        ]
        wt = world_title(world)
        s["coverage_figure"] = self.figures.line_chart(
            f"coverage_{text.slug(world)}", series,
            f"Contour coverage vs mission time, {wt}: median (line) and interquartile range "
            "(band) over the runs of each behavior.",
            title=f"Coverage vs time: {wt}", x_label="mission time [h]",
            y_label="contour coverage", y_range=(0.0, 1.0), x_min=0.0,
            notes=["line: median over runs", "band: interquartile range"],
        )  # fmt: skip
        s["search"], s["search_figure"] = self.search_table(world, behaviors)
        s["tracking"], s["tracking_figure"] = self.tracking_table(world, behaviors, grid)
        return s

    def bin_names(self) -> list[str]:
        e = self.defs["start_distance_edges_m"]
        names = []
        for a, b in zip(e[:-1], e[1:]):
            names.append(f">= {fmt(a, 0)} m" if math.isinf(b) else f"{fmt(a, 0)}-{fmt(b, 0)} m")
        return names

    def search_table(self, world: str, behaviors: list):
        edges = [float(x) for x in self.defs["start_distance_edges_m"]]
        rows, series = [], []
        for k, (b, g) in enumerate(behaviors):
            row = [behavior_title(b)]
            ok = g[g["ok"].astype(bool)]
            d = ok["start_distance_to_contour_m"].astype(float)
            x, y, lo, hi = [], [], [], []
            for i in range(len(edges)):
                unknown = i + 1 == len(edges)
                if unknown:
                    in_bin = ok[~np.isfinite(d)]
                    if in_bin.empty:
                        row.append("-")
                        continue
                else:
                    in_bin = ok[(d >= edges[i]) & (d < edges[i + 1])]
                if in_bin.empty:
                    row.append("no runs")
                    continue
                det = stats.search_rate(in_bin)
                t = stats.metric(in_bin, "first_detection_s")
                row.append(f"{quart(t, 2, 1.0 / 3600.0)}; detected {det.successes}/{det.total}")
                if unknown:
                    continue
                # Plot: never detected counts as the run's duration (censored).
                dist = stats.metric(in_bin, "start_distance_to_contour_m")
                first = in_bin["first_detection_s"].astype(float).to_numpy()
                cens = stats.quartiles(
                    np.where(np.isfinite(first), first, in_bin["duration_s"].astype(float))
                )
                x.append(dist.median)
                y.append(cens.median / 3600.0)
                lo.append(cens.q1 / 3600.0)
                hi.append(cens.q3 / 3600.0)
            rows.append(row)
            if x:
                series.append(Series(behavior_title(b), x, y, lo, hi, behavior_colour(b, k),
                                     markers=True))  # fmt: skip
        wt = world_title(world)
        fig = self.figures.line_chart(
            f"search_{text.slug(world)}", series,
            f"Time to the first detection vs the start's distance to the true contour, {wt}, "
            "per distance bin (bins as in the table; a run that never detected the contour "
            "counts as its mission duration here).",
            title=f"Search: time to first detection, {wt}",
            x_label="start distance to the contour [m] (median of the bin)",
            y_label="time to first detection [h]", y_range=(0.0, None), x_min=0.0,
            notes=["points: distance bins", "line: median, band: IQR",
                   "never detected = mission duration"],
        )  # fmt: skip
        return rows, fig

    def tracking_table(self, world: str, behaviors: list, grid: list):
        d = self.defs
        rows, series = [], []
        for k, (b, g) in enumerate(behaviors):
            det = g[g["ok"].astype(bool) & g["detected"].astype(bool)]
            rows.append(
                [behavior_title(b), str(len(det))]
                + [quart(stats.coverage_after_detection(det, t), 2, 1.0, len(det))
                   for t in d["after_detection_h"]]
                + [time_text(stats.time_to_after_detection(det, l)) for l in d["coverage_levels"]]
            )  # fmt: skip
            if det.empty:
                continue
            # Drawn while at least half of the detected runs are still going.
            c = stats.coverage_curve(det, grid, after_detection=True)
            min_n = max(1, (len(det) + 1) // 2)
            few = c.n < min_n
            for a in (c.median, c.q1, c.q3):
                a[few] = np.nan
            series.append(Series(behavior_title(b), c.t_h, c.median, c.q1, c.q3,
                                 behavior_colour(b, k)))  # fmt: skip
        wt = world_title(world)
        fig = self.figures.line_chart(
            f"tracking_{text.slug(world)}", series,
            f"Contour coverage vs time since each run's first detection, {wt} (runs with a "
            "detection; median and IQR; drawn while at least half of them are still running).",
            title=f"Tracking: coverage after the first detection, {wt}",
            x_label="time since the first detection [h]", y_label="contour coverage",
            y_range=(0.0, 1.0), x_min=0.0,
            notes=["line: median over runs", "band: interquartile range"],
        )  # fmt: skip
        return rows, fig

    def navigation(self) -> dict:
        nav = self.navigation_runs()
        out: dict = {"present": not nav.empty, "worlds": []}
        if nav.empty:
            return out
        sweep = nav["sweep"].iloc[0]
        for world, w in stats.ordered(stats.group_by(nav, "world"), WORLD_ORDER):
            wt = world_title(world)
            sec: dict = {"title": wt, "source": self.source([sweep], w), "behaviors": []}
            all_levels = [k for k, _ in stats.group_by_axis(w, "navigation")]
            level_series = []
            for bk, (b, g) in enumerate(stats.ordered(stats.group_by(w, "behavior"),
                                                      BEHAVIOR_ORDER)):  # fmt: skip
                rows = []
                by_level = Series(behavior_title(b), [], [], [], [], behavior_colour(b, bk),
                                  markers=True)  # fmt: skip
                curves = []
                grid = stats.time_grid(stats.max_duration_h(g), 0.1)
                for li, (key, l) in enumerate(stats.group_by_axis(g, "navigation")):
                    ok = l["ok"].astype(bool)
                    end = stats.metric(l, "contour_coverage")
                    rows.append([value_name(key), str(len(l)),
                                 rate(stats.tracking_rate(l, self.success)),
                                 rate(stats.search_rate(l)),
                                 quart(stats.coverage_quartiles_at(l, 5.0), 2, 1.0,
                                       stats.ok_count(l)),
                                 quart(end, 2), time_text(stats.time_to(l, 0.8)),
                                 self.q(l, "nav_error_final_m", 0),
                                 self.q(l, "nav_error_max_m", 0),
                                 str(int((ok & l["grounded"].astype(bool)).sum()))])  # fmt: skip
                    by_level.x.append(float(all_levels.index(key)))
                    by_level.y.append(end.median)
                    by_level.y_low.append(end.q1)
                    by_level.y_high.append(end.q3)
                    if b == "trench_finder":
                        c = self.coverage_series(key, l, grid, li)
                        c.dashed = li % 2 == 1
                        curves.append(c)
                level_series.append(by_level)
                fig = None
                if curves:
                    fig = self.figures.line_chart(
                        f"navigation_curves_{text.slug(world)}", curves,
                        "trench_finder contour coverage vs mission time for each "
                        f"navigation-error level, {wt} (median and IQR).",
                        title=f"trench_finder coverage vs time per navigation level, {wt}",
                        x_label="mission time [h]", y_label="contour coverage",
                        y_range=(0.0, 1.0), x_min=0.0,
                        notes=["line: median over runs", "band: interquartile range"],
                    )  # fmt: skip
                sec["behaviors"].append({"title": behavior_title(b), "rows": rows, "figure": fig})
            ticks = [(float(i), value_name(k)) for i, k in enumerate(all_levels)]
            sec["levels_figure"] = self.figures.line_chart(
                f"navigation_levels_{text.slug(world)}", level_series,
                "Contour coverage at the end of the mission vs the navigation-error level, "
                f"{wt} (median and IQR per behavior).",
                title=f"Final coverage vs navigation-error level, {wt}",
                x_label="navigation-error level (sweep order)",
                y_label="contour coverage at the end", y_range=(0.0, 1.0),
                x_ticks=ticks, x_min=-0.5, x_max=len(ticks) - 0.5 if ticks else 0.5,
                notes=["points: median, band: IQR"],
            )  # fmt: skip
            out["worlds"].append(sec)
        return out

    def axis_tables(self, runs: pd.DataFrame, sweep: str) -> list:
        grid = stats.time_grid(stats.max_duration_h(runs), 0.1)
        out = []
        for family, w in stats.ordered(stats.group_by(runs, "family"), WORLD_ORDER):
            title = family_title(family, w)
            sec: dict = {"title": f"{sweep}: {title}", "source": self.source([sweep], w),
                         "axes": []}  # fmt: skip
            for axis in stats.axis_names(w):
                values = stats.group_by_axis(w, axis)
                if len(values) < 2 and axis == "behavior":
                    continue
                rows, series = [], []
                for k, (v, g) in enumerate(values):
                    rows.append([value_name(v), str(len(g)),
                                 rate(stats.tracking_rate(g, self.success)),
                                 rate(stats.search_rate(g)),
                                 quart(stats.coverage_quartiles_at(g, 5.0), 2, 1.0,
                                       stats.ok_count(g)),
                                 self.q(g, "contour_coverage", 2),
                                 time_text(stats.time_to(g, 0.8)),
                                 self.q(g, "path_length_m", 1, 1e-3),
                                 self.q(g, "revisit_ratio", 2)])  # fmt: skip
                    series.append(self.coverage_series(value_name(v), g, grid, k))
                fig = self.figures.line_chart(
                    f"sweep_{text.slug(sweep)}_{text.slug(family)}_{text.slug(axis)}", series,
                    f"Contour coverage vs mission time per value of {code(axis)} (sweep "
                    f"{code(sweep)}, {title}; median and IQR; the other axes pooled).",
                    title=f"{sweep}: {axis}, {title}", x_label="mission time [h]",
                    y_label="contour coverage", y_range=(0.0, 1.0), x_min=0.0,
                    notes=["line: median over runs", "band: interquartile range"],
                )  # fmt: skip
                sec["axes"].append({"name": axis, "n_values": len(values), "rows": rows,
                                    "figure": fig})  # fmt: skip
            out.append(sec)
        return out

    def sweep_sections(self):
        # The parameter sweeps first, as the report shows them (the figures are numbered as drawn).
        expected = self.cfg.data["expected_sweeps"]
        params = [self.axis_tables(g, n) for n, g in self.by_sweep if is_parameter_sweep(n)]
        others = [
            {"name": n, "sections": self.axis_tables(g, n)}
            for n, g in self.by_sweep
            if not is_parameter_sweep(n) and n not in expected
        ]
        return params, others

    def errors(self) -> list:
        bad = self.runs[~self.runs["ok"].astype(bool)]
        return [(r.run_id, r.source, r.error) for r in stats.rows(bad)]

    def context(self) -> dict:
        # Sections in document order: the figures are numbered as they are drawn.
        ctx = {
            "command": self.inp.command,
            "runs_dir": self.inp.runs_dir,
            "defs": self.defs,
            "tracking_coverage": self.success.tracking_coverage,
            "tracking_window_h": self.success.tracking_window_s / 3600.0,
            "inputs": self.inputs(),
            "rules": claims_mod.rules_text(self.cfg),
            "claim_rows": self.claim_rows(),
            "claims": self.cfg.claims,
            "quotes": self.cfg.data["quotes"],
            "mission3_quote": self.cfg.claim("mission3")["quote"],
            "bins": self.bin_names(),
            "time_names": [text.hours(t) for t in self.defs["coverage_times_h"]],
            "level_names": [f"{fmt(100.0 * l, 0)} %" for l in self.defs["coverage_levels"]],
            "after_names": ["+" + text.hours(t) for t in self.defs["after_detection_h"]],
            "to_level_names": [
                f"to {fmt(100.0 * l, 0)} % [h]" for l in self.defs["coverage_levels"]
            ],
        }
        ctx["comparison"] = self.behavior_comparison()
        ctx["navigation"] = self.navigation()
        ctx["parameters"], ctx["others"] = self.sweep_sections()
        ctx["errors"] = self.errors()
        return ctx


def render(ctx: dict) -> str:
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(TEMPLATES),
        undefined=jinja2.StrictUndefined,
        autoescape=False,
        trim_blocks=True,
        lstrip_blocks=True,
        keep_trailing_newline=True,
    )
    env.globals.update(fmt=fmt, hours=text.hours, code=code)
    return env.get_template("RESULTS.md.j2").render(ctx)


def build(inputs: Inputs, runs: pd.DataFrame, config: claims_mod.Config) -> tuple[str, list, list]:
    """(markdown, figure files written, figure errors)."""
    b = Builder(inputs, runs, config)
    md = render(b.context())
    return md, b.figures.written, b.figures.errors
