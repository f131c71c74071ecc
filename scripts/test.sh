#!/usr/bin/env bash
# Runs every test of trench_finder from a fresh clone on Debian 12:
#  1. installs the packages it needs (scripts/install_deps.sh),
#  2. the format check: every tracked C++ file as .clang-format lays it out (one test),
#  3. the duplicate-code check: no block of 10 or more lines repeated in src/
#     (scripts/check_duplicates.py; one test),
#  4. the default build (core + YAML config loader + tests + benchmarks),
#  5. the clang-tidy check: .clang-tidy's checks, every warning an error, over every translation
#     unit of src/ and nodes/ in build/default's compile_commands.json (src/ros, which only the
#     catkin workspace compiles, in step 10; not test/ and benchmarks/: too slow for CI on 2
#     cores; one test; TIDY_FILES=REGEX narrows it),
#  6. the firmware build: the core alone with -fno-exceptions -fno-rtti, and its tests,
#  7. an AddressSanitizer + UndefinedBehaviorSanitizer build of the default set,
#  8. a ThreadSanitizer build of the batch runner (trench_finder_batch, the eval and mission
#     libraries) and of the tests that run threads (ctest label "threads"), and those tests,
#  9. the libFuzzer targets of test/fuzz (scripts/fuzz.sh, clang, ASan + UBSan): each for
#     FUZZ_SECONDS (30 s) from its corpus; one test per target (docs/FUZZING.md),
# 10. the ROS 1 catkin workspace (scripts/build_ros.sh): the nodes, clang-tidy over src/ros (one
#     test), their gtests and the rostests.
# Builds 4, 6, 7 and 8 treat every compiler warning as an error (-DTRENCH_FINDER_WERROR=ON).
# Build folders: build/default, build/firmware, build/asan, build/tsan, build/fuzz, build/ros_ws. Exit code
# non-zero on any failure; the last line is "test.sh: N passed, N failed".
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

run_ctest() {  # build dir, log, jobs, ctest args...: runs ctest there, adds its counts to the totals
  local dir=$1 log=$2 j=$3 rc=0
  shift 3
  (cd "$dir" && ctest --output-on-failure -j "$j" "$@") >"$log" 2>&1 || rc=$?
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
  # src/ros compiles only here: its clang-tidy check runs on this build's compile commands.
  run_tidy_check "$root/build/ros_ws/build" "/src/trench_finder/src/ros/" \
    'include/trench_finder/(core|config|sim|mission|eval|ros)/' || status=1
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

run_duplicate_check() {  # no block of >= 10 significant lines twice in src/
  echo "=== duplicates: scripts/check_duplicates.py src (blocks of >= 10 lines) ==="
  local out rc=0
  out=$(/usr/bin/python3 "$root/scripts/check_duplicates.py" --root "$root" src 2>&1) || rc=$?
  echo "$out" | head -n 80
  if [ $rc -eq 0 ]; then
    total_pass=$((total_pass + 1))
  else
    echo "duplicates: the blocks above are repeated (fix: move the block into one function both" \
      "places call; a pair that must stay goes in scripts/check_duplicates.allow with the reason)"
    total_fail=$((total_fail + 1))
    return 1
  fi
}

# build dir [path regex [header regex]]: clang-tidy (.clang-tidy, warnings are errors) on the
# translation units of the build's compile_commands.json whose paths match (default
# "^ROOT/(src|nodes)/"; TIDY_FILES, a regex on the paths below the root, narrows it, e.g. to one
# file); the header regex replaces .clang-tidy's HeaderFilterRegex (the catkin workspace: our
# headers, not the message headers catkin generates into devel/include/trench_finder/).
run_tidy_check() {
  local dir=$1 log=$1.clang-tidy.log rc=0
  local files=${2:-^$root/${TIDY_FILES:-(src|nodes)/}} headers=${3:-}
  echo "=== clang-tidy: $files ($dir/compile_commands.json) ==="
  if [ ! -f "$dir/compile_commands.json" ]; then
    echo "clang-tidy: no $dir/compile_commands.json (the build failed to configure)"
    total_fail=$((total_fail + 1))
    return 1
  fi
  local args=(-p "$dir" -j "$jobs" -quiet)
  [ -n "$headers" ] && args+=("-header-filter=$headers")
  local start=$SECONDS
  # run-clang-tidy colours its output whatever the terminal: the colours are taken out.
  run-clang-tidy "${args[@]}" "$files" 2>&1 | sed 's/\x1b\[[0-9;]*m//g' >"$log" ||
    rc=$?
  local n
  n=$(grep -c '^clang-tidy' "$log" || true)
  if [ $rc -eq 0 ] && ! grep -qE '(warning|error): ' "$log"; then
    echo "clang-tidy: $n translation units clean ($((SECONDS - start)) s)"
    total_pass=$((total_pass + 1))
  else
    grep -E -A 3 '(warning|error): ' "$log" | head -n 120
    echo "clang-tidy: the findings above fail the check, full log $log (fix the code; where a" \
      "finding is wrong, NOLINT(check-name) on that line with the reason; one file:" \
      "clang-tidy -p $dir FILE)"
    total_fail=$((total_fail + 1))
    return 1
  fi
}

run_tsan_suite() {  # ThreadSanitizer: the batch runner and the tests labelled "threads" only
  local dir=$root/build/tsan
  echo "=== tsan: configure ==="
  cmake -S "$root" -B "$dir" -DTRENCH_FINDER_BUILD_ROS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTRENCH_FINDER_SANITIZE=thread -DTRENCH_FINDER_WERROR=ON -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF \
    >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; total_fail=$((total_fail + 1)); return 1; }
  echo "=== tsan: build trench_finder_batch and the threads tests ==="
  local targets
  targets=$(sed -nE 's/^ *set\(TF_THREAD_TESTS (.*)\)$/\1/p' "$root/CMakeLists.txt")
  # shellcheck disable=SC2086
  cmake --build "$dir" -j "$jobs" --target trench_finder_batch $targets >"$dir.build.log" 2>&1 ||
    { tail -n 150 "$dir.build.log"; total_fail=$((total_fail + 1)); return 1; }
  echo "=== tsan: test (ctest -L threads) ==="
  TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" run_ctest "$dir" "$dir.ctest.log" "$jobs" -L threads
}

run_fuzz() {  # scripts/fuzz.sh: each libFuzzer target FUZZ_SECONDS (30 s); one test per target
  local out rc=0 line
  out=$("$root/scripts/fuzz.sh" 2>&1) || rc=$?
  echo "$out"
  line=$(echo "$out" | grep -E '^fuzz: [0-9]+ passed, [0-9]+ failed$' | tail -n 1 || true)
  if [ -z "$line" ]; then
    total_fail=$((total_fail + 1))
    return 1
  fi
  total_pass=$((total_pass + $(echo "$line" | sed -E 's/^fuzz: ([0-9]+) passed.*/\1/')))
  total_fail=$((total_fail + $(echo "$line" | sed -E 's/.* ([0-9]+) failed$/\1/')))
  return $rc
}

mkdir -p "$root/build"
status=0
run_format_check || status=1
run_duplicate_check || status=1
run_suite "default" "$root/build/default" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRENCH_FINDER_WERROR=ON ||
  status=1
run_tidy_check "$root/build/default" || status=1
run_suite "firmware (-fno-exceptions -fno-rtti)" "$root/build/firmware" -DCMAKE_BUILD_TYPE=Release \
  -DTRENCH_FINDER_NO_EXCEPTIONS=ON -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF -DTRENCH_FINDER_WERROR=ON ||
  status=1
# Debug (assertions on) at -O1, as AddressSanitizer's documentation advises: at -O0 Eigen-heavy
# tests ran 10-50x slower (the generated-world tests: > 1000 s at -O0, 76 s at -O1).
run_suite "asan+ubsan" "$root/build/asan" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g -O1" \
  "-DTRENCH_FINDER_SANITIZE=address;undefined" -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF \
  -DTRENCH_FINDER_WERROR=ON || status=1
run_tsan_suite || status=1
run_fuzz || status=1

run_ros_suite || status=1

echo "test.sh: $total_pass passed, $total_fail failed"
exit $status
