#!/usr/bin/env bash
# The main job: runs a simulated mission headless and writes its report.
#   scripts/run_mission.sh [MISSION.yaml] [runner options...]
# Default: config/missions/mission1.yaml (the paper's Mission 1 on the bundled basin).
# Installs what it needs (Debian 12), builds the mission runner in build/default, runs it and
# leaves everything in out/<mission name>/ (report.md, figures, CSV, GeoJSON, metrics.json).
# Runner options: --seed N, --set key.path=value (repeatable), --out DIR, --quiet; see --help.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# The mission file is the first argument unless it is an option (`run_mission.sh --seed 2`).
mission=$root/config/missions/mission1.yaml
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then
  mission=$1
  shift
fi
jobs=$(nproc 2>/dev/null || echo 2)

"$root/scripts/install_deps.sh"
mkdir -p "$root/build"
cmake -S "$root" -B "$root/build/default" -DTRENCH_FINDER_BUILD_ROS=OFF \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$root/build/default.configure.log" 2>&1 ||
  { cat "$root/build/default.configure.log"; exit 1; }
cmake --build "$root/build/default" -j "$jobs" --target trench_finder_mission_runner \
  >"$root/build/default.runner-build.log" 2>&1 ||
  { tail -n 100 "$root/build/default.runner-build.log"; exit 1; }

name=$(basename "$mission" .yaml)
out="$root/out/$name"
has_out=0
for a in "$@"; do [ "$a" = "--out" ] && has_out=1; done
if [ $has_out -eq 1 ]; then
  exec "$root/build/default/trench_finder_mission_runner" --mission "$mission" "$@"
fi
"$root/build/default/trench_finder_mission_runner" --mission "$mission" --out "$out" "$@"
echo "report: ${out#"$root"/}/report.md"
