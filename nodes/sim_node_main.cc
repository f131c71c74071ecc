// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_sim: the simulator node (include/trench_finder/ros/sim_node.h).
// Exit code: 0 mission done, 3 grounded, 2 outputs incomplete, 1 error (bad
// parameter or mission file, no behavior node, behavior stopped answering).
#include <ros/ros.h>

#include <string>
#include <vector>

#include "trench_finder/mission/mission_runner.h"
#include "trench_finder/mission/setup_check.h"
#include "trench_finder/ros/sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trench_finder_sim");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  trench_finder::ros1::SimNodeParams params;
  std::vector<std::string> errors;
  if (!trench_finder::ros1::loadSimNodeParams(pnh, &params, &errors)) {
    for (const std::string& e : errors) ROS_FATAL("trench_finder_sim: %s", e.c_str());
    ROS_FATAL("trench_finder_sim: %zu parameter error(s); not starting", errors.size());
    return 1;
  }
  trench_finder::sim::Bathymetry world;
  std::string error;
  if (!trench_finder::mission::loadWorld(params.spec.world, &world, &error)) {
    ROS_FATAL("trench_finder_sim: %s: world: %s", params.spec.source_path.c_str(), error.c_str());
    return 1;
  }
  // The whole-setup checks (mission/setup_check.h), before any node waits on this one.
  const std::vector<std::string> problems = trench_finder::mission::checkSetup(params.spec, world);
  for (const std::string& p : problems) {
    ROS_FATAL("trench_finder_sim: %s: %s", params.spec.source_path.c_str(), p.c_str());
  }
  if (!problems.empty()) return 1;
  trench_finder::ros1::SimNode node(nh, params, world);
  const int rc = node.run();
  ros::shutdown();
  return rc;
}
