#!/usr/bin/python3
"""ctest results_analysis: the Python sweep analysis (scripts/results/) on the fixture
test/scripts/results_fixture/ (17 hand-made run records: main, lawnmower, navigation), against
hand-computed values.

The fixture (basin, 10 h missions, coverage 0.1 / 0.3 / 0.6 at 1 / 2 / 5 h, then the final value):
  trench_finder  3 runs: first detection 0.5, 1, 2 h; 80 % at 4, 5, 7 h (all within 8 h of the
                 detection); revisit 1.1, 1.2, 1.3; start distance 50, 150, 300 m
  reactive       4 runs: detection 0.5, 1, 1, 0.5 h; 80 % at 3 h (ok), 10 h (9 h after: fail),
                 never (fail), 2 h (ok): 2/4, failure 50 %; features lost 2, 4, 6, 8
  SCLC           3 runs: 80 % at 2.5, 3.5, 4.5 h (all ok); revisit 3.0, 2.5, 4.0
  lawnmower      1 run, never 80 %
  navigation     trench_finder, level perfect: final 0.9, 0.88, 0.86 (3/3 tracked); level weak:
                 0.8, 0.7, 0.75 (1/3: only the 0.8 run reached 80 %)
Usage: results_test.py (no arguments; python3 -m unittest works too).
"""

from __future__ import annotations

import copy
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FIXTURE = os.path.join(HERE, "results_fixture")
SCRIPT = os.path.join(ROOT, "scripts", "results", "make_results.py")
CLAIMS = os.path.join(ROOT, "config", "results", "claims.yaml")
sys.path.insert(0, os.path.join(ROOT, "scripts", "results"))

import yaml  # noqa: E402
from sweep_analysis import claims, records, report, stats, text  # noqa: E402

INF = math.inf


def load_fixture(directory: str = FIXTURE):
    loaded = records.load_runs(directory)
    assert not loaded.errors, loaded.errors
    return loaded


def claim_rows(directory: str, claims_file: str = CLAIMS) -> dict:
    """claim text -> (measured, verdict) for the fixture in `directory`."""
    loaded = load_fixture(directory)
    b = report.Builder(report.Inputs(directory, "RESULTS.md", ""), loaded.runs,
                       claims.load(claims_file))  # fmt: skip
    return {r.claim: (r.measured, r.verdict) for r in b.claim_rows()}


def edit_fixture(directory: str, name: str, edit) -> None:
    """Rewrites <directory>/<name>.jsonl with edit(record) applied to every record."""
    path = os.path.join(directory, name + ".jsonl")
    with open(path) as f:
        recs = [json.loads(line) for line in f if line.strip()]
    with open(path, "w") as f:
        for r in recs:
            edit(r)
            f.write(json.dumps(r) + "\n")


class Statistics(unittest.TestCase):
    def test_type7_quartiles(self):
        q = stats.quartiles([4.0, 1.0, float("nan"), 3.0, 2.0])
        self.assertEqual((q.n, q.q1, q.median, q.q3), (4, 1.75, 2.5, 3.25))

    def test_never_sorts_last_and_wins_an_interpolation(self):
        q = stats.quartiles([2.0, INF, 1.0])
        self.assertEqual((q.q1, q.median, q.q3), (1.5, 2.0, INF))
        self.assertEqual(stats.quartiles([INF, INF]).median, INF)
        self.assertEqual(stats.quartiles([]).n, 0)

    def test_text(self):
        self.assertEqual(text.fmt(-0.001, 2), "0.00")
        self.assertEqual(text.fmt(INF, 1), "never")
        self.assertEqual(text.fmt(float("nan"), 1), "n/a")
        # printf rounding of exact halves (to even), as the C++ report had it: 3.5 -> 4, 6.5 -> 6
        self.assertEqual(text.quart(stats.quartiles([2, 4, 6, 8]), 0), "5 [4, 6]")
        self.assertEqual(text.rate(stats.Rate(0, 0)), "n/a (0 runs)")
        self.assertEqual(text.shell_quote("it's"), "'it'\\''s'")
        self.assertEqual(stats.time_grid(0.25, 0.1), [0.0, 0.1, 0.2])

    def test_coverage_at_and_tracking_of_one_run(self):
        runs = load_fixture().runs
        r = next(stats.rows(runs[(runs["sweep"] == "main") & (runs["run_index"] == 0)]))
        got = stats.coverage_at(r, [0.5, 1.0, 4.99, 5.0, 10.0, 10.5])
        self.assertEqual(list(got[:5]), [0.0, 0.1, 0.3, 0.6, 0.9])
        self.assertTrue(math.isnan(got[5]))  # past the 10 h mission
        success = stats.Success()
        self.assertTrue(stats.tracking_success(r, success))
        # Cut short: detected 1 h before a 2 h mission's end, never at 80 %.
        short = r._replace(duration_s=7200.0, first_detection_s=3600.0, time_to_coverage={})
        short = short._replace(cov_t=short.cov_t[:2], cov_v=short.cov_v[:2])
        self.assertFalse(stats.tracking_success(short, success))
        self.assertTrue(stats.tracking_censored(short, success))
        self.assertFalse(stats.tracking_censored(short._replace(grounded=True), success))


class Aggregation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.runs = load_fixture().runs
        cls.success = claims.load(CLAIMS).success

    def behavior(self, sweep: str, b: str):
        r = self.runs
        return r[(r["sweep"] == sweep) & (r["behavior"] == b)]

    def test_rates(self):
        self.assertEqual(stats.tracking_rate(self.behavior("main", "reactive"), self.success),
                         stats.Rate(2, 4))  # fmt: skip
        self.assertEqual(stats.tracking_rate(self.behavior("main", "sclc"), self.success),
                         stats.Rate(3, 3))  # fmt: skip
        self.assertEqual(stats.search_rate(self.behavior("lawnmower", "lawnmower")),
                         stats.Rate(1, 1))  # fmt: skip

    def test_times_and_metrics(self):
        t = stats.time_to(self.behavior("main", "trench_finder"), 0.8)
        self.assertEqual((t.quartiles_s.q1, t.median_s, t.quartiles_s.q3), (16200, 18000, 21600))
        self.assertEqual(text.time_text(t), "5.0 [4.5, 6.0] h; 3/3 reached")
        t = stats.time_to(self.behavior("main", "reactive"), 0.8)
        self.assertEqual((t.reached, t.runs, t.quartiles_s.q3), (3, 4, INF))
        after = stats.time_to_after_detection(self.behavior("main", "sclc"), 0.8)
        self.assertEqual(after.median_s, 12600 - 1800)  # 7200, 10800, 12600 after detection
        rev = stats.metric(self.behavior("main", "sclc"), "revisit_ratio")
        self.assertEqual((rev.q1, rev.median, rev.q3), (2.75, 3.0, 3.5))
        cov = stats.coverage_quartiles_at(self.behavior("main", "reactive"), 5.0)
        self.assertEqual((cov.n, cov.median), (4, 0.6))

    def test_rendered_rows(self):
        b = report.Builder(report.Inputs(FIXTURE, "RESULTS.md", ""), self.runs, claims.load(CLAIMS))
        md = report.render(b.context())
        self.assertIn("| reactive (Fig. 5) | 4 | 0 | 50% (2/4) | 0 | 100% (4/4) | 0 | 5 [4, 6] |", md)
        self.assertIn("| trench_finder | 0.50 [0.50, 0.50]; detected 1/1 | 1.00 [1.00, 1.00]; "
                      "detected 1/1 | 2.00 [2.00, 2.00]; detected 1/1 | no runs | no runs | - |",
                      md)  # fmt: skip
        self.assertIn("| weak | 3 | 33% (1/3) | 100% (3/3) | 0.60 [0.60, 0.60] |", md)
        self.assertIn("**The parameters sweep is missing**", md)
        self.assertIn("## Runs that could not run\n\nNone.\n", md)


class Verdicts(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="results_test_")
        self.dir = os.path.join(self.tmp, "runs")
        shutil.copytree(FIXTURE, self.dir)

    def tearDown(self):
        shutil.rmtree(self.tmp)

    REACTIVE = "Reactive loses the feature about half the time [basin]"
    SCLC = "SCLC keeps the feature but revisits [basin]"
    TF = "trench_finder maps the feature, better than the baselines [basin]"
    NAV = "trench_finder maps the feature despite navigation error (weak) [basin]"

    def test_fixture_verdicts(self):
        rows = claim_rows(self.dir)
        self.assertEqual(rows[self.REACTIVE],
                         ("failure 50% (2/4); features lost 5 [4, 6]", "agrees (few runs: 4)"))  # fmt: skip
        self.assertEqual(rows[self.SCLC][1], "agrees (few runs: 3)")
        self.assertEqual(rows[self.TF][1], "does not agree: SCLC reaches 80 % sooner (few runs: 3)")
        self.assertTrue(rows[self.NAV][0].startswith("0.75 ["), rows[self.NAV][0])
        self.assertEqual(rows[self.NAV][1], "agrees (few runs: 3)")  # 0.75 >= 0.8 * 0.88

    def test_reactive_flips_when_its_failure_rate_crosses_70_percent(self):
        def lose(r):  # run 3 no longer reaches 80 %: 1/4 tracked, failure 75 % > 70 %
            if r["run_index"] == 3:
                r["time_to_coverage_s"]["0.8"] = None

        edit_fixture(self.dir, "main", lose)
        measured, verdict = claim_rows(self.dir)[self.REACTIVE]
        self.assertTrue(measured.startswith("failure 75% (3/4)"), measured)
        self.assertEqual(verdict, "does not agree: fails more often than the paper (few runs: 4)")

    def test_reactive_flips_below_30_percent(self):
        def keep(r):  # runs 4 and 5 reach 80 % 4 h after their detection: 4/4, failure 0 %
            if r["run_index"] in (4, 5):
                r["time_to_coverage_s"]["0.8"] = 18000

        edit_fixture(self.dir, "main", keep)
        verdict = claim_rows(self.dir)[self.REACTIVE][1]
        self.assertEqual(verdict, "does not agree: fails less often than the paper (few runs: 4)")

    def test_threshold_is_data(self):
        # The same records against high: 0.4 -> 50 % failure is now outside [30%, 40%].
        with open(CLAIMS) as f:
            data = yaml.safe_load(f)
        data = copy.deepcopy(data)
        for c in data["claims"]:
            if c["id"] == "reactive":
                c["thresholds"]["high"] = 0.4
        path = os.path.join(self.tmp, "claims.yaml")
        with open(path, "w") as f:
            yaml.safe_dump(data, f)
        verdict = claim_rows(self.dir, path)[self.REACTIVE][1]
        self.assertEqual(verdict, "does not agree: fails more often than the paper (few runs: 4)")
        self.assertIn("within [30%, 40%]", claims.rules_text(claims.load(path)))

    def test_sclc_flips_when_it_revisits_less_than_trench_finder(self):
        def fewer(r):
            if r["axes"].get("behavior") == "sclc":
                r["revisit_ratio"] = 1.0

        edit_fixture(self.dir, "main", fewer)
        verdict = claim_rows(self.dir)[self.SCLC][1]
        self.assertEqual(verdict, "does not agree: SCLC does not revisit more than trench_finder "
                         "(few runs: 3)")  # fmt: skip

    def test_navigation_flips_below_80_percent_of_perfect(self):
        lower = {0.8: 0.6, 0.7: 0.7, 0.75: 0.65}  # median 0.65 < 0.8 * 0.88 = 0.704

        def drop(r):
            if r["axes"]["navigation"] == "weak":
                r["contour_coverage"] = lower[r["contour_coverage"]]

        edit_fixture(self.dir, "navigation", drop)
        verdict = claim_rows(self.dir)[self.NAV][1]
        self.assertEqual(verdict, "does not agree: coverage drops to 74% of perfect (few runs: 3)")


class CommandLine(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="results_cli_")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def run_script(self, runs: str, out: str, *extra: str):
        return subprocess.run(
            [sys.executable, SCRIPT, "--runs", runs, "--out", out, *extra],
            capture_output=True, text=True, timeout=120,
        )  # fmt: skip

    def test_deterministic_report_and_figures(self):
        outputs = []
        for k in range(2):
            d = os.path.join(self.tmp, f"r{k}")
            p = self.run_script(FIXTURE, os.path.join(d, "RESULTS.md"), "--figures",
                                os.path.join(d, "results"))  # fmt: skip
            self.assertEqual(p.returncode, 0, p.stderr)
            files = sorted(os.listdir(os.path.join(d, "results")))
            with open(os.path.join(d, "RESULTS.md")) as f:
                md = f.read().replace(f"/r{k}/", "/r/")
            pngs = [open(os.path.join(d, "results", n), "rb").read() for n in files]
            outputs.append((md, files, pngs))
        self.assertEqual(outputs[0][1], ["coverage_basin.png", "navigation_curves_basin.png",
                                         "navigation_levels_basin.png", "search_basin.png",
                                         "tracking_basin.png"])  # fmt: skip
        self.assertEqual(outputs[0], outputs[1])
        self.assertIn("![Contour coverage vs mission time, bundled basin", outputs[0][0])
        self.assertIn("(results/coverage_basin.png)", outputs[0][0])
        self.assertIn("*Figure 5. ", outputs[0][0])

    def test_malformed_record_names_file_and_line(self):
        runs = os.path.join(self.tmp, "runs")
        shutil.copytree(FIXTURE, runs)
        with open(os.path.join(runs, "lawnmower.jsonl"), "a") as f:
            f.write('{"run_index": 1}\n')
        p = self.run_script(runs, os.path.join(self.tmp, "R.md"), "--no-figures")
        self.assertEqual(p.returncode, 1)
        self.assertIn("lawnmower.jsonl:2: missing key 'run_id'", p.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "R.md")))
        p = self.run_script(os.path.join(self.tmp, "none"), os.path.join(self.tmp, "R.md"))
        self.assertEqual(p.returncode, 1)
        self.assertIn("is not a folder", p.stderr)
        p = self.run_script(FIXTURE, os.path.join(self.tmp, "R.md"), "--figures")
        self.assertEqual(p.returncode, 1)
        self.assertIn("--figures: expected one argument", p.stderr)

    def test_shards_hidden_by_the_merged_file_and_duplicates_dropped(self):
        runs = os.path.join(self.tmp, "runs")
        shutil.copytree(FIXTURE, runs)
        shutil.copy(os.path.join(runs, "main.jsonl"), os.path.join(runs, "main.shard-1-of-2.jsonl"))
        shutil.copy(os.path.join(runs, "lawnmower.jsonl"),
                    os.path.join(runs, "solo.shard-1-of-2.jsonl"))  # fmt: skip
        loaded = records.load_runs(runs)
        self.assertEqual([os.path.basename(f) for f in loaded.files],
                         ["lawnmower.jsonl", "main.jsonl", "navigation.jsonl",
                          "solo.shard-1-of-2.jsonl"])  # fmt: skip
        self.assertEqual(len(loaded.runs), 17)  # the solo shard repeats lawnmower's run 0
        self.assertEqual(len(loaded.warnings), 1)
        self.assertIn("duplicate run_index 0 of sweep 'lawnmower' dropped", loaded.warnings[0])


if __name__ == "__main__":
    unittest.main(verbosity=2)
