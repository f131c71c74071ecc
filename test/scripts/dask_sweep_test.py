#!/usr/bin/python3
"""ctest dask_sweep_local_cluster: scripts/dask_sweep.py on a 2-worker LocalCluster writes the
records a single trench_finder_batch writes (wall times aside), resumes, and merges Slurm-style
shards.

Usage: dask_sweep_test.py --batch PATH --script scripts/dask_sweep.py --sweep FILE --work DIR

Checks, each against `trench_finder_batch --sweep FILE --out DIR/batch --jobs 2`:
  1. a fresh Dask sweep (5 shards of 12 runs, uneven) on 2 local workers: same exit status, the
     JSONL and CSV equal byte for byte once wall_time_s and real_time_factor are blanked;
  2. --resume after a shard was removed, one was cut mid-line and the merged files deleted: the
     complete shards are not run again (files untouched), the result equal again;
  3. --merge-only on shards that the batch wrote itself (`--shard k/3`, the Slurm route): equal;
     with a shard of another build: exit 1, naming it; with one shard missing: exit 1, naming it;
  4. the comparison itself catches a missing, a reordered and a changed record;
  5. a sweep whose runs all fail (no start that deep): exit 2 from both, the same records;
  6. --resume after that sweep file changed: its complete shards are not kept; exit 1 naming it.
Prints 'N passed, N failed' and exits non-zero on any failure.
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

WALL_JSON = re.compile(rb'"(wall_time_s|real_time_factor)": [^,}]*')
NAME = "dask_small"


class Checks:
    """Counts the checks; a failed one prints what differed."""

    def __init__(self) -> None:
        self.passed = 0
        self.failed = 0

    def check(self, ok: bool, what: str, detail: str = "") -> bool:
        if ok:
            self.passed += 1
            print(f"ok: {what}")
        else:
            self.failed += 1
            print(f"FAILED: {what}" + (f"\n  {detail}" if detail else ""))
        return ok


def normalized_jsonl(data: bytes) -> list[bytes]:
    """The JSONL lines with the wall-time values blanked."""
    return [WALL_JSON.sub(rb'"\1": _', line) for line in data.splitlines()]


def normalized_csv(data: bytes) -> list[bytes]:
    """The CSV rows with the wall-time columns blanked (the batch quotes no number)."""
    rows = data.splitlines()
    if not rows:
        return rows
    header = rows[0].split(b",")
    blank = [header.index(c) for c in (b"wall_time_s", b"real_time_factor") if c in header]
    out = [rows[0]]
    for row in rows[1:]:
        fields = row.split(b",")
        if len(fields) == len(header):
            for i in blank:
                fields[i] = b"_"
        out.append(b",".join(fields))
    return out


def first_difference(a: list[bytes], b: list[bytes]) -> str:
    """'' when equal, else where they differ."""
    if a == b:
        return ""
    for i, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return f"line {i + 1}: {x[:160]!r} vs {y[:160]!r}"
    return f"{len(a)} lines vs {len(b)}"


def compare(expected_dir: Path, actual_dir: Path, name: str = NAME) -> str:
    """'' when the sweep's files in both folders hold the same records, else the difference."""
    problems = []
    for ext, norm in (("jsonl", normalized_jsonl), ("csv", normalized_csv)):
        e, a = expected_dir / f"{name}.{ext}", actual_dir / f"{name}.{ext}"
        if not a.is_file():
            problems.append(f"{a} missing")
            continue
        diff = first_difference(norm(e.read_bytes()), norm(a.read_bytes()))
        if diff:
            problems.append(f"{a} vs {e}: {diff}")
    return "; ".join(problems)


def run(cmd: list[str], timeout: float = 240.0) -> subprocess.CompletedProcess[str]:
    print("$ " + " ".join(cmd), flush=True)
    started = time.monotonic()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=False)
    print(f"  exit {proc.returncode} in {time.monotonic() - started:.1f} s")
    for line in (proc.stdout + proc.stderr).splitlines()[-6:]:
        print(f"  | {line}")
    return proc


def self_test(checks: Checks, expected: Path, work: Path) -> None:
    """The comparison fails on a missing, a reordered and a changed record."""
    lines = (expected / f"{NAME}.jsonl").read_bytes().splitlines(keepends=True)
    rows = (expected / f"{NAME}.csv").read_bytes().splitlines(keepends=True)
    cases = {
        "missing": (lines[:5] + lines[6:], rows[:6] + rows[7:]),
        "reordered": (lines[:3] + [lines[4], lines[3]] + lines[5:],
                      rows[:4] + [rows[5], rows[4]] + rows[6:]),
        "changed": ([lines[0].replace(b'"seed": 1', b'"seed": 2')] + lines[1:], rows),
        "changed CSV": (lines, rows[:2] + [rows[2].replace(b",reactive,", b",sclc,")] + rows[3:]),
    }
    for what, (jl, cl) in cases.items():
        d = work / f"selftest_{what.replace(' ', '_')}"
        d.mkdir(parents=True, exist_ok=True)
        (d / f"{NAME}.jsonl").write_bytes(b"".join(jl))
        (d / f"{NAME}.csv").write_bytes(b"".join(cl))
        checks.check(compare(expected, d) != "", f"the comparison catches a {what} record")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", required=True)
    parser.add_argument("--script", required=True)
    parser.add_argument("--sweep", required=True)
    parser.add_argument("--work", required=True, type=Path)
    args = parser.parse_args()
    started = time.monotonic()
    checks = Checks()
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    py = sys.executable
    dask = [py, args.script, "--sweep", args.sweep, "--batch", args.batch]

    expected = work / "batch"
    single = run([args.batch, "--sweep", args.sweep, "--out", str(expected), "--jobs", "2",
                  "--quiet"])
    if not checks.check(single.returncode == 0, "the single-machine batch ran"):
        return 1
    self_test(checks, expected, work)

    # 1. Fresh, on a 2-worker LocalCluster, 5 shards (12 runs: 3,3,2,2,2).
    out = work / "dask"
    proc = run(dask + ["--out", str(out), "--local-workers", "2", "--tasks", "5"])
    checks.check(proc.returncode == single.returncode, "dask_sweep exits as the batch did",
                 f"exit {proc.returncode}: {proc.stderr[-2000:]}")
    checks.check(compare(expected, out) == "", "LocalCluster records equal the batch's",
                 compare(expected, out))
    checks.check(f"sweep {NAME}: 12 runs, 0 failed" in proc.stdout, "the summary line",
                 proc.stdout)

    # 2. Resume: shard 2 removed, shard 4 cut inside its second line, merged files deleted.
    shards = out / "shards"
    stems = {k: shards / f"{NAME}.shard-{k}-of-5" for k in range(1, 6)}
    for ext in ("jsonl", "csv"):
        stems[2].with_name(stems[2].name + f".{ext}").unlink()
        (out / f"{NAME}.{ext}").unlink()
    j4 = stems[4].with_name(stems[4].name + ".jsonl")
    c4 = stems[4].with_name(stems[4].name + ".csv")
    j4_lines = j4.read_bytes().splitlines(keepends=True)
    j4.write_bytes(j4_lines[0] + j4_lines[1][:40])
    c4.write_bytes(b"".join(c4.read_bytes().splitlines(keepends=True)[:2]))
    untouched = {k: stems[k].with_name(stems[k].name + ".jsonl").stat().st_mtime_ns
                 for k in (1, 3, 5)}
    time.sleep(0.05)
    proc = run(dask + ["--out", str(out), "--local-workers", "2", "--resume"])
    checks.check(proc.returncode == 0, "--resume exits 0", proc.stderr[-2000:])
    checks.check(compare(expected, out) == "", "resumed records equal the batch's",
                 compare(expected, out))
    checks.check("(3 complete, kept)" in proc.stderr, "--resume keeps the 3 complete shards",
                 proc.stderr[-600:])
    changed = [k for k, t in untouched.items()
               if stems[k].with_name(stems[k].name + ".jsonl").stat().st_mtime_ns != t]
    checks.check(not changed, "the complete shards were not run again", f"rewritten: {changed}")
    checks.check("1 kept from the files" in proc.stderr, "shard 4 was resumed by the batch",
                 proc.stderr[-600:])
    proc = run(dask + ["--out", str(out), "--local-workers", "2", "--resume", "--tasks", "4"])
    checks.check(proc.returncode == 1 and "--tasks 5" in proc.stderr,
                 "--resume with another --tasks is refused", proc.stderr[-600:])

    # 3. The Slurm route: the batch's own shards, then --merge-only (no Dask).
    slurm = work / "slurm"
    for k in (1, 2, 3):
        run([args.batch, "--sweep", args.sweep, "--shard", f"{k}/3", "--out",
             str(slurm / "shards"), "--jobs", "1", "--quiet"])
    proc = run(dask + ["--out", str(slurm), "--merge-only"])
    checks.check(proc.returncode == 0, "--merge-only exits 0", proc.stderr[-600:])
    checks.check(compare(expected, slurm) == "", "merged Slurm-style shards equal the batch's",
                 compare(expected, slurm))
    fingerprint = slurm / "shards" / f"{NAME}.shard-3-of-3.fingerprint.json"
    original = fingerprint.read_text(encoding="utf-8")
    fingerprint.write_text(re.sub(r'"build_version": "[^"]*"', '"build_version": "0.0.1+gold"',
                                  original), encoding="utf-8")
    proc = run(dask + ["--out", str(slurm), "--merge-only"])
    checks.check(proc.returncode == 1 and "shard 3/3 was made by build 0.0.1+gold" in proc.stderr,
                 "--merge-only of shards of two builds exits 1 naming them", proc.stderr[-600:])
    fingerprint.write_text(original, encoding="utf-8")
    (slurm / "shards" / f"{NAME}.shard-2-of-3.jsonl").unlink()
    proc = run(dask + ["--out", str(slurm), "--merge-only"])
    checks.check(proc.returncode == 1 and "2/3" in proc.stderr,
                 "--merge-only with a missing shard exits 1 naming it", proc.stderr[-600:])

    # 5. Failed runs (no start 50 m deep in these worlds): exit 2 from both, the same records.
    failing = work / "failing.yaml"  # beside nothing: its mission paths resolve in the source tree
    failing.write_text(Path(args.sweep).read_text(encoding="utf-8")
                       .replace(f"name: {NAME}", "name: failing")
                       .replace("min_depth_m: 1.5", "min_depth_m: 50"), encoding="utf-8")
    single = run([args.batch, "--sweep", str(failing), "--out", str(work / "failing_batch"),
                  "--quiet"])
    proc = run([py, args.script, "--sweep", str(failing), "--batch", args.batch, "--out",
                str(work / "failing_dask"), "--local-workers", "2", "--tasks", "3"])
    checks.check(single.returncode == 2 and proc.returncode == 2,
                 "failed runs: exit 2 from the batch and from dask_sweep",
                 f"batch {single.returncode}, dask_sweep {proc.returncode}: {proc.stderr[-600:]}")
    diff = compare(work / "failing_batch", work / "failing_dask", "failing")
    checks.check(diff == "", "failed runs: the same records", diff)
    checks.check("12 runs, 12 failed" in proc.stdout, "failed runs: counted", proc.stdout)

    # 6. --resume after the sweep file changed: the complete shards are not kept as they are;
    #    their batches refuse naming the change (exit 1), and nothing is merged.
    failing.write_text(failing.read_text(encoding="utf-8") + "# edited\n", encoding="utf-8")
    merged = (work / "failing_dask" / "failing.jsonl").read_bytes()
    proc = run([py, args.script, "--sweep", str(failing), "--batch", args.batch, "--out",
                str(work / "failing_dask"), "--local-workers", "2", "--resume"])
    checks.check(proc.returncode == 1 and f"sweep file {failing.resolve()} changed: sha256"
                 in proc.stderr and "--resume: the sweep changed since the records" in proc.stderr,
                 "--resume after the sweep file changed: refused, naming the file",
                 f"exit {proc.returncode}: {proc.stderr[-900:]}")
    checks.check((work / "failing_dask" / "failing.jsonl").read_bytes() == merged,
                 "--resume after the sweep file changed: the merged records untouched")

    print(f"dask_sweep_test: {time.monotonic() - started:.1f} s")
    print(f"{checks.passed} passed, {checks.failed} failed")
    return 0 if checks.failed == 0 else 1


if __name__ == "__main__":
    os.environ.setdefault("PYTHONUNBUFFERED", "1")
    sys.exit(main())
