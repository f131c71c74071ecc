#!/usr/bin/python3
"""rostest (restart_resume.test, restart_fresh.test): the behavior node is killed (SIGKILL)
mid-mission in lockstep and respawned by roslaunch; the simulator sends the step it waits on
again (~republish_s) and the new node rejoins.

restart_resume.test (~expect_resume true): killed after checkpoints were written, the new node
restores the latest one at its first tick (BehaviorState.resumed, its maps as they were: the
visited cells right after the resume >= those at the checkpoint's time), and the mission ends
with a contour coverage within ~coverage_tolerance of the uninterrupted mission (the headless
runner on the same mission, seed and overrides: lockstep equals it byte for byte).

restart_fresh.test (~expect_resume false): killed before the first checkpoint, the new node
starts fresh (never resumed) and the mission still finishes, coverage reported.

The kill time is the test's ~kill_at_s (sim s, fixed in the .test file): the kill is sent when a
behavior_state of that time or later arrives. The figures (coverages, kill time, checkpoint size
and write time) go to $ROS_LOG_DIR/<test name>_figures.json and to the test's output."""

import json
import math
import os
import signal
import struct
import sys
import tempfile
import threading
import time
import xmlrpc.client

import rosgraph
import rospy
import rostest
from rosgraph_msgs.msg import Log

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402
from trench_finder.msg import BehaviorState, SimStatus  # noqa: E402

BEHAVIOR = "/trench_finder_behavior"
SIM = "/trench_finder_sim"
RUN_TIMEOUT_S = 240.0  # wall, for the ROS mission (about 20 s unloaded) and the runner
RESPAWN_TIMEOUT_S = 60.0  # wall, from the kill to the new node's first tick
KILL_LATENESS_S = 60.0  # sim s the node may tick past ~kill_at_s before it dies (a loaded machine)
MIN_CHECKPOINT_VISITED = 20  # visited cells at the checkpoint: a fresh start has about 1


class RawLog:
    """Every message of a topic as its serialized bytes (rospy.AnyMsg, thread-safe): no
    deserialization while the mission runs, so that the test keeps up with the lockstep loop
    (thousands of steps per wall second) and kills the node close to ~kill_at_s."""

    def __init__(self, topic, msg_class, keep=None):
        self.msg_class = msg_class
        self.keep = keep
        self.lock = threading.Lock()
        self.raw = []
        self.count = 0
        self.sub = rospy.Subscriber(topic, rospy.AnyMsg, self._cb, queue_size=100000)

    def _cb(self, m):
        with self.lock:
            self.raw.append(m._buff)
            self.count += 1
            if self.keep is not None and len(self.raw) > self.keep:
                del self.raw[: len(self.raw) - self.keep]

    def n(self):
        with self.lock:
            return self.count

    def last_stamp(self):
        """The header stamp [s] of the last message (std_msgs/Header first: seq, secs, nsecs)."""
        with self.lock:
            if not self.raw:
                return None
            _, secs, nsecs = struct.unpack_from("<III", self.raw[-1], 0)
        return secs + nsecs * 1e-9

    def messages(self, start=0):
        with self.lock:
            raw = self.raw[start:]
        out = []
        for b in raw:
            m = self.msg_class()
            m.deserialize(b)
            out.append(m)
        return out

    def last(self):
        msgs = self.messages(max(0, len(self.raw) - 1))
        return msgs[-1] if msgs else None


def row(m):
    return {"t": m.header.stamp.to_sec(), "visited": m.visited_cells, "features": m.feature_cells,
            "resumed": m.resumed, "resumed_from_s": m.resumed_from_s,
            "written": m.checkpoints_written, "failures": m.checkpoint_failures,
            "state": m.state}


class LogLines:
    """The behavior node's /rosout messages (both runs of it)."""

    def __init__(self, node):
        self.node = node
        self.lock = threading.Lock()
        self.lines = []
        self.sub = rospy.Subscriber("/rosout", Log, self._cb, queue_size=1000)

    def _cb(self, m):
        if m.name == self.node:
            with self.lock:
                self.lines.append((m.level, m.msg))

    def matching(self, text):
        with self.lock:
            return [msg for _, msg in self.lines if text in msg]

    def at_least(self, level):
        with self.lock:
            return [msg for lv, msg in self.lines if lv >= level]


def node_pid(name):
    """The pid of a running node (its XML-RPC getPid), or None."""
    try:
        uri = rosgraph.Master("/test_restart_resume").lookupNode(name)
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/test_restart_resume")
        return pid if code == 1 else None
    except Exception:  # noqa: BLE001 (not registered, or just died)
        return None


class RestartResume(util.KeepOnFailure):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_restart_resume")
        cls.name = rospy.get_param("~name", "restart_resume")
        cls.kill_at_s = float(rospy.get_param("~kill_at_s"))
        cls.expect_resume = bool(rospy.get_param("~expect_resume"))
        cls.tolerance = float(rospy.get_param("~coverage_tolerance", 0.02))
        cls.out = rospy.get_param(SIM + "/output_dir")
        cls.ckpt = rospy.get_param(BEHAVIOR + "/checkpoint_path")
        cls.interval_s = float(rospy.get_param(BEHAVIOR + "/checkpoint_interval_s"))
        cls.duration_s = None
        for o in rospy.get_param(SIM + "/overrides", []):
            if o.startswith("duration_s="):
                cls.duration_s = float(o.split("=", 1)[1])
        cls.states = RawLog("behavior_state", BehaviorState)
        cls.log = LogLines(BEHAVIOR)
        cls.status = RawLog("sim_status", SimStatus, keep=20)
        cls.problem = None
        cls.figures = {"test": cls.name, "kill_at_s": cls.kill_at_s}
        cls.runner_out = None
        cls.failed = False
        try:
            cls.run_mission()
        except AssertionError as e:
            cls.problem = str(e)

    @classmethod
    def run_mission(cls):
        old_pid = util.wall_wait(lambda: node_pid(BEHAVIOR), util.STARTUP_GRACE_S)
        assert old_pid, "the behavior node did not start within %.0f s" % util.STARTUP_GRACE_S
        # Subscribed to the behavior (it advertises at start): the simulator may start now.
        util.wall_wait(lambda: cls.states.sub.get_num_connections() > 0, util.STARTUP_GRACE_S)
        rospy.set_param("/restart_test_ready", True)
        last = util.wall_wait(lambda: (cls.states.last_stamp() or -1.0) >= cls.kill_at_s,
                              RUN_TIMEOUT_S, 0.001)
        assert last, ("no behavior_state at t >= %.1f s within %.0f wall s (last at %s s)"
                      % (cls.kill_at_s, RUN_TIMEOUT_S, cls.states.last_stamp()))
        cls.ckpt_existed = os.path.isfile(cls.ckpt)
        os.kill(old_pid, signal.SIGKILL)
        cls.figures["killed_pid"] = old_pid
        # Everything the old node sent has arrived once its connection is gone.
        util.wall_wait(lambda: cls.states.sub.get_num_connections() == 0, 10.0, 0.01)
        cls.n_old = cls.states.n()
        old_last = row(cls.states.last())
        cls.old_last_t = old_last["t"]
        cls.figures["last_tick_before_kill_s"] = cls.old_last_t
        cls.figures["checkpoints_before_kill"] = old_last["written"]
        assert cls.old_last_t - cls.kill_at_s < KILL_LATENESS_S, (
            "the kill landed at t = %.1f s, not near ~kill_at_s = %.1f s (the test lagged behind "
            "the mission, or subscribed late: the .test's sim starts late for that)"
            % (cls.old_last_t, cls.kill_at_s))
        new_pid = util.wall_wait(lambda: (node_pid(BEHAVIOR) or old_pid) != old_pid and
                                 node_pid(BEHAVIOR), RESPAWN_TIMEOUT_S)
        assert new_pid, "the behavior node was not respawned within %.0f s" % RESPAWN_TIMEOUT_S
        cls.figures["respawned_pid"] = new_pid
        t0 = time.monotonic()
        first_new = util.wall_wait(lambda: cls.states.n() > cls.n_old, RESPAWN_TIMEOUT_S, 0.01)
        assert first_new, ("the respawned behavior node (pid %d) did not tick within %.0f s: the "
                           "simulator's step was not sent again, or the node did not rejoin"
                           % (new_pid, RESPAWN_TIMEOUT_S))
        cls.figures["rejoin_wall_s"] = round(time.monotonic() - t0, 2)
        cls.seen = util.wait_sim_done(
            cls.out, lambda: any(m.finished for m in cls.status.messages()), RUN_TIMEOUT_S)
        assert cls.seen, ("the mission did not finish within %.0f wall s after the restart (last "
                          "sim_status: %s)" % (RUN_TIMEOUT_S, cls.status.last()))
        cls.rows = [row(m) for m in cls.states.messages()]
        metrics_path = os.path.join(cls.out, "metrics.json")
        assert os.path.isfile(metrics_path), "the simulator wrote no metrics.json in " + cls.out
        cls.metrics = util.load_json(metrics_path)
        cls.figures["coverage_restarted"] = cls.metrics.get("contour_coverage")
        cost = cls.log.matching("first checkpoint")
        cls.figures["first_checkpoint_log"] = cost[0] if cost else None
        if cls.expect_resume:
            cls.run_reference()

    @classmethod
    def run_reference(cls):
        cls.runner_out = tempfile.mkdtemp(prefix="trench_finder_restart_runner_")
        cmd = ["rosrun", util.PKG, "trench_finder_mission_runner", "--mission",
               util.mission_path(), "--seed", str(rospy.get_param(SIM + "/seed"))]
        for s in rospy.get_param(SIM + "/overrides", []):
            cmd += ["--set", s]
        cmd += ["--out", cls.runner_out, "--quiet"]
        rc, output = util.run(cmd, RUN_TIMEOUT_S)
        assert rc in (0, 3), "the headless runner failed (exit %s):\n$ %s\n%s" % (
            rc, " ".join(cmd), util.tail(output))
        cls.reference = util.load_json(os.path.join(cls.runner_out, "metrics.json"))
        cls.figures["coverage_uninterrupted"] = cls.reference.get("contour_coverage")

    @classmethod
    def tearDownClass(cls):
        cls.figures["checkpoint_bytes"] = (os.path.getsize(cls.ckpt)
                                           if os.path.isfile(cls.ckpt) else None)
        text = json.dumps(cls.figures, indent=1, sort_keys=True)
        print("%s figures:\n%s" % (cls.name, text))
        log_dir = os.environ.get("ROS_LOG_DIR")
        if log_dir and os.path.isdir(log_dir):
            with open(os.path.join(log_dir, cls.name + "_figures.json"), "w") as f:
                f.write(text + "\n")
        cls.remove_outputs(cls.out, cls.runner_out, os.path.dirname(cls.ckpt))

    def setUp(self):
        self.assertIsNone(self.problem, self.problem)

    def new_rows(self):
        return self.rows[self.n_old:]

    def test_mission_finished_without_a_step_timeout(self):
        final = [m for m in self.status.messages() if m.finished]
        self.assertTrue(final, "no finished sim_status (%s)" % self.seen)
        self.assertEqual(final[-1].step, final[-1].total_steps,
                         "the mission stopped at step %d of %d (a step timeout?)"
                         % (final[-1].step, final[-1].total_steps))
        self.assertFalse(self.metrics.get("interrupted"), "metrics.json: interrupted")
        if self.duration_s is not None:
            self.assertEqual(self.metrics.get("sim_time_s"), self.duration_s)
        self.assertTrue(util.finite(self.metrics.get("contour_coverage")),
                        "metrics.json has no finite contour_coverage: %s"
                        % self.metrics.get("contour_coverage"))

    def test_respawned_node_rejoined_at_the_waiting_step(self):
        new = self.new_rows()
        self.assertTrue(new, "no behavior_state from the respawned node")
        self.assertGreater(new[0]["t"], self.old_last_t - 1e-6,
                           "the respawned node's first tick is before the old node's last")
        self.assertLess(new[0]["t"] - self.old_last_t, 0.5,
                        "the respawned node did not rejoin at the step the simulator waited on")
        self.assertEqual(self.rows[self.n_old - 1]["resumed"], False,
                         "the first node claims to have resumed")

    def test_resumed_or_fresh_as_expected(self):
        new = self.new_rows()
        if self.expect_resume:
            self.assertTrue(self.ckpt_existed, "no checkpoint at %s when the node was killed"
                            % self.ckpt)
            self.assertTrue(new[0]["resumed"], "the respawned node did not resume (first state "
                            "%s; its log: %s)" % (new[0], self.log.at_least(Log.WARN)))
            self.assertTrue(util.wall_wait(lambda: self.log.matching("resumed from " + self.ckpt),
                                           5.0),
                            "no 'resumed from %s' in the behavior's log" % self.ckpt)
        else:
            self.assertFalse(self.ckpt_existed, "a checkpoint existed before the kill at %.1f s "
                             "(the .test's interval is too short for this case)" % self.kill_at_s)
            self.assertEqual(self.rows[self.n_old - 1]["written"], 0)
            self.assertFalse(any(r["resumed"] for r in new), "resumed without a checkpoint")
            self.assertTrue(util.wall_wait(lambda: self.log.matching("a fresh start (" + self.ckpt
                                                                     + ": no checkpoint yet"), 5.0),
                            "no 'a fresh start (PATH: no checkpoint yet' in the behavior's log")
        self.assertFalse(os.path.exists(self.ckpt + ".rejected"),
                         "a checkpoint was set aside: %s" % self.log.at_least(Log.WARN))
        self.assertTrue(any(r["written"] > 0 for r in new),
                        "the respawned node wrote no checkpoint")
        self.assertEqual(max(r["failures"] for r in self.rows), 0, "checkpoint writes failed: %s"
                         % self.log.at_least(Log.ERROR))

    def test_resumed_maps_not_reset(self):
        if not self.expect_resume:
            self.skipTest("a fresh start (restart_fresh.test)")
        new = self.new_rows()
        t_c = new[0]["resumed_from_s"]
        self.figures["resumed_from_s"] = t_c
        self.assertLessEqual(t_c, self.old_last_t, "resumed from a checkpoint after the kill")
        self.assertGreaterEqual(t_c, self.old_last_t - self.interval_s - 0.25,
                                "resumed from %.1f s, not the latest checkpoint before the kill "
                                "(the old node's last tick: %.1f s)" % (t_c, self.old_last_t))
        at_checkpoint = [r for r in self.rows[:self.n_old] if abs(r["t"] - t_c) < 1e-6]
        self.assertTrue(at_checkpoint, "no behavior_state of the checkpoint's time %.3f s" % t_c)
        visited_c = at_checkpoint[-1]["visited"]
        self.figures["visited_at_checkpoint"] = visited_c
        self.figures["visited_after_resume"] = new[0]["visited"]
        self.figures["features_after_resume"] = new[0]["features"]
        self.assertGreaterEqual(visited_c, MIN_CHECKPOINT_VISITED,
                                "a vacuous check: only %d visited cells at the checkpoint" %
                                visited_c)
        self.assertGreaterEqual(new[0]["visited"], visited_c,
                                "the maps were reset: %d visited cells right after the resume, "
                                "%d at the checkpoint" % (new[0]["visited"], visited_c))
        self.assertGreaterEqual(new[0]["features"], at_checkpoint[-1]["features"])

    def test_coverage_close_to_the_uninterrupted_mission(self):
        if not self.expect_resume:
            self.skipTest("a fresh start (restart_fresh.test): no reference")
        a = self.metrics["contour_coverage"]
        b = self.reference["contour_coverage"]
        self.assertGreater(b, 0.0, "the uninterrupted mission covered nothing: a vacuous check")
        self.assertLessEqual(abs(a - b), self.tolerance,
                             "contour coverage %.4f after the restart, %.4f uninterrupted (the "
                             "runner's, %s)" % (a, b, self.runner_out))
        self.assertTrue(math.isfinite(a))


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "restart_resume", RestartResume)
