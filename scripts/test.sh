#!/usr/bin/env bash
# Runs every test of trench_finder from a fresh clone on Debian 12:
#  1. installs the packages it needs (scripts/install_deps.sh),
#  2. the default build (core + YAML config loader + tests + benchmarks),
#  3. the firmware build: the core alone with -fno-exceptions -fno-rtti, and its tests,
#  4. an AddressSanitizer + UndefinedBehaviorSanitizer build of the default set,
#  5. the ROS 1 catkin workspace (scripts/build_ros.sh): the nodes, their gtests and the rostests,
#  6. the format check: every tracked C++ file as .clang-format lays it out (one test).
# Build folders: build/default, build/firmware, build/asan, build/ros_ws. Exit code non-zero on
# any failure.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
"$root/scripts/install_deps.sh" ros

total_pass=0
total_fail=0
run_suite() {  # name, build dir, cmake args...
  local name=$1 dir=$2
  shift 2
  echo "=== $name: configure ==="
  cmake -S "$root" -B "$dir" -DTRENCH_FINDER_BUILD_ROS=OFF "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; return 1; }
  echo "=== $name: build ==="
  cmake --build "$dir" -j "$jobs" >"$dir.build.log" 2>&1 || { tail -n 150 "$dir.build.log"; return 1; }
  grep -E 'warning:' "$dir.build.log" | head -n 40 || true
  echo "=== $name: test ==="
  run_ctest "$dir" "$dir.ctest.log" "$jobs"
}

run_ctest() {  # build dir, log, jobs: runs ctest there and adds its counts to the totals
  local dir=$1 log=$2 j=$3 rc=0
  (cd "$dir" && ctest --output-on-failure -j "$j") >"$log" 2>&1 || rc=$?
  cat "$log"
  local line pass fail
  line=$(grep -E '[0-9]+% tests passed, [0-9]+ tests failed out of [0-9]+' "$log" | tail -n 1)
  fail=$(echo "$line" | sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/')
  pass=$(( $(echo "$line" | sed -E 's/.*out of ([0-9]+).*/\1/') - fail ))
  total_pass=$((total_pass + pass))
  total_fail=$((total_fail + fail))
  return $rc
}

run_ros_suite() {
  echo "=== ros: build the catkin workspace (build/ros_ws) ==="
  "$root/scripts/build_ros.sh" >"$root/build/ros_ws.build.log" 2>&1 ||
    { tail -n 150 "$root/build/ros_ws.build.log"; return 1; }
  grep -E 'warning:' "$root/build/ros_ws.build.log" | head -n 40 || true
  echo "=== ros: test (node gtests + rostests) ==="
  export PATH="/usr/bin:$PATH" ROS_HOME="$root/build/ros_home" ROS_LOG_DIR="$root/build/ros_home/log"
  export ROS_HOSTNAME=localhost
  mkdir -p "$ROS_LOG_DIR"
  set +u
  # shellcheck disable=SC1091
  source "$root/build/ros_ws/devel/setup.bash"
  set -u
  # One at a time: each rostest runs a closed loop with its own master.
  run_ctest "$root/build/ros_ws/build" "$root/build/ros_ws.ctest.log" 1
}

run_format_check() {  # every tracked .cc/.h as clang-format lays it out (.clang-format)
  echo "=== format: clang-format --dry-run -Werror ==="
  local files=()
  if git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git -C "$root" ls-files '*.cc' '*.h')
  else
    mapfile -t files < <(cd "$root" && find include src nodes test -name '*.cc' -o -name '*.h')
  fi
  local out rc=0
  out=$(cd "$root" && clang-format --dry-run -Werror "${files[@]}" 2>&1) || rc=$?
  if [ $rc -eq 0 ]; then
    echo "format: ${#files[@]} files clean"
    total_pass=$((total_pass + 1))
  else
    echo "$out" | head -n 60
    echo "format: files above differ from .clang-format's layout (fix: clang-format -i FILE)"
    total_fail=$((total_fail + 1))
    return 1
  fi
}

mkdir -p "$root/build"
status=0
run_format_check || status=1
run_suite "default" "$root/build/default" -DCMAKE_BUILD_TYPE=RelWithDebInfo || status=1
run_suite "firmware (-fno-exceptions -fno-rtti)" "$root/build/firmware" \
  -DCMAKE_BUILD_TYPE=Release -DTRENCH_FINDER_NO_EXCEPTIONS=ON -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF || status=1
# Debug (assertions on) at -O1, as AddressSanitizer's documentation advises: at -O0 Eigen-heavy
# tests ran 10-50x slower (the generated-world tests: > 1000 s at -O0, 76 s at -O1).
run_suite "asan+ubsan" "$root/build/asan" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
  "-DTRENCH_FINDER_SANITIZE=address;undefined" -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF || status=1

run_ros_suite || status=1

echo "test.sh: $total_pass passed, $total_fail failed"
exit $status
