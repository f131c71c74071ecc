#!/usr/bin/python3
"""rostest (lockstep_equality.test, lockstep_equality_predictive.test): the simulator node in
lockstep mode produces the same mission as the headless runner for the same mission file,
overrides and seed: feature_map.csv, track.csv and events.csv byte-identical, metrics.json equal
except the wall-clock numbers. The runner gets the simulator node's ~seed and ~overrides (the
.test file's; SEED and OVERRIDES when it sets none)."""

import difflib
import os
import sys
import tempfile

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402
from trench_finder.msg import SimStatus  # noqa: E402

SEED = 3  # when the .test file gives the simulator node no ~seed
OVERRIDES = ["duration_s=900"]  # ... and no ~overrides
RUN_TIMEOUT_S = 300.0  # wall, for the ROS run and again for the runner
WALL_CLOCK_KEYS = {"wall_time_s", "real_time_factor"}
IDENTICAL = ["feature_map.csv", "track.csv", "events.csv"]


def first_difference(a_path, b_path):
    """The first differing lines of two text files, as a short unified diff."""
    with open(a_path, errors="replace") as f:
        a = f.read().splitlines()
    with open(b_path, errors="replace") as f:
        b = f.read().splitlines()
    diff = list(difflib.unified_diff(a, b, "ros/" + os.path.basename(a_path),
                                     "runner/" + os.path.basename(b_path), n=1, lineterm=""))
    return "%d vs %d lines\n%s" % (len(a), len(b), "\n".join(diff[:12]))


class LockstepEquality(util.KeepOnFailure):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_lockstep_equality")
        cls.ros_out = rospy.get_param("/trench_finder_sim/output_dir")
        cls.status = util.Recorder("sim_status", SimStatus, keep=20, queue_size=10000)
        cls.down = None
        try:
            cls.seen = util.wait_sim_done(
                cls.ros_out, lambda: any(m.finished for m in cls.status.snapshot()), RUN_TIMEOUT_S
            )
        except util.NodesDown as e:
            cls.seen, cls.down = None, str(e)
        cls.runner_out = tempfile.mkdtemp(prefix="trench_finder_runner_")
        seed = rospy.get_param("/trench_finder_sim/seed", SEED)
        cls.runner_cmd = ["rosrun", util.PKG, "trench_finder_mission_runner", "--mission",
                          util.mission_path(), "--seed", str(seed)]
        for s in rospy.get_param("/trench_finder_sim/overrides", OVERRIDES):
            cls.runner_cmd += ["--set", s]
        cls.runner_cmd += ["--out", cls.runner_out, "--quiet"]
        cls.runner_rc, cls.runner_output = (None, "not run: the ROS mission did not finish")
        if cls.seen:
            cls.runner_rc, cls.runner_output = util.run(cls.runner_cmd, RUN_TIMEOUT_S)
        cls.failed = False

    @classmethod
    def tearDownClass(cls):
        cls.remove_outputs(cls.ros_out, cls.runner_out)  # kept when a test failed

    def setUp(self):
        self.assertIsNone(self.down, self.down)
        self.assertIsNotNone(self.seen, "the lockstep ROS mission did not finish within %.0f "
                             "wall s (last sim_status: %s)" % (RUN_TIMEOUT_S, self.status.last()))
        self.assertIn(self.runner_rc, (0, 3), "the headless runner failed (exit %s):\n$ %s\n%s"
                      % (self.runner_rc, " ".join(self.runner_cmd), util.tail(self.runner_output)))

    def paths(self, name):
        a, b = os.path.join(self.ros_out, name), os.path.join(self.runner_out, name)
        self.assertTrue(os.path.isfile(a), "the sim node wrote no %s in %s" % (name, self.ros_out))
        self.assertTrue(os.path.isfile(b), "the runner wrote no %s" % name)
        return a, b

    def test_feature_map_identical(self):
        a, b = self.paths("feature_map.csv")
        with open(a, "rb") as fa, open(b, "rb") as fb:
            same = fa.read() == fb.read()
        self.assertTrue(same, "feature_map.csv differs (ROS %s, runner %s):\n%s"
                        % (a, b, first_difference(a, b)))

    def test_track_events_visitation_identical(self):
        differing = []
        for name in IDENTICAL + ["visitation_map.csv"]:
            a, b = self.paths(name)
            with open(a, "rb") as fa, open(b, "rb") as fb:
                if fa.read() != fb.read():
                    differing.append("%s: %s" % (name, first_difference(a, b)))
        self.assertFalse(differing, "outputs differ between lockstep ROS (%s) and the runner "
                         "(%s):\n%s" % (self.ros_out, self.runner_out, "\n\n".join(differing)))

    def test_metrics_equal_but_wall_clock(self):
        a, b = self.paths("metrics.json")
        ros, runner = util.load_json(a), util.load_json(b)
        keys = (set(ros) | set(runner)) - WALL_CLOCK_KEYS
        differing = ["%s: ros %r, runner %r" % (k, ros.get(k, "<missing>"), runner.get(k, "<missing>"))
                     for k in sorted(keys) if ros.get(k, "<missing>") != runner.get(k, "<missing>")]
        self.assertFalse(differing, "metrics.json differs:\n" + "\n".join(differing))
        self.assertGreater(ros["feature_cells"], 0, "nothing was mapped: a vacuous comparison")

    def test_same_output_files(self):
        ros = {f for f in os.listdir(self.ros_out) if os.path.isfile(os.path.join(self.ros_out, f))}
        runner = set(os.listdir(self.runner_out))
        self.assertFalse(runner - ros, "the runner writes files the sim node does not: %s"
                         % sorted(runner - ros))

    def test_final_sim_status_says_lockstep(self):
        final = [m for m in self.status.snapshot() if m.finished]
        if not final:
            self.skipTest("the final sim_status came before this test subscribed (%s)" % self.seen)
        self.assertTrue(final[-1].lockstep, "sim_status.lockstep false in lockstep mode")
        self.assertEqual(final[-1].step, final[-1].total_steps)


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "lockstep_equality", LockstepEquality)
