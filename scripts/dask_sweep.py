#!/usr/bin/python3
"""Runs a trench_finder sweep on a Dask cluster, shard by shard, and merges the shards' records.

The C++ batch runner stays the engine: the sweep is split into M shards (docs/SWEEPS.md, `--shard
k/M`: the runs with run_index % M == k - 1) and each shard is one Dask task that runs

    trench_finder_batch --sweep FILE --shard k/M --out DIR/shards --jobs 1 --quiet --resume

on a worker. When every shard is done, DIR/<name>.jsonl and DIR/<name>.csv are written with every
run in run_index order: the files a single `trench_finder_batch --sweep FILE --out DIR` writes,
byte for byte except the values of wall_time_s and real_time_factor.

Usage:
    scripts/dask_sweep.py --sweep FILE --out DIR [--local-workers N | --scheduler ADDRESS]
                          [--tasks M] [--resume] [--batch PATH] [--quiet]
    scripts/dask_sweep.py --sweep FILE --out DIR --merge-only    # shards made elsewhere (Slurm)

    --local-workers N   a LocalCluster on this machine: N worker processes, one thread each
                        (default, with N = the number of cores)
    --scheduler ADDR    an existing scheduler (tcp://host:8786); every worker must see the batch
                        binary, the sweep file, its mission files and DIR at the same paths as here
                        (a shared filesystem)
    --tasks M           shards (default: 8 per worker thread, at most one per run)
    --resume            keep what DIR/shards holds: complete shards are not run again, a partial
                        one is resumed by the batch's own --resume (same M: taken from the files)
    --merge-only        no Dask: merge the complete shards DIR/shards holds (e.g. a Slurm job
                        array's `trench_finder_batch --shard k/N --out DIR/shards`)

Exit status (as trench_finder_batch): 0 every run ran; 1 bad arguments, a configuration error, a
shard that failed to run (its stderr is printed, naming the shard) or files that cannot be merged;
2 some runs failed (their lines carry "error"); 130 stopped by Ctrl-C or SIGTERM (the shard files
hold every run done: --resume goes on).

Formats and the Slurm alternative: docs/SWEEPS.md, "Distributed sweeps".
"""

from __future__ import annotations

import argparse
import fcntl
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, NoReturn

ROOT = Path(__file__).resolve().parent.parent
TASKS_PER_THREAD = 8
PROG = "dask_sweep"


class SweepError(Exception):
    """A problem that ends the command with exit status 1 (the message says what and where)."""


# ---------------------------------------------------------------------------------------------
# Shard files (shared with the Slurm route: trench_finder_batch --shard k/N --out DIR/shards).
# ---------------------------------------------------------------------------------------------


def shard_stem(shards_dir: Path, name: str, k: int, m: int) -> Path:
    """The batch's output stem for shard k of m (docs/SWEEPS.md: no shard suffix when m == 1)."""
    return shards_dir / (name if m == 1 else f"{name}.shard-{k}-of-{m}")


def lock_file(shards_dir: Path, name: str, k: int, m: int) -> Path:
    """The lock a task holds (and its batch inherits) while shard k of m runs."""
    return shards_dir / f".{shard_stem(shards_dir, name, k, m).name}.lock"


def shard_runs(total: int, k: int, m: int) -> int:
    """How many runs shard k of m holds: run_index % m == k - 1."""
    return len(range(k - 1, total, m))


def count_lines(path: Path) -> tuple[int, bool]:
    """Complete lines in a file and whether it ends with a newline; (0, True) when absent."""
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        return 0, True
    return data.count(b"\n"), data.endswith(b"\n") or not data


def shard_complete(shards_dir: Path, name: str, k: int, m: int, total: int) -> bool:
    """True when both files of the shard hold all its runs (the CSV also its header)."""
    stem = shard_stem(shards_dir, name, k, m)
    want = shard_runs(total, k, m)
    jsonl = count_lines(stem.with_name(stem.name + ".jsonl"))
    csv = count_lines(stem.with_name(stem.name + ".csv"))
    return jsonl == (want, True) and csv == (want + 1, True)


def shard_inputs_unchanged(shards_dir: Path, name: str, k: int, m: int,
                           hashes: dict[str, str | None]) -> bool:
    """True when the shard's fingerprint (the batch's <stem>.fingerprint.json, docs/SWEEPS.md)
    is there and every input file it names (sweep, mission, behavior config, world files) still
    has its SHA-256. A complete shard of a changed sweep is then run again with the batch's
    --resume, which refuses naming the change, instead of being merged with the others.
    `hashes` caches the files' digests (None: unreadable)."""
    stem = shard_stem(shards_dir, name, k, m)
    try:
        text = stem.with_name(stem.name + ".fingerprint.json").read_text(encoding="utf-8")
        inputs = json.loads(text)["current"]["inputs"]
        for entry in inputs:
            path = entry["path"]
            if path not in hashes:
                try:
                    hashes[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
                except OSError:
                    hashes[path] = None
            if hashes[path] is None or hashes[path] != entry["sha256"]:
                return False
    except (OSError, ValueError, KeyError, TypeError):
        return False
    return True


def shard_counts_on_disk(shards_dir: Path, name: str) -> set[int]:
    """The shard counts N of the files `<name>.shard-k-of-N.jsonl` (and 1 for `<name>.jsonl`)."""
    found: set[int] = set()
    if not shards_dir.is_dir():
        return found
    pattern = re.compile(re.escape(name) + r"\.shard-(\d+)-of-(\d+)\.(jsonl|csv)")
    for p in shards_dir.iterdir():
        match = pattern.fullmatch(p.name)
        if match:
            found.add(int(match.group(2)))
        elif p.name in (f"{name}.jsonl", f"{name}.csv"):
            found.add(1)
    return found


def remove_shard_files(shards_dir: Path, name: str) -> None:
    """A fresh (not resumed) sweep: the shards of an earlier one are removed, as the batch
    overwrites its own files without --resume. The lock files stay: a batch of an earlier session
    still finishing its run holds one (and writes to the removed files only)."""
    if not shards_dir.is_dir():
        return
    pattern = re.compile(re.escape(name) + r"(\.shard-\d+-of-\d+)?\.(jsonl|csv)")
    for p in shards_dir.iterdir():
        if pattern.fullmatch(p.name):
            p.unlink()


# ---------------------------------------------------------------------------------------------
# The sweep: its name and run list, from the batch itself.
# ---------------------------------------------------------------------------------------------


def sweep_name(sweep: Path) -> str:
    """The sweep's `name:` (docs/SWEEPS.md; default the file stem). Read from the top-level key;
    the merge checks it against the records' "sweep"."""
    try:
        text = sweep.read_text(encoding="utf-8")
    except OSError as e:
        raise SweepError(f"cannot read the sweep file {sweep}: {e.strerror}") from e
    for line in text.splitlines():
        match = re.fullmatch(r"name:\s*(['\"]?)([A-Za-z0-9_.-]+)\1\s*(#.*)?", line)
        if match:
            return match.group(2)
    return sweep.stem


def list_runs(batch: str, sweep: Path, cwd: Path) -> list[str]:
    """The run ids in run order (`trench_finder_batch --list`)."""
    proc = subprocess.run([batch, "--sweep", str(sweep), "--list"], cwd=cwd,
                          capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        raise SweepError(f"{batch} --sweep {sweep} --list exited {proc.returncode}")
    return proc.stdout.splitlines()


def find_batch(given: str | None) -> str:
    """The batch binary as an absolute path (the workers run the same path)."""
    candidates: list[str] = []
    if given:
        candidates.append(given)
    else:
        candidates.append(str(ROOT / "build" / "default" / "trench_finder_batch"))
        which = shutil.which("trench_finder_batch")
        if which:
            candidates.append(which)
    for c in candidates:
        p = Path(c)
        if p.is_file() and os.access(p, os.X_OK):
            return str(p.resolve())
    raise SweepError("no trench_finder_batch at " + " or ".join(candidates) +
                     "; build it (README) or pass --batch PATH")


# ---------------------------------------------------------------------------------------------
# One shard on a worker.
# ---------------------------------------------------------------------------------------------


def run_shard(batch: str, sweep: str, shards_dir: str, name: str, k: int, m: int, cwd: str,
              stop_file: str) -> dict[str, Any]:
    """Runs shard k of m with the batch (on a Dask worker) and returns its exit status and output.

    The batch runs with --resume, so a task retried after a lost worker goes on where it stopped.
    A lock on .<shard>.lock, inherited by the batch, keeps two batches off one shard (one left
    running by a stopped session: this one waits for it). When `stop_file` appears (Ctrl-C on the
    client) the batch gets SIGTERM: it finishes the runs under way and exits 130. It also gets
    SIGTERM when the worker dies (setpriv --pdeathsig)."""
    started = time.monotonic()
    cmd = [batch, "--sweep", sweep, "--out", shards_dir, "--jobs", "1", "--quiet", "--resume"]
    if m > 1:
        cmd += ["--shard", f"{k}/{m}"]
    setpriv = shutil.which("setpriv")
    if setpriv:
        cmd = [setpriv, "--pdeathsig", "SIGTERM", "--"] + cmd
    if not Path(cwd).is_dir():
        return {"k": k, "rc": 1, "stdout": "", "elapsed_s": 0.0,
                "stderr": f"the working folder {cwd} does not exist on this worker"}
    if os.path.exists(stop_file):
        return {"k": k, "rc": 130, "stdout": "", "stderr": "stopped before it started",
                "elapsed_s": 0.0}
    lock_path = str(lock_file(Path(shards_dir), name, k, m))
    try:
        lock_fd = os.open(lock_path, os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as e:
        return {"k": k, "rc": 1, "stdout": "", "elapsed_s": 0.0,
                "stderr": f"cannot create {lock_path}: {e.strerror}"}
    try:
        while True:
            try:
                fcntl.flock(lock_fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if os.path.exists(stop_file):
                    return {"k": k, "rc": 130, "stdout": "", "stderr": "", "elapsed_s": 0.0}
                time.sleep(1.0)
        proc = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True, start_new_session=True, pass_fds=(lock_fd,))
        stopping = False
        while True:
            try:
                stdout, stderr = proc.communicate(timeout=1.0)
                break
            except subprocess.TimeoutExpired:
                if not stopping and os.path.exists(stop_file):
                    proc.send_signal(signal.SIGTERM)
                    stopping = True
    finally:
        os.close(lock_fd)
    return {"k": k, "rc": proc.returncode, "stdout": stdout, "stderr": stderr,
            "elapsed_s": time.monotonic() - started}


# ---------------------------------------------------------------------------------------------
# Merging.
# ---------------------------------------------------------------------------------------------


@dataclass
class Merged:
    """What the merge wrote."""
    jsonl: Path
    csv: Path
    runs: int = 0
    failed: int = 0
    grounded: int = 0
    errors: list[str] = field(default_factory=list)


def read_lines(path: Path) -> list[bytes]:
    """The lines of a shard file, each with its newline; a missing file or a cut last line is an
    error (the shard is not complete)."""
    try:
        data = path.read_bytes()
    except FileNotFoundError as e:
        raise SweepError(f"{path} is missing: the shard did not run") from e
    if data and not data.endswith(b"\n"):
        raise SweepError(f"{path} ends in a cut line: the shard is not complete (--resume)")
    return data.splitlines(keepends=True)


def check_fingerprints(shards_dir: Path, name: str, m: int) -> None:
    """The shards were made by one setup: every shard's fingerprint (<stem>.fingerprint.json,
    docs/SWEEPS.md) names the same build and input files, and the files still have their SHA-256.
    Shards of an older batch (no fingerprint at all) are not checked."""
    setups: dict[int, tuple[str, list[tuple[str, str]]]] = {}
    for k in range(1, m + 1):
        stem = shard_stem(shards_dir, name, k, m)
        path = stem.with_name(stem.name + ".fingerprint.json")
        try:
            current = json.loads(path.read_text(encoding="utf-8"))["current"]
            setups[k] = (current["build_version"],
                         sorted((e["path"], e["sha256"]) for e in current["inputs"]))
        except FileNotFoundError:
            continue
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise SweepError(f"shard {k}/{m}: {path} is not a fingerprint ({e})") from e
    if not setups:
        return
    if len(setups) != m:
        raise SweepError(f"shards {', '.join(f'{k}/{m}' for k in range(1, m + 1) if k not in setups)}"
                         " have no fingerprint but the others do: made by another batch "
                         "(run the sweep again without --resume)")
    first_k, (first_build, first_inputs) = next(iter(setups.items()))
    for k, (build, inputs) in setups.items():
        if build != first_build:
            raise SweepError(f"shard {k}/{m} was made by build {build}, shard {first_k}/{m} by "
                             f"{first_build}: shards of two builds are not merged (run the sweep "
                             "again without --resume)")
        if inputs != first_inputs:
            changed = sorted(set(inputs) ^ set(first_inputs))
            raise SweepError(f"shard {k}/{m} and shard {first_k}/{m} were made from other input "
                             f"files ({changed[0][0]}): run the sweep again without --resume")
    for path, sha256 in first_inputs:
        try:
            now = hashlib.sha256(Path(path).read_bytes()).hexdigest()
        except OSError:
            now = None
        if now != sha256:
            raise SweepError(f"input file {path} changed since the shards were made: sha256 "
                             f"{sha256[:12]} -> {now[:12] if now else '(unreadable)'} (run the "
                             "sweep again without --resume)")


def merge(shards_dir: Path, out_dir: Path, name: str, m: int, run_ids: list[str]) -> Merged:
    """Writes out_dir/<name>.jsonl and .csv from the m shards, every run in run_index order, and
    checks that the runs are exactly the sweep's (each run_index once, with its run_id) and were
    made by one setup (check_fingerprints)."""
    check_fingerprints(shards_dir, name, m)
    total = len(run_ids)
    jsonl_lines: list[bytes | None] = [None] * total
    csv_rows: list[bytes | None] = [None] * total
    header: bytes | None = None
    merged = Merged(out_dir / f"{name}.jsonl", out_dir / f"{name}.csv")
    for k in range(1, m + 1):
        stem = shard_stem(shards_dir, name, k, m)
        jpath = stem.with_name(stem.name + ".jsonl")
        cpath = stem.with_name(stem.name + ".csv")
        lines = read_lines(jpath)
        rows = read_lines(cpath)
        want = shard_runs(total, k, m)
        if len(lines) != want or len(rows) != want + 1:
            raise SweepError(f"shard {k}/{m}: {jpath} holds {len(lines)} runs and {cpath} "
                             f"{max(0, len(rows) - 1)}, the shard has {want}: not complete "
                             "(--resume runs the rest)")
        if header is None:
            header = rows[0]
        elif rows[0] != header:
            raise SweepError(f"shard {k}/{m}: {cpath} has another header than shard 1's")
        for n, (line, row) in enumerate(zip(lines, rows[1:]), start=1):
            try:
                record = json.loads(line)
                index = record["run_index"]
                run_id = record["run_id"]
            except (ValueError, KeyError, TypeError) as e:
                raise SweepError(f"{jpath}:{n}: not a run record ({e})") from e
            if not isinstance(index, int) or not 0 <= index < total or index % m != k - 1:
                raise SweepError(f"{jpath}:{n}: run_index {index} is not a run of shard {k}/{m} "
                                 f"of this sweep ({total} runs)")
            if run_id != run_ids[index]:
                raise SweepError(f"{jpath}:{n}: run {index} is '{run_id}', the sweep's is "
                                 f"'{run_ids[index]}' (another sweep file?)")
            if record.get("sweep") != name:
                raise SweepError(f"{jpath}:{n}: sweep '{record.get('sweep')}', expected '{name}'")
            if jsonl_lines[index] is not None:
                raise SweepError(f"{jpath}:{n}: run {index} appears twice")
            if not row.startswith(f"{index},".encode()):
                raise SweepError(f"{cpath}:{n + 1}: not run {index} (line {n} of {jpath})")
            jsonl_lines[index] = line
            csv_rows[index] = row
            if record.get("error") is not None:
                merged.failed += 1
            elif record.get("grounded") is True:
                merged.grounded += 1
    missing = [i for i, line in enumerate(jsonl_lines) if line is None]
    if missing:
        raise SweepError(f"runs missing from the shards: {missing[:10]}")
    out_dir.mkdir(parents=True, exist_ok=True)
    for path, parts in ((merged.jsonl, jsonl_lines), (merged.csv, [header] + csv_rows)):
        tmp = path.with_name(path.name + ".tmp")
        with open(tmp, "wb") as f:
            f.writelines(p for p in parts if p is not None)
        os.replace(tmp, path)
    merged.runs = total
    return merged


def format_duration(s: float) -> str:
    """As the batch's summary: 6m10s, 1h02m03s, 42s."""
    total = int(round(max(0.0, s)))
    if total >= 3600:
        return f"{total // 3600}h{total // 60 % 60:02d}m{total % 60:02d}s"
    if total >= 60:
        return f"{total // 60}m{total % 60:02d}s"
    return f"{total}s"


def summary(name: str, merged: Merged, wall_s: float, how: str) -> str:
    """One line like the batch's."""
    return (f"sweep {name}: {merged.runs} runs, {merged.failed} failed, {merged.grounded} "
            f"grounded, {format_duration(wall_s)} {how} -> {merged.jsonl}, {merged.csv}")


# ---------------------------------------------------------------------------------------------
# The Dask side.
# ---------------------------------------------------------------------------------------------


def choose_tasks(args: argparse.Namespace, shards_dir: Path, name: str, total: int,
                 threads: int) -> int:
    """The shard count: the files' on --resume, else --tasks, else TASKS_PER_THREAD per thread."""
    on_disk = shard_counts_on_disk(shards_dir, name)
    if args.resume and on_disk:
        if len(on_disk) > 1:
            raise SweepError(f"{shards_dir} holds shards of {name} split {sorted(on_disk)} ways: "
                             "remove the ones of the other split")
        m = on_disk.pop()
        if args.tasks is not None and args.tasks != m:
            raise SweepError(f"--resume: {shards_dir} holds {name} in {m} shards, not --tasks "
                             f"{args.tasks}; resume with --tasks {m} (or without --tasks)")
        return m
    m = args.tasks if args.tasks is not None else TASKS_PER_THREAD * max(1, threads)
    return max(1, min(m, total))


def print_failure(result: dict[str, Any], m: int) -> None:
    """A shard that did not end with 0 or 2: its exit status and stderr."""
    if result["rc"] is not None:
        sys.stderr.write(f"{PROG}: shard {result['k']}/{m}: trench_finder_batch exited "
                         f"{result['rc']}\n")
    for line in result["stderr"].splitlines()[-40:]:
        sys.stderr.write(f"  shard {result['k']}/{m}: {line}\n")


def run_on_dask(args: argparse.Namespace, batch: str, sweep: Path, out_dir: Path, name: str,
                run_ids: list[str]) -> int:
    """Submits the shards that are not complete, waits for them, merges; the exit status."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as e:
        raise SweepError("dask.distributed is not importable by " + sys.executable +
                         " (Debian: apt-get install python3-distributed); --merge-only needs "
                         "no Dask") from e

    started = time.monotonic()
    shards_dir = out_dir / "shards"
    total = len(run_ids)
    if args.resume:
        choose_tasks(args, shards_dir, name, total, 1)  # a split that conflicts: before Dask starts
    cluster = None
    if args.scheduler:
        try:
            client = Client(args.scheduler, timeout="30s")
        except (OSError, TimeoutError) as e:
            raise SweepError(f"cannot reach the Dask scheduler {args.scheduler}: {e}") from e
        how = f"on {args.scheduler}"
    else:
        workers = args.local_workers or os.cpu_count() or 1
        # The worker processes ignore SIGINT (inherited): Ctrl-C in the terminal reaches the
        # whole process group, and the client, not the workers, is to stop the sweep.
        handler = signal.signal(signal.SIGINT, signal.SIG_IGN)
        try:
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        finally:
            signal.signal(signal.SIGINT, handler)
        client = Client(cluster)
        how = f"on {workers} local worker{'s' if workers != 1 else ''}"
    session = uuid.uuid4().hex  # task keys and the stop file: one per invocation
    stop_file = shards_dir / f".stop-{session}"
    try:
        threads = sum(w.get("nthreads", 1)
                      for w in client.scheduler_info().get("workers", {}).values())
        if threads == 0:
            raise SweepError(f"the scheduler {args.scheduler} has no workers")
        m = choose_tasks(args, shards_dir, name, total, threads)
        if not args.resume:
            remove_shard_files(shards_dir, name)
        shards_dir.mkdir(parents=True, exist_ok=True)
        hashes: dict[str, str | None] = {}
        todo = [k for k in range(1, m + 1)
                if not (shard_complete(shards_dir, name, k, m, total)
                        and shard_inputs_unchanged(shards_dir, name, k, m, hashes))]
        if not args.quiet:
            kept = m - len(todo)
            sys.stderr.write(f"{PROG}: {name}: {total} runs in {m} shards {how}"
                             + (f" ({kept} complete, kept)" if kept else "") + "\n")
        futures = [client.submit(run_shard, batch, str(sweep), str(shards_dir), name, k, m,
                                 os.getcwd(), str(stop_file), pure=False,
                                 key=f"{name}-shard-{k}-of-{m}-{session}")
                   for k in todo]
        shard_of = {f.key: k for f, k in zip(futures, todo)}
        done = m - len(todo)
        failures: dict[str, list[int]] = {}  # a batch's stderr -> the shards that printed it
        try:
            for future in as_completed(futures):
                k = shard_of[future.key]
                try:
                    result = future.result()
                except Exception as e:  # pylint: disable=broad-except  # the task or its worker
                    result = {"k": k, "rc": None, "stdout": "",
                              "stderr": f"the Dask task failed: {e!r}"}
                done += 1
                if result["rc"] in (0, 2):
                    if not args.quiet:
                        # "sweep NAME: 63 runs (shard 5/16), 0 failed, ... -> files": the counts
                        line = result["stdout"].strip().split(" -> ")[0].split(": ", 1)[-1]
                        sys.stderr.write(f"{PROG}: [{done}/{m}] shard {k}/{m}: {line}\n")
                    continue
                same = failures.setdefault(result["stderr"], [])
                if not same:  # a configuration error fails every shard alike: printed once
                    print_failure(result, m)
                same.append(k)
        except KeyboardInterrupt:
            sys.stderr.write(f"{PROG}: stopping: the runs under way finish and are written "
                             "(Ctrl-C again to quit at once); --resume goes on\n")
            stop_file.touch()
            try:
                for future in as_completed(futures):
                    future.exception()
            except KeyboardInterrupt:
                pass
            return 130
        if failures:
            for shards in failures.values():
                if len(shards) > 1:
                    sys.stderr.write(f"{PROG}: the same in {len(shards) - 1} more shards: "
                                     + ", ".join(f"{k}/{m}" for k in shards[1:21])
                                     + (", ..." if len(shards) > 21 else "") + "\n")
            failed = sum(len(v) for v in failures.values())
            sys.stderr.write(f"{PROG}: {name}: {failed} of {m} shards failed, nothing merged; "
                             "the shards done are kept (fix the cause, then --resume)\n")
            return 1
        merged = merge(shards_dir, out_dir, name, m, run_ids)
        print(summary(name, merged, time.monotonic() - started, f"in {m} shards {how}"))
        return 2 if merged.failed > 0 else 0
    finally:
        stop_file.unlink(missing_ok=True)
        client.close()
        if cluster is not None:
            cluster.close()


def merge_only(args: argparse.Namespace, out_dir: Path, name: str, run_ids: list[str]) -> int:
    """Merges the shards DIR/shards holds (all of one split, all complete)."""
    started = time.monotonic()
    shards_dir = out_dir / "shards"
    counts = shard_counts_on_disk(shards_dir, name)
    if args.tasks is not None:
        m = args.tasks
    elif len(counts) == 1:
        m = counts.pop()
    elif not counts:
        raise SweepError(f"no shard of {name} in {shards_dir} (<name>.shard-k-of-N.jsonl)")
    else:
        raise SweepError(f"{shards_dir} holds shards of {name} split {sorted(counts)} ways: "
                         "pass --tasks N")
    incomplete = [k for k in range(1, m + 1)
                  if not shard_complete(shards_dir, name, k, m, len(run_ids))]
    if incomplete:
        raise SweepError(f"{len(incomplete)} of {m} shards in {shards_dir} are not complete: "
                         + ", ".join(f"{k}/{m}" for k in incomplete[:20])
                         + " (run them with trench_finder_batch --shard k/N --resume)")
    merged = merge(shards_dir, out_dir, name, m, run_ids)
    print(summary(name, merged, time.monotonic() - started, f"merged from {m} shards"))
    return 2 if merged.failed > 0 else 0


class ArgumentParser(argparse.ArgumentParser):
    """Bad arguments exit 1, as the batch's (argparse's 2 means failed runs here)."""

    def error(self, message: str) -> NoReturn:
        self.print_usage(sys.stderr)
        self.exit(1, f"{self.prog}: error: {message}\n")


def parse_args(argv: Iterable[str]) -> argparse.Namespace:
    parser = ArgumentParser(
        prog="dask_sweep.py",
        description="Runs a sweep on Dask, one trench_finder_batch shard per task, and merges "
                    "the shards into DIR/<name>.jsonl and .csv in run order (docs/SWEEPS.md).",
        epilog="Exit: 0 ok, 1 bad arguments, a configuration error or a shard that failed to run, "
               "2 some runs failed (their lines carry \"error\"), 130 stopped by Ctrl-C.")
    parser.add_argument("--sweep", required=True, type=Path, metavar="FILE", help="sweep file")
    parser.add_argument("--out", required=True, type=Path, metavar="DIR",
                        help="output folder: DIR/<name>.jsonl, .csv; the shards in DIR/shards")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--local-workers", type=int, metavar="N",
                       help="a LocalCluster of N processes, one thread each (default: the cores)")
    where.add_argument("--merge-only", action="store_true",
                       help="no Dask: merge the complete shards in DIR/shards")
    parser.add_argument("--tasks", type=int, metavar="M",
                        help=f"shards (default {TASKS_PER_THREAD} per worker thread)")
    parser.add_argument("--resume", action="store_true",
                        help="keep the complete shards, resume the partial ones")
    parser.add_argument("--batch", metavar="PATH",
                        help="trench_finder_batch (default build/default/trench_finder_batch, "
                             "else on PATH)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    args = parser.parse_args(list(argv))
    if args.tasks is not None and args.tasks < 1:
        parser.error("--tasks must be at least 1")
    if args.local_workers is not None and args.local_workers < 1:
        parser.error("--local-workers must be at least 1")
    return args


def stop_on_sigterm(signum: int, frame: Any) -> None:  # pylint: disable=unused-argument
    """SIGTERM (a job scheduler ending the client's job, kill) stops the sweep as Ctrl-C does."""
    raise KeyboardInterrupt


def main(argv: Iterable[str]) -> int:
    args = parse_args(argv)
    signal.signal(signal.SIGTERM, stop_on_sigterm)
    try:
        sweep = args.sweep.resolve()
        if not sweep.is_file():
            raise SweepError(f"no sweep file {args.sweep}")
        out_dir = args.out.resolve()
        name = sweep_name(sweep)
        batch = find_batch(args.batch)
        run_ids = list_runs(batch, sweep, Path.cwd())
        if not run_ids:
            raise SweepError(f"{args.sweep}: the sweep has no runs")
        if args.merge_only:
            return merge_only(args, out_dir, name, run_ids)
        return run_on_dask(args, batch, sweep, out_dir, name, run_ids)
    except SweepError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{PROG}: stopped", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
