// Copyright 2026 trench_finder developers. Apache-2.0.
//
// trench_finder_behavior: the behavior node (include/trench_finder/ros/behavior_node.h).
// A bad parameter stops it at start, naming the parameter, with exit code 1. On shutdown
// (SIGINT) it writes its maps (feature_map.csv, visitation_map.csv) into ~output_dir.
#include <ros/ros.h>

#include <cstdio>
#include <string>
#include <vector>

#include "trench_finder/ros/behavior_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trench_finder_behavior");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  trench_finder::ros1::BehaviorNodeParams params;
  std::vector<std::string> errors;
  if (!trench_finder::ros1::loadBehaviorNodeParams(pnh, &params, &errors)) {
    for (const std::string& e : errors) ROS_FATAL("trench_finder_behavior: %s", e.c_str());
    ROS_FATAL("trench_finder_behavior: %zu parameter error(s); not starting", errors.size());
    return 1;
  }
  trench_finder::ros1::BehaviorNode node(nh, pnh, params);
  ros::spin();
  std::string error;
  if (!node.writeMaps(&error)) {
    std::fprintf(stderr, "trench_finder_behavior: cannot write the maps: %s\n", error.c_str());
    return 2;
  }
  std::fprintf(stderr, "trench_finder_behavior: maps written to %s\n", params.output_dir.c_str());
  return 0;
}
