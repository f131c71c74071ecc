#!/usr/bin/python3
"""rostest (input_rejection.test): bad sensor messages are rejected and counted by reason, and
nothing they carry reaches the maps; the node keeps running."""

import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Range

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402
from trench_finder.msg import BehaviorState  # noqa: E402


def odom(stamp, frame="odom", x=500.0):
    m = Odometry()
    m.header.stamp = stamp
    m.header.frame_id = frame
    m.child_frame_id = "base_link"
    m.pose.pose.position.x = x
    m.pose.pose.position.y = 800.0
    m.pose.pose.position.z = -1.0
    m.pose.pose.orientation.w = 1.0
    m.twist.twist.linear.x = 1.0
    return m


def altimeter(stamp, frame="altimeter", rng=6.0):
    m = Range()
    m.header.stamp = stamp
    m.header.frame_id = frame
    m.radiation_type = Range.ULTRASOUND
    m.max_range = 50.0
    m.range = rng
    return m


class MapsOnShutdownMixin:
    def test_sigint_writes_the_maps(self):
        out = tempfile.mkdtemp(prefix="trench_finder_sigint_")
        cmd = ["rosrun", util.PKG, "trench_finder_behavior", "__name:=sigint_behavior",
               "_output_dir:=" + out]
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                start_new_session=True)
        try:
            up = util.wall_wait(lambda: util.node_registered("/sigint_behavior"), 20.0)
            if not up:
                os.killpg(proc.pid, signal.SIGKILL)
                early, _ = proc.communicate(timeout=10)
                self.fail("the second behavior node did not register (exit %s): %s"
                          % (proc.returncode, early.decode(errors="replace")[-2000:]))
            # rosrun runs the node as its child: signal the whole process group, as a terminal
            # would on Ctrl-C.
            os.killpg(proc.pid, signal.SIGINT)
            output, _ = proc.communicate(timeout=20)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
        text = output.decode(errors="replace")
        self.assertEqual(proc.returncode, 0, text[-2000:])
        # The map CSVs (the headless runner's format); the figures come from the simulator
        # node's or the headless runner's outputs (the behavior links no plotting code).
        for name in ("feature_map.csv", "visitation_map.csv"):
            self.assertTrue(os.path.isfile(os.path.join(out, name)), "%s not written: %s"
                            % (name, text[-2000:]))
        with open(os.path.join(out, "feature_map.csv")) as f:
            self.assertTrue(f.readline().startswith("# rows=140 cols=180"))
        shutil.rmtree(out, ignore_errors=True)


class InputRejection(MapsOnShutdownMixin, unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_input_rejection")
        cls.state = util.Recorder("behavior_state", BehaviorState, keep=5)
        cls.odom_pub = rospy.Publisher("odom", Odometry, queue_size=100)
        cls.alt_pub = rospy.Publisher("altimeter", Range, queue_size=100)
        connected = util.wall_wait(lambda: cls.odom_pub.get_num_connections() > 0
                                   and cls.alt_pub.get_num_connections() > 0
                                   and cls.state.n() > 0, 20.0)
        assert connected, "the behavior node did not connect within 20 s"
        now = rospy.Time.now()
        sent = [
            (cls.odom_pub, odom(now - rospy.Duration(30.0))),           # stale (30 s old)
            (cls.odom_pub, odom(now)),                                  # accepted
            (cls.odom_pub, odom(now - rospy.Duration(0.5))),            # out of order
            (cls.odom_pub, odom(now + rospy.Duration(0.1), "map")),      # wrong frame
            (cls.odom_pub, odom(now + rospy.Duration(0.2), x=math.nan)),  # not finite
            (cls.alt_pub, altimeter(now, rng=math.nan)),                 # not finite
            (cls.alt_pub, altimeter(now, "base_link")),                  # wrong frame
            (cls.alt_pub, altimeter(now - rospy.Duration(30.0))),        # stale
        ]
        for pub, msg in sent:
            pub.publish(msg)
            time.sleep(0.05)
        cls.final = util.wall_wait(lambda: cls._settled(), 10.0)

    @classmethod
    def _settled(cls):
        s = cls.state.last()
        if s is None:
            return None
        total = (s.rejected_stale + s.rejected_out_of_order + s.rejected_wrong_frame
                 + s.rejected_not_finite + s.accepted_samples)
        return s if total >= 8 else None

    def setUp(self):
        self.assertIsNotNone(self.final, "behavior_state never counted all 8 messages: %s"
                             % self.state.last())

    def test_each_reason_counted(self):
        s = self.final
        self.assertEqual(s.rejected_stale, 2)
        self.assertEqual(s.rejected_out_of_order, 1)
        self.assertEqual(s.rejected_wrong_frame, 2)
        self.assertEqual(s.rejected_not_finite, 2)
        self.assertEqual(s.accepted_samples, 1)

    def test_nothing_rejected_reaches_the_maps(self):
        # One accepted navigation message and no accepted altimeter sample: nothing sensed.
        self.assertEqual(self.final.visited_cells, 0)
        self.assertEqual(self.final.feature_cells, 0)

    def test_node_still_running(self):
        self.assertTrue(util.node_registered("/trench_finder_behavior"))
        n = self.state.n()
        time.sleep(0.5)
        self.assertGreater(self.state.n(), n, "behavior_state stopped after the bad input")


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "input_rejection", InputRejection)
