<?xml version="1.0"?>
<package format="3">
  <name>trench_finder</name>
  <version>0.1.0</version>
  <description>
    Adaptive contour detection and following for survey-class AUVs with a single
    downward-looking altimeter: a ROS-free real-time core (grid maps, sensor processing,
    waypoint planner, search patterns, the trench_finder state machine, a layered-control
    arbiter), after Bennett and Leonard, IEEE J. Oceanic Eng., 2000; a simulator; a headless
    mission runner; ROS 1 behavior and simulator nodes.
  </description>
  <maintainer email="dev@trench-finder.local">trench_finder developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libopencv-dev</depend>
  <!-- the simulator's bathymetry input (GeoTIFF, ESRI ASCII, netCDF, BAG, ...) -->
  <depend>libgdal-dev</depend>
  <!-- header-only: the mission layer's JSON and the runner executables' arguments -->
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>cli11</build_depend>
  <depend>roscpp</depend>
  <depend>rospy</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>

  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospkg</test_depend>
  <test_depend>rostopic</test_depend>
</package>
