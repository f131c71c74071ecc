"""How the report writes numbers: fixed decimals without "-0", NaN "n/a", +inf "never"."""

from __future__ import annotations

import math

from .stats import Quartiles, Rate, TimeTo


def fmt(v: float, decimals: int) -> str:
    if math.isnan(v):
        return "n/a"
    if math.isinf(v):
        return "never" if v > 0 else "-inf"
    s = "%.*f" % (decimals, v)
    if len(s) > 1 and s[0] == "-" and not s.strip("-0."):
        s = s[1:]
    return s


def percent(f: float) -> str:
    return fmt(100.0 * f, 0) + "%" if math.isfinite(f) else "n/a"


def rate(r: Rate) -> str:
    if r.total == 0:
        return "n/a (0 runs)"
    return f"{percent(r.value)} ({r.successes}/{r.total})"


def quart(q: Quartiles, decimals: int, scale: float = 1.0, expected_n: int = -1) -> str:
    """"median [Q1, Q3]" scaled by `scale`; " (n=K)" when K differs from `expected_n` (>= 0)."""
    if q.n == 0:
        return "n/a"
    s = (
        f"{fmt(q.median * scale, decimals)} [{fmt(q.q1 * scale, decimals)}, "
        f"{fmt(q.q3 * scale, decimals)}]"
    )
    if expected_n >= 0 and q.n != expected_n:
        s += f" (n={q.n})"
    return s


def time_text(t: TimeTo) -> str:
    if t.runs == 0:
        return "n/a"
    if t.reached == 0:
        return f"never; 0/{t.runs} reached"
    return f"{quart(t.quartiles_s, 1, 1.0 / 3600.0)} h; {t.reached}/{t.runs} reached"


def hours(h: float) -> str:
    return "%g h" % h


def code(s: str) -> str:
    return "`" + s + "`"


PLAIN = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-/=:,+@%")


def shell_quote(s: str) -> str:
    if s and all(c in PLAIN for c in s):
        return s
    return "'" + s.replace("'", "'\\''") + "'"


def slug(s: str) -> str:
    out = "".join(c if (c.isascii() and (c.isalnum() or c in "-_")) else "_" for c in s)
    return out or "x"
