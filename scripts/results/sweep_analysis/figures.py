"""The report's line charts (matplotlib, Agg, PNG): several series, each a median line with an
optional shaded band (the interquartile range), on one pair of axes, the legend and notes to the
right. Colours: matplotlib's "tab10" by a stable index per behavior (PALETTE). Non-finite points split a
line and its band. Written without a timestamp or version (byte-identical when redrawn)."""

from __future__ import annotations

import os
from dataclasses import dataclass, field

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

_TAB10 = plt.get_cmap("tab10").colors
# Index 0 blue, 1 red, 2 orange, 3 green, then purple, brown, pink, grey, olive, cyan: the
# behaviors' colours (trench_finder, reactive, SCLC, lawnmower) of the paper-style figures.
PALETTE = (_TAB10[0], _TAB10[3], _TAB10[1], _TAB10[2]) + tuple(_TAB10[4:])
WIDTH_IN, HEIGHT_IN, DPI = 12.5, 6.2, 100


@dataclass
class Series:
    label: str
    x: list
    y: list
    y_low: list = field(default_factory=list)  # band; empty: none
    y_high: list = field(default_factory=list)
    colour: int = 0
    dashed: bool = False
    markers: bool = False


def colour(index: int):
    return PALETTE[index % len(PALETTE)]


def draw_line_chart(path: str, series: list, title: str, x_label: str, y_label: str,
                    y_range=(None, None), x_min=None, x_max=None, x_ticks=None,
                    notes=()) -> None:  # fmt: skip
    """Draws `series` to `path`. Raises ValueError for mismatched series, OSError when the file
    cannot be written."""
    for s in series:
        if len(s.x) != len(s.y) or (len(s.y_low) and not len(s.y_low) == len(s.y_high) == len(s.y)):
            raise ValueError(f"series '{s.label}': x, y and band differ in length")
    fig, ax = plt.subplots(figsize=(WIDTH_IN, HEIGHT_IN), dpi=DPI)
    fig.subplots_adjust(left=0.08, right=0.72, top=0.9, bottom=0.12)
    for s in series:
        x = np.asarray(s.x, dtype=float)
        y = np.asarray(s.y, dtype=float)
        c = colour(s.colour)
        if len(s.y_low):
            lo = np.asarray(s.y_low, dtype=float)
            hi = np.asarray(s.y_high, dtype=float)
            ok = np.isfinite(x) & np.isfinite(lo) & np.isfinite(hi)
            ax.fill_between(x, lo, hi, where=ok, color=c, alpha=0.2, linewidth=0,
                            interpolate=False)  # fmt: skip
        y = np.where(np.isfinite(x) & np.isfinite(y), y, np.nan)
        ax.plot(x, y, color=c, linewidth=2, linestyle="--" if s.dashed else "-",
                marker="o" if s.markers else None, markersize=5, label=s.label)  # fmt: skip
    ax.set_title(title)
    ax.set_xlabel(x_label)
    ax.set_ylabel(y_label)
    lo, hi = y_range
    ax.set_ylim(bottom=lo, top=hi)
    if not any(s.markers for s in series):
        ax.margins(x=0.0)  # lines end at the plot's edges (the data's time range)
    ax.set_xlim(left=x_min, right=x_max)
    if x_ticks:
        ax.set_xticks([t for t, _ in x_ticks], [label for _, label in x_ticks])
    ax.grid(True, color="0.9")
    legend = ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    if notes:
        fig.text(0.735, 0.9 - 0.045 * (len(series) + 1), "\n".join(notes), va="top",
                 fontsize=9, color="0.3")  # fmt: skip
    del legend
    try:
        fig.savefig(path, dpi=DPI, metadata={"Software": None})
    finally:
        plt.close(fig)


class FigureWriter:
    """Draws the report's figures into `figures_dir` ("" -> none), numbers them in the order
    drawn and links them relative to the report's folder."""

    def __init__(self, figures_dir: str, report_path: str):
        self.dir = figures_dir
        self.report_dir = os.path.dirname(report_path) or "."
        self.count = 0
        self.written: list[str] = []
        self.errors: list[str] = []

    def line_chart(self, name: str, series: list, caption: str, **options):
        """None (no figures, no series), {"error", "path"} or {"number", "link", "caption"}."""
        if not self.dir or not series:
            return None
        path = os.path.join(self.dir, name + ".png")
        try:
            draw_line_chart(path, series, **options)
        except (OSError, ValueError) as e:
            self.errors.append(f"{path}: {e}")
            return {"error": str(e), "path": path}
        self.written.append(path)
        self.count += 1
        link = os.path.relpath(os.path.abspath(path), os.path.abspath(self.report_dir))
        return {"number": self.count, "link": link.replace(os.sep, "/"), "caption": caption}
