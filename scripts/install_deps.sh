#!/usr/bin/env bash
# Installs the Debian 12 packages trench_finder needs, when they are missing.
# Usage: scripts/install_deps.sh [core|all|ros]
#   core: compiler, CMake, Eigen (the firmware build of the core)
#   all:  + yaml-cpp, nlohmann-json, CLI11, GoogleTest, Google Benchmark, OpenCV, GDAL (the
#         simulator's bathymetry input), Dask distributed for scripts/dask_sweep.py and its test,
#         pandas, matplotlib, jinja2 and PyYAML for the sweep analysis (scripts/results/,
#         docs/RESULTS.md), clang-format and clang-tidy for the format and clang-tidy checks
#         of scripts/test.sh, clang and libclang-rt-14-dev (libFuzzer) for scripts/fuzz.sh
#         (default; everything but ROS)
#   ros:  + Debian's ROS 1 packages for the catkin workspace, the nodes and rostest
set -euo pipefail

set_name=${1:-all}
pkgs=(build-essential cmake libeigen3-dev)
if [ "$set_name" != core ]; then
  pkgs+=(libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libgtest-dev libbenchmark-dev
    libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libgdal-dev
    python3-distributed python3-pandas python3-matplotlib python3-jinja2 python3-yaml clang-format
    clang-tidy clang libclang-rt-14-dev)
fi
if [ "$set_name" = ros ]; then
  pkgs+=(catkin ros-message-generation ros-message-runtime libroscpp-dev python3-rospy
    libstd-msgs-dev ros-std-msgs python3-std-msgs libgeometry-msgs-dev ros-geometry-msgs
    python3-geometry-msgs libsensor-msgs-dev ros-sensor-msgs python3-sensor-msgs
    libnav-msgs-dev ros-nav-msgs python3-nav-msgs libvisualization-msgs-dev ros-visualization-msgs
    python3-visualization-msgs libros-rosgraph-msgs-dev libtf2-ros-dev python3-tf2-ros
    librostest-dev python3-rostest rosbash python3-rostopic python3-rosnode python3-rospkg)
fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install_deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 || { echo "install_deps: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  SUDO=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
