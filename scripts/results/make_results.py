#!/usr/bin/python3
"""docs/RESULTS.md and its figures (docs/results/*.png) from the batch sweeps' run records
(out/sweeps/*.jsonl of trench_finder_batch or scripts/dask_sweep.py), with the paper's claims,
their verdict rules and thresholds from config/results/claims.yaml.

Usage: make_results.py [--runs DIR] [--out FILE] [--figures DIR | --no-figures] [--claims FILE]

Exit: 0 written; 1 bad arguments, an unreadable folder, malformed records (the errors name
file:line) or a bad claims file; 2 a figure or the report could not be written.
"""

from __future__ import annotations

import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from sweep_analysis import claims, records, report  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROG = "make_results.py"


class Parser(argparse.ArgumentParser):
    def error(self, message: str):  # exit 1, as the batch's own runners do (argparse: 2)
        self.print_usage(sys.stderr)
        print(f"{PROG}: {message}", file=sys.stderr)
        sys.exit(1)


def parse_args(argv: list[str]) -> argparse.Namespace:
    p = Parser(
        prog=PROG,
        description="Turns the batch sweeps' run records into docs/RESULTS.md and its figures.",
        epilog="Exit: 0 written; 1 bad arguments, unreadable folder, malformed records or "
        "claims file; 2 a figure or the report could not be written.",
    )
    p.add_argument("--runs", default="out/sweeps", metavar="DIR",
                   help="folder of the sweeps' JSONL run records: <sweep>.jsonl, or its shards "
                   "<sweep>.shard-k-of-N.jsonl (default: %(default)s)")  # fmt: skip
    p.add_argument("--out", default="docs/RESULTS.md", metavar="FILE",
                   help="the report (default: %(default)s)")  # fmt: skip
    p.add_argument("--figures", default="docs/results", metavar="DIR",
                   help="PNG figures (default: %(default)s)")  # fmt: skip
    p.add_argument("--no-figures", dest="figures", action="store_const", const="",
                   help="text only")  # fmt: skip
    p.add_argument("--claims", default=os.path.join(ROOT, "config/results/claims.yaml"),
                   metavar="FILE", help="the claims, verdict rules and thresholds")  # fmt: skip
    return p.parse_args(argv)


def command_line(argv0: str, a: argparse.Namespace) -> str:
    """The command quoted in the report: the script's path as called, relative to the current
    folder when it is inside it."""
    prog = os.path.relpath(os.path.abspath(argv0))
    if prog.startswith(".."):
        prog = argv0
    c = f"{prog} --runs {a.runs} --out {a.out}"
    return c + (f" --figures {a.figures}" if a.figures else " --no-figures")


def main(argv: list[str]) -> int:
    a = parse_args(argv[1:])
    try:
        config = claims.load(a.claims)
    except (OSError, ValueError) as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 1
    loaded = records.load_runs(a.runs)
    for e in loaded.errors:
        print(e, file=sys.stderr)
    if loaded.errors:
        print(f"{PROG}: {len(loaded.errors)} error(s) reading {a.runs}", file=sys.stderr)
        return 1
    for w in loaded.warnings:
        print(f"{PROG}: warning: {w}", file=sys.stderr)
    inputs = report.Inputs(a.runs, a.out, a.figures, command_line(argv[0], a), loaded.files,
                           loaded.warnings)  # fmt: skip
    try:
        if a.figures:
            os.makedirs(a.figures, exist_ok=True)
        md, figures, errors = report.build(inputs, loaded.runs, config)
        parent = os.path.dirname(a.out)
        if parent:
            os.makedirs(parent, exist_ok=True)
        with open(a.out, "w", encoding="utf-8", newline="\n") as f:
            f.write(md)
    except OSError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 2
    for e in errors:
        print(f"{PROG}: {e}", file=sys.stderr)
    print(f"{a.out}: {len(loaded.runs)} runs from {len(loaded.files)} files, {len(figures)} "
          f"figures in {a.figures or '(none)'}")  # fmt: skip
    return 2 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
