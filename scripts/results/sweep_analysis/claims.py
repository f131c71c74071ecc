"""The paper's claims and their verdicts, as config/results/claims.yaml declares them (the file
comment there says what a claim holds and how a verdict is reached)."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import jinja2
import pandas as pd
import yaml

from . import stats, text


def environment() -> jinja2.Environment:
    env = jinja2.Environment(undefined=jinja2.StrictUndefined, autoescape=False)
    env.globals.update(
        percent=text.percent,
        rate=text.rate,
        quart=text.quart,
        time_text=text.time_text,
        fmt=text.fmt,
        nan=math.nan,
    )
    return env


@dataclass
class Config:
    """config/results/claims.yaml, read."""

    data: dict

    @property
    def claims(self) -> list[dict]:
        return self.data["claims"]

    @property
    def definitions(self) -> dict:
        return self.data["definitions"]

    @property
    def few_runs(self) -> int:
        return int(self.data["few_runs"])

    @property
    def success(self) -> stats.Success:
        d = self.definitions
        return stats.Success(float(d["tracking_coverage"]), float(d["tracking_window_h"]) * 3600.0)

    def claim(self, claim_id: str) -> dict:
        for c in self.claims:
            if c["id"] == claim_id:
                return c
        raise KeyError(f"no claim '{claim_id}' in the claims file")


REQUIRED_CLAIM_KEYS = ("id", "label", "scope", "quote", "claim", "tested_by", "rule", "measured",
                       "agrees_when", "runs")  # fmt: skip
SCOPES = ("world", "navigation_level")


def load(path: str) -> Config:
    """Reads and checks the claims file; ValueError names what is wrong."""
    with open(path, encoding="utf-8") as f:
        data = yaml.safe_load(f)
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    for key in ("few_runs", "definitions", "claims", "expected_sweeps", "commands", "quotes",
                "absent", "references"):  # fmt: skip
        if key not in data:
            raise ValueError(f"{path}: missing key '{key}'")
    env = environment()
    for i, c in enumerate(data["claims"]):
        where = f"{path}: claim {c.get('id', i)}"
        for key in REQUIRED_CLAIM_KEYS:
            if key not in c:
                raise ValueError(f"{where}: missing key '{key}'")
        if c["scope"] not in SCOPES:
            raise ValueError(f"{where}: scope '{c['scope']}' is not one of {', '.join(SCOPES)}")
        try:  # every expression and text compiles
            for t in c["agrees_when"]:
                env.compile_expression(t["test"])
                env.from_string(t["otherwise"])
            env.compile_expression(str(c["runs"]))
            if "testable" in c:
                env.compile_expression(c["testable"])
            for key in ("claim", "tested_by", "rule", "measured"):
                env.from_string(c[key])
        except jinja2.TemplateSyntaxError as e:
            raise ValueError(f"{where}: {e}") from None
    return Config(data)


class Group:
    """One behavior's (or one navigation level's) runs, and what the claims ask of them."""

    def __init__(self, key: str, runs: pd.DataFrame, success: stats.Success):
        self.key = key
        self.frame = runs
        self.success = success

    @property
    def runs(self) -> int:
        return len(self.frame)

    @functools.cached_property
    def tracking(self) -> stats.Rate:
        return stats.tracking_rate(self.frame, self.success)

    @functools.cached_property
    def search(self) -> stats.Rate:
        return stats.search_rate(self.frame)

    @functools.cached_property
    def revisit(self) -> stats.Quartiles:
        return stats.metric(self.frame, "revisit_ratio")

    @functools.cached_property
    def features_lost(self) -> stats.Quartiles:
        return stats.metric(self.frame, "features_lost")

    @functools.cached_property
    def final_coverage(self) -> stats.Quartiles:
        return stats.metric(self.frame, "contour_coverage")

    @functools.lru_cache(maxsize=None)
    def time_to(self, level: float) -> stats.TimeTo:
        return stats.time_to(self.frame, level)


@dataclass
class Row:
    claim: str
    tested_by: str
    measured: str
    verdict: str


def few_note(n: int, few_runs: int) -> str:
    return f" (few runs: {n})" if n < few_runs else ""


def evaluate(claim: dict, names: dict, world: str, few_runs: int) -> Row:
    """One claim's row in one unit (a world, or a world and a navigation level). `names`: the
    behaviors (scope world; None when absent) or level / reference (scope navigation_level)."""
    env = environment()
    ctx = dict(names, world=world, **claim.get("thresholds", {}))

    def render(s: str) -> str:
        return env.from_string(s).render(ctx)

    def value(expr: str):
        return env.compile_expression(str(expr))(ctx)

    row = Row(f"{render(claim['claim'])} [{world}]", render(claim["tested_by"]), "", "")
    if any(names.get(b) is None for b in claim.get("requires", [])):
        row.measured = render(claim["missing"]["measured"])
        row.verdict = render(claim["missing"]["verdict"])
        return row
    row.measured = render(claim["measured"])
    if "testable" in claim and not value(claim["testable"]):
        row.verdict = render(claim["untestable"])
        return row
    if any(names.get(b) is None for b in claim.get("compared_with", [])):
        row.verdict = render(claim["not_compared"])
    else:
        failed = [render(t["otherwise"]) for t in claim["agrees_when"] if not value(t["test"])]
        row.verdict = "agrees" if not failed else "does not agree: " + "; ".join(failed)
    row.verdict += few_note(int(value(claim["runs"])), few_runs)
    return row


def rules_text(config: Config) -> str:
    """The verdict rules of every claim, in the file's order, joined by "; "."""
    env = environment()
    return "; ".join(
        env.from_string(c["rule"]).render(c.get("thresholds", {})) for c in config.claims
    )
