#!/usr/bin/env python3
"""The fault-injection section of docs/RESULTS.md (issue 13 item 6) from a faults sweep's records.

  scripts/results/faults_table.py [RECORDS.jsonl] [--figure PNG]

RECORDS.jsonl: the records of config/sweeps/faults.yaml (default out/sweeps/faults.jsonl). Prints
a Markdown table (one row per value of the sweep's `fault` axis: coverage at 5 h and 10 h, the loss
against `none` paired by seed, precision, groundings) and draws the coverage loss per fault level.
"""
import argparse
import json
import sys
from collections import OrderedDict


def coverage_at(record, hours):
    for t, c in record.get("coverage_over_time") or []:
        if abs(t - hours) < 1e-9:
            return c
    return None


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("records", nargs="?", default="out/sweeps/faults.jsonl")
    ap.add_argument("--figure", help="write the coverage-loss figure to this PNG")
    args = ap.parse_args()
    levels = OrderedDict()
    with open(args.records, encoding="utf-8") as f:
        for n, line in enumerate(f, 1):
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                print(f"{args.records}:{n}: not a record: {e}", file=sys.stderr)
                return 1
            levels.setdefault(r["axes"]["fault"], {})[r["seed"]] = r
    if "none" not in levels:
        print(f"{args.records}: no runs of the fault level 'none' to compare with", file=sys.stderr)
        return 1
    base = levels["none"]
    rows = []
    print("| fault | runs | errors | coverage 5 h (mean) | coverage 10 h (mean) | loss at 10 h vs none "
          "(mean, worst seed) | precision (min) | grounded |")
    print("|---|---|---|---|---|---|---|---|")
    for name, runs in levels.items():
        ok = {s: r for s, r in runs.items() if not r.get("error")}
        c5 = [coverage_at(r, 5.0) for r in ok.values() if coverage_at(r, 5.0) is not None]
        c10 = [r["contour_coverage"] for r in ok.values()]
        losses = [base[s]["contour_coverage"] - r["contour_coverage"] for s, r in ok.items()
                  if s in base and not base[s].get("error")]
        prec = [r["feature_precision"] for r in ok.values()]
        grounded = sum(1 for r in ok.values() if r.get("grounded"))
        mean = lambda v: sum(v) / len(v) if v else float("nan")  # noqa: E731
        rows.append((name, mean(losses), max(losses) if losses else float("nan")))
        print(f"| `{name}` | {len(runs)} | {len(runs) - len(ok)} | {mean(c5):.3f} | {mean(c10):.3f} "
              f"| {mean(losses):+.3f}, {max(losses) if losses else float('nan'):+.3f} "
              f"| {min(prec) if prec else float('nan'):.3f} | {grounded} |")
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        names = [r[0] for r in rows]
        fig, ax = plt.subplots(figsize=(9, 4.5))
        ax.bar(range(len(rows)), [r[1] for r in rows], color="#4477aa", label="mean over seeds")
        ax.plot(range(len(rows)), [r[2] for r in rows], "v", color="#cc3311", label="worst seed")
        ax.axhline(0.05, color="grey", linestyle="--", linewidth=1, label="0.05 (the floor)")
        ax.set_xticks(range(len(rows)))
        ax.set_xticklabels(names, rotation=45, ha="right", fontsize=8)
        ax.set_ylabel("coverage lost at 10 h vs no fault")
        ax.set_title("trench_finder on Merimbula under injected faults (seeds 1-5, 10 h)")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(args.figure, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())
