#!/usr/bin/python3
"""rostest (bad_params.test): a bad parameter makes a node exit non-zero at start and say which
parameter (or file) is wrong. Each case runs the node with rosrun under its own node name, so
the private parameters one case leaves on the parameter server do not reach the next."""

import os
import sys
import tempfile
import unittest

import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402

TIMEOUT_S = 45.0  # a node that starts anyway is killed after this (and the case fails)


class BadParams(unittest.TestCase):
    def expect_failure(self, node, name, args, must_name):
        cmd = ["rosrun", util.PKG, node, "__name:=" + name] + args
        rc, out = util.run(cmd, TIMEOUT_S)
        shown = "$ %s\n%s" % (" ".join(cmd), util.tail(out))
        self.assertIsNotNone(rc, "did not exit within %.0f s (it should refuse to start):\n%s"
                             % (TIMEOUT_S, shown))
        self.assertNotEqual(rc, 0, "exit code 0, expected non-zero:\n" + shown)
        for text in must_name:
            self.assertIn(text, out, "the output does not name '%s':\n%s" % (text, shown))
        return rc, out

    # --- behavior node ----------------------------------------------------------------------
    def test_behavior_negative_dead_band(self):
        rc, _ = self.expect_failure("trench_finder_behavior", "bad_behavior_dead_band",
                                    ["_detection/dead_band:=-1.0"], ["dead_band"])
        self.assertEqual(rc, 1, "the contract: exit code 1 for a bad value")

    def test_behavior_misspelled_key(self):
        rc, _ = self.expect_failure("trench_finder_behavior", "bad_behavior_treshold",
                                    ["_detection/treshold:=7.0"], ["treshold"])
        self.assertEqual(rc, 1, "the contract: exit code 1 for an unknown key")

    def test_behavior_wrong_type(self):
        self.expect_failure("trench_finder_behavior", "bad_behavior_type",
                            ["_detection/threshold:=deep"], ["threshold"])

    def test_behavior_bad_value_in_mission_file_mode(self):
        # The private parameter overrides the mission file's behavior section, and is checked.
        self.expect_failure("trench_finder_behavior", "bad_behavior_mission_dead_band",
                            ["_mission_file:=" + util.mission_path(), "_detection/dead_band:=-1.0"],
                            ["dead_band"])

    def test_behavior_missing_config_file(self):
        missing = os.path.join(tempfile.gettempdir(), "no_such_trench_finder_config.yaml")
        self.expect_failure("trench_finder_behavior", "bad_behavior_config_file",
                            ["_config_file:=" + missing], [missing])

    def test_behavior_missing_mission_file(self):
        missing = os.path.join(tempfile.gettempdir(), "no_such_trench_finder_mission.yaml")
        self.expect_failure("trench_finder_behavior", "bad_behavior_mission_file",
                            ["_mission_file:=" + missing], [missing])

    def test_behavior_zero_checkpoint_interval(self):
        rc, _ = self.expect_failure("trench_finder_behavior", "bad_behavior_checkpoint_interval",
                                    ["_checkpoint_path:=" + os.path.join(tempfile.gettempdir(),
                                                                         "tf_bad_params.ckpt"),
                                     "_checkpoint_interval_s:=0.0"], ["checkpoint_interval_s"])
        self.assertEqual(rc, 1)

    # --- simulator node ---------------------------------------------------------------------
    def test_sim_missing_mission_file(self):
        missing = os.path.join(tempfile.gettempdir(), "no_such_trench_finder_mission.yaml")
        self.expect_failure("trench_finder_sim", "bad_sim_mission_file",
                            ["_mission_file:=" + missing, "_startup_timeout_s:=2.0"], [missing])

    def test_sim_without_mission_file(self):
        self.expect_failure("trench_finder_sim", "bad_sim_no_mission_file",
                            ["_startup_timeout_s:=2.0"], ["mission_file"])

    def test_sim_unknown_mode(self):
        self.expect_failure("trench_finder_sim", "bad_sim_mode",
                            ["_mission_file:=" + util.mission_path(), "_mode:=warp",
                             "_startup_timeout_s:=2.0"], ["mode"])

    def test_sim_bad_override(self):
        self.expect_failure("trench_finder_sim", "bad_sim_override",
                            ["_mission_file:=" + util.mission_path(),
                             "_overrides:=[duration_z=900]", "_startup_timeout_s:=2.0"],
                            ["duration_z"])

    def test_sim_negative_republish(self):
        self.expect_failure("trench_finder_sim", "bad_sim_republish",
                            ["_mission_file:=" + util.mission_path(), "_republish_s:=-1.0",
                             "_startup_timeout_s:=2.0"], ["republish_s"])


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "bad_params", BadParams)
