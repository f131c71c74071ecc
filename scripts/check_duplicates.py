#!/usr/bin/python3
"""Duplicate-code check of scripts/test.sh: no block of MIN (10) or more lines repeated in src/.

Debian 12 packages no copy-paste detector (apt-cache search: no pmd/CPD, duplo, simian, jscpd
or clonedigger), so this is a small one in the spirit of duplo, with its tests in
test/scripts/check_duplicates_test.py (ctest duplicate_check_script).

Lines are compared after normalisation: comments removed (// and /* */, not inside string or
character literals), whitespace collapsed, and blank lines, preprocessor lines (#include ...) and
lines of fewer than 3 characters (a lone '}' or '};') left out. A block is MIN or more such
significant lines in a row that occur again, in the same file (not overlapping) or another one;
each block is reported once, at its greatest extent, as both places with their line ranges.

Usage: check_duplicates.py [--min-lines N] [--allow FILE] [--root DIR] [PATH...]
  PATH      files or folders (searched for *.cc, *.h), relative to --root; default src
  --allow   pairs of files whose shared blocks are accepted, one pair a line
            ("path/a.cc path/b.cc  # why"); default scripts/check_duplicates.allow when present
Exit status: 0 clean, 1 duplicates found, 2 bad usage.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
from typing import Dict, Iterable, List, NamedTuple, Sequence, Set, Tuple

MIN_LINES = 10
MIN_CHARS = 3
EXTENSIONS = (".cc", ".h", ".cpp", ".hpp")


class Line(NamedTuple):
    number: int  # 1-based line number in the file
    text: str  # normalised


class Block(NamedTuple):
    file_a: str
    first_a: int
    last_a: int
    file_b: str
    first_b: int
    last_b: int
    lines: int  # significant lines
    sample: Tuple[str, ...]


def strip_comments(lines: Sequence[str]) -> List[str]:
    """The lines without their comments; string and character literals are kept whole."""
    out = []
    in_block = False
    for raw in lines:
        res = []
        i, n = 0, len(raw)
        quote = ""
        while i < n:
            c = raw[i]
            if in_block:
                if raw.startswith("*/", i):
                    in_block = False
                    i += 2
                else:
                    i += 1
                continue
            if quote:
                res.append(c)
                if c == "\\" and i + 1 < n:
                    res.append(raw[i + 1])
                    i += 2
                    continue
                if c == quote:
                    quote = ""
                i += 1
                continue
            if raw.startswith("//", i):
                break
            if raw.startswith("/*", i):
                in_block = True
                i += 2
                res.append(" ")
                continue
            if c in "\"'":
                # A digit separator (1'000) is no character literal.
                if c == "'" and i > 0 and raw[i - 1].isalnum() and i + 1 < n and raw[i + 1].isalnum():
                    res.append(c)
                    i += 1
                    continue
                quote = c
            res.append(c)
            i += 1
        out.append("".join(res))
    return out


def significant_lines(text: str) -> List[Line]:
    result = []
    for number, line in enumerate(strip_comments(text.splitlines()), start=1):
        norm = re.sub(r"\s+", " ", line).strip()
        if len(norm) < MIN_CHARS or norm.startswith("#"):
            continue
        result.append(Line(number, norm))
    return result


def find_blocks(files: Dict[str, List[Line]], min_lines: int = MIN_LINES) -> List[Block]:
    """Every maximal block of min_lines or more significant lines found at two places."""
    windows: Dict[Tuple[str, ...], List[Tuple[str, int]]] = {}
    for name in sorted(files):
        texts = [line.text for line in files[name]]
        for i in range(len(texts) - min_lines + 1):
            windows.setdefault(tuple(texts[i:i + min_lines]), []).append((name, i))
    pairs: Set[Tuple[str, int, str, int]] = set()
    for places in windows.values():
        for x in range(len(places)):
            for y in range(x + 1, len(places)):
                (fa, ia), (fb, ib) = places[x], places[y]
                if fa == fb and ib - ia < min_lines:
                    continue  # overlapping: a run of like lines, not a copy
                pairs.add((fa, ia, fb, ib))
    blocks = []
    for fa, ia, fb, ib in sorted(pairs):
        if (fa, ia - 1, fb, ib - 1) in pairs:
            continue  # inside a block that starts earlier
        k = 1
        while (fa, ia + k, fb, ib + k) in pairs:
            k += 1
        count = k + min_lines - 1
        la, lb = files[fa], files[fb]
        blocks.append(Block(fa, la[ia].number, la[ia + count - 1].number, fb, lb[ib].number,
                            lb[ib + count - 1].number, count,
                            tuple(line.text for line in la[ia:ia + count])))
    return blocks


def read_allow(path: str) -> Set[Tuple[str, str]]:
    allowed: Set[Tuple[str, str]] = set()
    if not path or not os.path.exists(path):
        return allowed
    with open(path, encoding="utf-8") as f:
        for number, raw in enumerate(f, start=1):
            words = raw.split("#", 1)[0].split()
            if not words:
                continue
            if len(words) != 2:
                raise ValueError(f"{path}:{number}: want two paths, got {raw.strip()!r}")
            allowed.add((min(words), max(words)))
    return allowed


def source_files(root: str, paths: Iterable[str]) -> List[str]:
    found = []
    for p in paths:
        full = os.path.join(root, p)
        if os.path.isfile(full):
            found.append(os.path.normpath(p))
        elif os.path.isdir(full):
            for d, _, names in os.walk(full):
                for n in names:
                    if n.endswith(EXTENSIONS):
                        found.append(os.path.normpath(os.path.relpath(os.path.join(d, n), root)))
        else:
            raise FileNotFoundError(f"no such file or folder: {p}")
    return sorted(set(found))


def main(argv: Sequence[str]) -> int:
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--min-lines", type=int, default=MIN_LINES)
    parser.add_argument("--allow", default=None)
    parser.add_argument("--root", default=os.path.dirname(here))
    parser.add_argument("paths", nargs="*", default=["src"])
    try:
        args = parser.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    if args.min_lines < 2:
        print("check_duplicates: --min-lines must be at least 2", file=sys.stderr)
        return 2
    allow_path = args.allow
    if allow_path is None:
        allow_path = os.path.join(args.root, "scripts", "check_duplicates.allow")
    try:
        allowed = read_allow(allow_path)
        names = source_files(args.root, args.paths)
    except (ValueError, FileNotFoundError) as e:
        print(f"check_duplicates: {e}", file=sys.stderr)
        return 2
    files = {}
    for name in names:
        with open(os.path.join(args.root, name), encoding="utf-8", errors="replace") as f:
            files[name] = significant_lines(f.read())
    blocks = find_blocks(files, args.min_lines)
    reported = [b for b in blocks if (min(b.file_a, b.file_b), max(b.file_a, b.file_b)) not in allowed]
    for b in reported:
        print(f"{b.file_a}:{b.first_a}-{b.last_a} and {b.file_b}:{b.first_b}-{b.last_b}: "
              f"{b.lines} lines repeated:")
        for text in b.sample[:6]:
            print(f"    {text}")
        if len(b.sample) > 6:
            print(f"    ... ({len(b.sample) - 6} more)")
    accepted = len(blocks) - len(reported)
    print(f"check_duplicates: {len(names)} files, {len(reported)} repeated blocks of "
          f">= {args.min_lines} lines" + (f" ({accepted} accepted by {allow_path})" if accepted else ""))
    return 1 if reported else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
