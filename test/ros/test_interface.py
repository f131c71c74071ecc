#!/usr/bin/python3
"""rostest (interface.test): every documented topic exists with its documented type and publisher,
the frames are those of the contract (REP 105: map -> odom -> base_link -> altimeter), the values
are finite, and the tf tree is connected (map -> base_link agrees with the ground truth)."""

import math
import os
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PointStamped
from nav_msgs.msg import OccupancyGrid, Odometry, Path
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Range
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402
from trench_finder.msg import BehaviorCommand, BehaviorState, SimStatus  # noqa: E402

BEHAVIOR = "/trench_finder_behavior"
SIM = "/trench_finder_sim"

# topic -> (type, publishing node), from the contract.
PUBLISHED = {
    "/command": ("trench_finder/BehaviorCommand", BEHAVIOR),
    "/behavior_state": ("trench_finder/BehaviorState", BEHAVIOR),
    "/waypoint": ("geometry_msgs/PointStamped", BEHAVIOR),
    "/feature_map": ("nav_msgs/OccupancyGrid", BEHAVIOR),
    "/visited_map": ("nav_msgs/OccupancyGrid", BEHAVIOR),
    "/candidates": ("visualization_msgs/MarkerArray", BEHAVIOR),
    "/track": ("nav_msgs/Path", BEHAVIOR),
    "/clock": ("rosgraph_msgs/Clock", SIM),
    "/altimeter": ("sensor_msgs/Range", SIM),
    "/odom": ("nav_msgs/Odometry", SIM),
    "/ground_truth": ("nav_msgs/Odometry", SIM),
    "/tf": ("tf2_msgs/TFMessage", SIM),
    "/tf_static": ("tf2_msgs/TFMessage", SIM),
    "/sim_status": ("trench_finder/SimStatus", SIM),
}
SUBSCRIBED = {
    BEHAVIOR: ["/odom", "/altimeter"],  # sim_status only in lockstep
    SIM: ["/command", "/behavior_state"],
}
SERVICES = {"/get_behavior_maps": BEHAVIOR}
WINNERS = {"", "trench_finder", "min_altitude", "operating_region", "mission_timer"}
CELL_SIZE_M = 10.0  # config/trench_finder.yaml mission.cell_size_m
ZONE = (200.0, 200.0, 2000.0, 1600.0)  # west, south, east, north (mission.zone)
WAIT_S = 90.0  # wall seconds to collect traffic (the run lasts 900 sim s at 10x)


class Interface(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_interface")
        cls.t0 = time.monotonic()
        R = util.Recorder
        cls.rec = {
            "command": R("command", BehaviorCommand, keep=2000),
            "behavior_state": R("behavior_state", BehaviorState, keep=2000),
            "waypoint": R("waypoint", PointStamped, keep=200),
            "feature_map": R("feature_map", OccupancyGrid, keep=3, queue_size=5),
            "visited_map": R("visited_map", OccupancyGrid, keep=3, queue_size=5),
            "candidates": R("candidates", MarkerArray, keep=20, queue_size=20),
            "track": R("track", Path, keep=3, queue_size=5),
            "odom": R("odom", Odometry, keep=2000),
            "ground_truth": R("ground_truth", Odometry, keep=2000),
            "altimeter": R("altimeter", Range, keep=2000),
            "sim_status": R("sim_status", SimStatus, keep=2000),
            "clock": R("/clock", Clock, keep=100),
        }
        cls.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(60.0))
        cls.tf_listener = tf2_ros.TransformListener(cls.tf_buffer)

        def enough():
            r = cls.rec
            many = all(
                r[k].n() >= 20
                for k in ("command", "behavior_state", "odom", "ground_truth", "altimeter",
                          "sim_status")
            )
            some = all(
                r[k].n() >= 1 for k in ("feature_map", "visited_map", "candidates", "track")
            )
            wants_wp = any(m.has_waypoint for m in r["behavior_state"].snapshot())
            return many and some and (r["waypoint"].n() >= 1 or not wants_wp)

        def enough_or_down():
            if enough():
                return True
            if time.monotonic() - cls.t0 > util.STARTUP_GRACE_S and util.missing_nodes():
                return True  # a node died: fail now, with the names, not after WAIT_S
            return False

        util.wall_wait(enough_or_down, WAIT_S, 0.2)
        cls.down = [] if enough() else util.missing_nodes()
        if cls.down:
            return
        # A little more traffic for the tf buffer, then the tf checks while the sim still runs.
        time.sleep(1.0)
        cls.published = dict(rospy.get_published_topics())
        cls.system_state = rosgraph.Master("/test_interface").getSystemState()
        cls.tf = {}
        for parent, child in (("map", "base_link"), ("map", "altimeter"), ("map", "odom"),
                              ("odom", "base_link"), ("base_link", "altimeter")):
            cls.tf[(parent, child)] = util.wall_wait(
                lambda p=parent, c=child: cls.tf_buffer.can_transform(p, c, rospy.Time(0)), 15.0
            )
        cls.tf_vs_truth = cls._compare_tf_with_ground_truth()

    @classmethod
    def _compare_tf_with_ground_truth(cls):
        """(max position difference [m], samples) between map -> base_link and /ground_truth."""
        worst, n, errors = 0.0, 0, []
        for gt in cls.rec["ground_truth"].snapshot()[-200::20]:
            try:
                t = cls.tf_buffer.lookup_transform("map", "base_link", gt.header.stamp)
            except Exception as e:  # noqa: BLE001 (tf2 extrapolation / lookup errors)
                errors.append(str(e))
                continue
            p, q = gt.pose.pose.position, t.transform.translation
            worst = max(worst, math.hypot(p.x - q.x, p.y - q.y))
            n += 1
        return worst, n, errors[:3]

    def setUp(self):
        self.assertFalse(self.down, "%s not running (died at start? see the rostest log)"
                         % ", ".join(self.down))

    def msgs(self, key):
        m = self.rec[key].snapshot()
        self.assertTrue(m, "no message on '%s' within %.0f wall s" % (key, WAIT_S))
        return m

    # --- graph ------------------------------------------------------------------------------
    def test_topics_have_documented_types(self):
        problems = []
        for topic, (typ, _) in sorted(PUBLISHED.items()):
            got = self.published.get(topic)
            if got is None:
                problems.append("%s: not published (expected %s)" % (topic, typ))
            elif got != typ:
                problems.append("%s: type %s, expected %s" % (topic, got, typ))
        self.assertFalse(problems, "\n".join(problems))

    def test_topics_come_from_documented_nodes(self):
        pubs, subs, srvs = self.system_state
        pubs, subs, srvs = dict(pubs), dict(subs), dict(srvs)
        problems = []
        for topic, (_, node) in sorted(PUBLISHED.items()):
            if node not in pubs.get(topic, []):
                problems.append("%s not published by %s (publishers: %s)"
                                % (topic, node, pubs.get(topic, [])))
        for node, topics in sorted(SUBSCRIBED.items()):
            for topic in topics:
                if node not in subs.get(topic, []):
                    problems.append("%s does not subscribe %s (subscribers: %s)"
                                    % (node, topic, subs.get(topic, [])))
        for srv, node in SERVICES.items():
            if node not in srvs.get(srv, []):
                problems.append("service %s not provided by %s (providers: %s)"
                                % (srv, node, srvs.get(srv, [])))
        self.assertFalse(problems, "\n".join(problems))

    # --- simulator outputs ------------------------------------------------------------------
    def test_odom_is_odom_to_base_link_and_finite(self):
        msgs = self.msgs("odom")
        bad_frames = {(m.header.frame_id, m.child_frame_id) for m in msgs} - {("odom", "base_link")}
        self.assertFalse(bad_frames, "odom (frame, child) must be (odom, base_link), got %s"
                         % sorted(bad_frames))
        self._check_odometry(msgs, "odom")

    def test_ground_truth_is_map_to_base_link_and_finite(self):
        msgs = self.msgs("ground_truth")
        bad_frames = {(m.header.frame_id, m.child_frame_id) for m in msgs} - {("map", "base_link")}
        self.assertFalse(bad_frames, "ground_truth (frame, child) must be (map, base_link), got %s"
                         % sorted(bad_frames))
        self._check_odometry(msgs, "ground_truth")

    def _check_odometry(self, msgs, topic):
        for m in msgs:
            p, q = m.pose.pose.position, m.pose.pose.orientation
            self.assertTrue(util.finite(p.x, p.y, p.z, q.x, q.y, q.z, q.w),
                            "%s: non-finite pose %s" % (topic, m.pose.pose))
            self.assertAlmostEqual(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w, 1.0, places=3,
                                   msg="%s: orientation not a unit quaternion" % topic)
            self.assertGreater(m.header.stamp.to_sec(), 0.0, "%s: stamp 0 (not sim time?)" % topic)
        stamps = [m.header.stamp.to_sec() for m in msgs]
        self.assertEqual(stamps, sorted(stamps), "%s: stamps go backwards" % topic)
        # The start is [800 N, 700 E] and 900 s at <= 5 m/s stays inside the operating box.
        x0, y0 = msgs[0].pose.pose.position.x, msgs[0].pose.pose.position.y
        self.assertTrue(ZONE[0] - 200 <= x0 <= ZONE[2] + 200 and ZONE[1] - 200 <= y0 <= ZONE[3] + 200,
                        "%s: first position (%.1f E, %.1f N) outside the operating box" % (topic, x0, y0))

    def test_altimeter_frame_and_range(self):
        msgs = self.msgs("altimeter")
        frames = {m.header.frame_id for m in msgs}
        self.assertEqual(frames, {"altimeter"}, "altimeter frame_id must be 'altimeter'")
        nan = [m for m in msgs if math.isnan(m.range)]
        self.assertFalse(nan, "%d altimeter ranges are NaN (no return must be +inf)" % len(nan))
        ok = [m for m in msgs if math.isfinite(m.range)]
        self.assertGreater(len(ok), len(msgs) // 2,
                           "only %d of %d altimeter ranges finite" % (len(ok), len(msgs)))
        for m in ok:
            self.assertTrue(util.finite(m.min_range, m.max_range) and m.min_range < m.max_range,
                            "altimeter min/max range %s/%s" % (m.min_range, m.max_range))
            self.assertTrue(m.min_range <= m.range <= m.max_range,
                            "altimeter range %.3f outside [%.3f, %.3f]"
                            % (m.range, m.min_range, m.max_range))
            self.assertLess(m.range, 50.0, "altitude %.1f m in a < 15 m deep basin" % m.range)

    def test_sim_status_progresses(self):
        msgs = self.msgs("sim_status")
        steps = [m.step for m in msgs]
        self.assertEqual(steps, sorted(steps), "sim_status.step goes backwards")
        self.assertEqual(len(set(steps)), len(steps), "sim_status.step repeats")
        totals = {m.total_steps for m in msgs}
        self.assertEqual(len(totals), 1, "total_steps changes: %s" % sorted(totals))
        self.assertGreater(totals.pop(), steps[-1] - 1)
        for m in msgs:
            self.assertFalse(m.lockstep, "sim_status.lockstep true in free_run mode")
            self.assertTrue(util.finite(m.contour_coverage, m.nav_error_m, m.real_time_factor))
            self.assertTrue(0.0 <= m.contour_coverage <= 1.0, "coverage %s" % m.contour_coverage)
            self.assertGreaterEqual(m.nav_error_m, 0.0)

    def test_clock_advances(self):
        msgs = self.msgs("clock")
        t = [m.clock.to_sec() for m in msgs]
        self.assertGreater(t[-1], t[0], "/clock does not advance")
        self.assertEqual(t, sorted(t), "/clock goes backwards")

    # --- behavior outputs -------------------------------------------------------------------
    def test_command_fields_finite(self):
        for m in self.msgs("command"):
            self.assertTrue(util.finite(m.heading_rad, m.speed_mps, m.depth_m),
                            "command not finite: heading %s speed %s depth %s"
                            % (m.heading_rad, m.speed_mps, m.depth_m))
            self.assertEqual(m.header.frame_id, "odom", "command frame_id (the heading's frame)")
            self.assertTrue(0.0 <= m.speed_mps <= 5.0, "command speed %.3f m/s" % m.speed_mps)
            self.assertTrue(0.0 <= m.depth_m <= 100.0, "command depth %.3f m" % m.depth_m)
            self.assertIn(m.behavior, WINNERS, "unknown winning behavior")

    def test_behavior_state_is_a_known_state(self):
        msgs = self.msgs("behavior_state")
        for m in msgs:
            self.assertTrue(m.state, "behavior_state.state is empty")
            self.assertIn(m.state, util.STATES)
            self.assertEqual(m.header.frame_id, "odom", "behavior_state frame_id")
            if m.has_waypoint:
                w = m.waypoint
                self.assertTrue(util.finite(w.x, w.y, w.z), "non-finite waypoint")
        self.assertEqual(msgs[-1].search_mode, "spiral", "mission1 searches with a spiral")
        # mission1 selects the paper's planner: the predictive tracker's fields stay empty.
        self.assertFalse(any(m.tracker_enabled or m.tracking for m in msgs), "tracker status")
        self.assertEqual(msgs[-1].tracker_last_end, "", "tracker_last_end without the tracker")

    def test_maps_are_odom_grids_of_the_zone(self):
        for key in ("feature_map", "visited_map"):
            m = self.msgs(key)[-1]
            i = m.info
            self.assertEqual(m.header.frame_id, "odom", "%s frame_id" % key)
            self.assertEqual(len(m.data), i.width * i.height, "%s: data size vs width*height" % key)
            self.assertAlmostEqual(i.resolution, CELL_SIZE_M, places=4, msg="%s resolution" % key)
            self.assertEqual((i.width, i.height),
                             (round((ZONE[2] - ZONE[0]) / CELL_SIZE_M),
                              round((ZONE[3] - ZONE[1]) / CELL_SIZE_M)),
                             "%s size (the search zone at 10 m cells)" % key)
            self.assertAlmostEqual(i.origin.position.x, ZONE[0], places=3, msg="%s origin x" % key)
            self.assertAlmostEqual(i.origin.position.y, ZONE[1], places=3, msg="%s origin y" % key)
            values = set(m.data)
            self.assertTrue(values <= set(range(-1, 101)), "%s values %s" % (key, sorted(values)))
        fm = self.msgs("feature_map")[-1]
        self.assertTrue(set(fm.data) <= {-1, 0, 100},
                        "feature_map values must be 100 / 0 / -1, got %s" % sorted(set(fm.data)))

    def test_track_candidates_waypoint_in_odom(self):
        path = self.msgs("track")[-1]
        self.assertEqual(path.header.frame_id, "odom", "track frame_id")
        self.assertTrue(path.poses, "the track is empty")
        self.assertTrue({p.header.frame_id for p in path.poses} <= {"odom", ""},
                        "track poses not in odom")
        for ma in self.msgs("candidates"):
            for mk in ma.markers:
                if mk.action in (mk.DELETE, mk.DELETEALL):
                    continue
                self.assertEqual(mk.header.frame_id, "odom", "candidate marker frame_id")
        if any(m.has_waypoint for m in self.rec["behavior_state"].snapshot()):
            wp = self.msgs("waypoint")
            self.assertEqual({m.header.frame_id for m in wp}, {"odom"}, "waypoint frame_id")
            for m in wp:
                self.assertTrue(util.finite(m.point.x, m.point.y, m.point.z))

    # --- tf ---------------------------------------------------------------------------------
    def test_tf_tree_connected(self):
        missing = ["%s -> %s" % k for k, ok in sorted(self.tf.items()) if not ok]
        self.assertFalse(missing, "tf2 cannot transform: %s; frames known:\n%s"
                         % (", ".join(missing), self.tf_buffer.all_frames_as_string()))

    def test_tf_map_to_base_link_matches_ground_truth(self):
        worst, n, errors = self.tf_vs_truth
        self.assertGreater(n, 0, "no map -> base_link lookup at a ground_truth stamp worked: %s"
                           % errors)
        self.assertLess(worst, 0.1, "map -> base_link differs from ground_truth by %.3f m" % worst)


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "interface", Interface)
