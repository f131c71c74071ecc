"""Helpers shared by the trench_finder rostests (imported from the test scripts' folder)."""

import json
import math
import os
import shutil
import subprocess
import threading
import time
import unittest

import rosgraph
import rospkg
import rospy

PKG = "trench_finder"

# The behavior's states (include/trench_finder/core/trench_finder_state.h, toString).
STATES = {"initialize", "delay", "transit", "survey", "search", "follow", "waypoint", "boundary"}


def pkg_path():
    return rospkg.RosPack().get_path(PKG)


def mission_path(name="mission1.yaml"):
    return os.path.join(pkg_path(), "config", "missions", name)


def wall_wait(predicate, timeout_s, period_s=0.1):
    """Polls predicate() on the WALL clock (rospy.sleep follows /clock under use_sim_time)."""
    deadline = time.monotonic() + timeout_s
    while True:
        v = predicate()
        if v:
            return v
        if time.monotonic() > deadline or rospy.is_shutdown():
            return v
        time.sleep(period_s)


class Recorder:
    """Keeps every message of one topic (or the last `keep`), thread-safe."""

    def __init__(self, topic, msg_type, keep=None, queue_size=1000):
        self.topic = topic
        self.lock = threading.Lock()
        self.msgs = []
        self.count = 0
        self.keep = keep
        self.sub = rospy.Subscriber(topic, msg_type, self._cb, queue_size=queue_size)

    def _cb(self, msg):
        with self.lock:
            self.count += 1
            self.msgs.append(msg)
            if self.keep is not None and len(self.msgs) > self.keep:
                del self.msgs[: len(self.msgs) - self.keep]

    def snapshot(self):
        with self.lock:
            return list(self.msgs)

    def last(self):
        with self.lock:
            return self.msgs[-1] if self.msgs else None

    def n(self):
        with self.lock:
            return self.count


def node_registered(name):
    """True while the master knows the node `name` (e.g. "/trench_finder_sim")."""
    try:
        rosgraph.Master("/tf_rostest").lookupNode(name)
        return True
    except Exception:  # noqa: BLE001 (MasterError when unknown, socket errors)
        return False


NODES = ("/trench_finder_behavior", "/trench_finder_sim")
STARTUP_GRACE_S = 30.0  # wall: a node not registered by then has died at start


def missing_nodes(nodes=NODES):
    return [n for n in nodes if not node_registered(n)]


class NodesDown(Exception):
    """A node of the .test is not running (it died at start: see the rostest log)."""


def wait_sim_done(output_dir, finished_pred, timeout_s, sim_node="/trench_finder_sim"):
    """Waits until the simulator node is done: a finished sim_status was seen (finished_pred())
    or its metrics.json exists and the node has left the master; then until it has left.
    Returns a description of what was seen (for failure messages), or None on timeout.
    Raises NodesDown when a node is not running before the mission ended."""
    metrics = os.path.join(output_dir, "metrics.json")
    start = time.monotonic()

    def done():
        if finished_pred():
            return "finished sim_status"
        if os.path.isfile(metrics) and not node_registered(sim_node):
            return "metrics.json written and the sim node gone"
        if time.monotonic() - start > STARTUP_GRACE_S:
            gone = missing_nodes()
            if gone:
                raise NodesDown("%s not running %.0f s after the start and no metrics.json in %s "
                                "(died at start? see the rostest log)"
                                % (", ".join(gone), STARTUP_GRACE_S, output_dir))
        return None

    seen = wall_wait(done, timeout_s, 0.2)
    if not seen:
        return None
    # The outputs are written before the final status; the node exits right after.
    wall_wait(lambda: not node_registered(sim_node), 30.0, 0.2)
    return seen


def load_json(path):
    with open(path) as f:
        return json.load(f)


def finite(*values):
    return all(isinstance(v, (int, float)) and math.isfinite(v) for v in values)


def run(cmd, timeout_s, env=None):
    """Runs cmd; returns (exit code or None on timeout, combined stdout+stderr text)."""
    try:
        p = subprocess.run(
            cmd,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL,
            timeout=timeout_s,
            env=env,
        )
        return p.returncode, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        out = e.output.decode("utf-8", "replace") if e.output else ""
        return None, out


def tail(text, n=25):
    lines = text.rstrip().splitlines()
    return "\n".join(lines[-n:])


class KeepOnFailure(unittest.TestCase):
    """A test case whose output folders are removed after the class, unless a test failed
    (kept for inspection): setUpClass sets nothing; tearDownClass calls remove_outputs(dirs)."""

    failed = False

    def run(self, result=None):
        result = super().run(result)
        if result is not None and (result.failures or result.errors):
            type(self).failed = True
        return result

    @classmethod
    def remove_outputs(cls, *dirs):
        if cls.failed:
            return
        for d in dirs:
            if d and d.startswith("/") and os.path.isdir(d):
                shutil.rmtree(d, ignore_errors=True)
