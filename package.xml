<?xml version="1.0"?>
<package format="3">
  <name>trench_finder</name>
  <version>0.1.0</version>
  <description>
    Adaptive contour detection and following for survey-class AUVs with a single
    downward-looking altimeter: a ROS-free real-time core (grid maps, sensor processing,
    waypoint planner, search patterns, the trench_finder state machine, a layered-control
    arbiter), after Bennett and Leonard, IEEE J. Oceanic Eng., 2000; a simulator; ROS 1 nodes.
  </description>
  <maintainer email="dev@trench-finder.local">trench_finder developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>

  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <test_depend>gtest</test_depend>
</package>
