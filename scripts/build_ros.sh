#!/usr/bin/env bash
# Builds trench_finder's catkin workspace, build/ros_ws, from Debian's ROS 1 packages
# (installed when missing). The package folder build/ros_ws/src/trench_finder holds one
# symlink per top-level entry of the repository (all but build/): one symlink to the
# whole repository would make a loop that rostest and rospack trip over.
# Then: source build/ros_ws/devel/setup.bash; rosrun trench_finder trench_finder_sim ...
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/install_deps.sh" ros

ws="$root/build/ros_ws"
pkg="$ws/src/trench_finder"
mkdir -p "$pkg" "$ws/devel/lib/python3/dist-packages"
# Drop links whose target is gone, then link every top-level entry.
find "$pkg" -maxdepth 1 -type l ! -exec test -e {} \; -delete
shopt -s dotglob
for entry in "$root"/*; do
  name=$(basename "$entry")
  case "$name" in build | .git | out) continue ;; esac
  ln -sfn "$entry" "$pkg/$name"
done
shopt -u dotglob

# catkin takes the first python3 on PATH; ROS's Python modules live in /usr/bin/python3's.
export PATH="/usr/bin:$PATH"
cd "$ws"
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRENCH_FINDER_BUILD_TESTS=OFF -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF -j"$jobs" "$@"
