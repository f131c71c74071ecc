#!/usr/bin/python3
"""rostest (closed_loop.test): Mission 1 over ROS, free-running, 900 s of sim time. The behavior
detects the contour, follows it and grows its feature map; the simulator ends the mission, writes
metrics.json (coverage > 0) and its report, and the behavior's maps agree with its last state."""

import os
import sys

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tf_rostest_util as util  # noqa: E402
from trench_finder.msg import BehaviorState, SimStatus  # noqa: E402
from trench_finder.srv import GetBehaviorMaps  # noqa: E402

DURATION_S = 900.0
RUN_TIMEOUT_S = 240.0  # wall: 45 s at 20x, with a wide margin for a loaded machine
MIN_FEATURE_CELLS = 10  # the headless runner maps ~25 cells of the main trench in 900 s


class ClosedLoop(util.KeepOnFailure):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_closed_loop")
        cls.out = rospy.get_param("/trench_finder_sim/output_dir")
        cls.states = util.Recorder("behavior_state", BehaviorState, queue_size=10000)
        cls.status = util.Recorder("sim_status", SimStatus, keep=50, queue_size=10000)
        cls.down = None
        try:
            cls.seen = util.wait_sim_done(
                cls.out, lambda: any(m.finished for m in cls.status.snapshot()), RUN_TIMEOUT_S
            )
        except util.NodesDown as e:
            cls.seen, cls.down = None, str(e)
        cls.maps = None
        cls.maps_error = None
        try:
            rospy.wait_for_service("get_behavior_maps", timeout=10.0)
            cls.maps = rospy.ServiceProxy("get_behavior_maps", GetBehaviorMaps)()
        except Exception as e:  # noqa: BLE001 (ROSException, ServiceException)
            cls.maps_error = e
        cls.failed = False

    @classmethod
    def tearDownClass(cls):
        cls.remove_outputs(cls.out)  # kept for inspection when a test failed

    def setUp(self):
        self.assertIsNone(self.down, self.down)
        self.assertIsNotNone(self.seen, "the simulator did not finish within %.0f wall s "
                             "(last sim_status: %s)" % (RUN_TIMEOUT_S, self.status.last()))

    def test_feature_map_grows(self):
        msgs = self.states.snapshot()
        self.assertTrue(msgs, "no behavior_state received")
        cells = [m.feature_cells for m in msgs]
        self.assertGreaterEqual(max(cells), MIN_FEATURE_CELLS,
                                "feature_cells reached only %d (>= %d expected)"
                                % (max(cells), MIN_FEATURE_CELLS))
        self.assertEqual(cells, sorted(cells), "feature_cells decreased (F only grows)")
        self.assertTrue(any(m.detections for m in msgs), "no FeatureDetection in any state")

    def test_states_visit_follow(self):
        msgs = self.states.snapshot()
        visited = {m.state for m in msgs}
        arrivals = [t for m in msgs for t in m.transitions if "-> follow" in t]
        self.assertIn("follow", visited, "the behavior never was in follow; states seen: %s"
                      % sorted(visited))
        self.assertTrue(arrivals, "no transition '... -> follow' reported")
        self.assertIn("search", visited, "mission 1 searches before it finds the contour")

    def test_metrics_json_has_coverage(self):
        path = os.path.join(self.out, "metrics.json")
        self.assertTrue(os.path.isfile(path), "no metrics.json in %s (%s)" % (self.out, self.seen))
        m = util.load_json(path)
        self.assertGreater(m["contour_coverage"], 0.0, "contour_coverage %s" % m["contour_coverage"])
        self.assertGreaterEqual(m["feature_cells"], MIN_FEATURE_CELLS)
        self.assertFalse(m["grounded"], "the vehicle grounded")
        self.assertAlmostEqual(m["sim_time_s"], DURATION_S, delta=1.0, msg="sim_time_s")
        self.assertTrue(0.0 < m["time_to_first_detection_s"] < DURATION_S,
                        "time_to_first_detection_s %s" % m["time_to_first_detection_s"])
        self.assertTrue(os.path.isfile(os.path.join(self.out, "report.md")), "no report.md")
        self.assertTrue(os.path.isfile(os.path.join(self.out, "feature_map.csv")),
                        "no feature_map.csv")

    def test_final_sim_status(self):
        final = [m for m in self.status.snapshot() if m.finished]
        if not final:
            self.skipTest("the final sim_status came before this test subscribed (%s)" % self.seen)
        f = final[-1]
        self.assertFalse(f.grounded)
        self.assertEqual(f.step, f.total_steps, "finished before the last step without grounding")
        self.assertGreater(f.contour_coverage, 0.0, "final sim_status.contour_coverage")
        m = util.load_json(os.path.join(self.out, "metrics.json"))
        self.assertAlmostEqual(f.contour_coverage, m["contour_coverage"], places=4,
                               msg="final sim_status coverage vs metrics.json")

    def test_service_maps_match_last_state(self):
        self.assertIsNone(self.maps_error, "get_behavior_maps failed: %s" % self.maps_error)
        fm = self.maps.feature_map
        self.assertEqual(len(fm.data), fm.info.width * fm.info.height)
        self.assertEqual(len(self.maps.visit_counts), len(fm.data), "visit_counts size")
        features = sum(1 for v in fm.data if v == 100)
        last = self.states.last()
        self.assertGreaterEqual(features, MIN_FEATURE_CELLS)
        self.assertEqual(features, last.feature_cells,
                         "feature cells in the service's map vs the last behavior_state")
        self.assertEqual(len(self.maps.candidates), last.candidate_count,
                         "candidates in the service reply vs the last behavior_state")
        self.assertEqual(self.maps.state, last.state, "state in the service reply")
        m = util.load_json(os.path.join(self.out, "metrics.json"))
        self.assertEqual(features, m["feature_cells"], "service map vs metrics.json feature_cells")


if __name__ == "__main__":
    rostest.rosrun(util.PKG, "closed_loop", ClosedLoop)
