#!/usr/bin/env bash
# Builds the libFuzzer targets of test/fuzz (docs/FUZZING.md) with clang in build/fuzz and runs
# each for a fixed budget; one test per target.
#
#   scripts/fuzz.sh [TARGET...]     # default: every target (config_loader mission_loader
#                                   # sweep_loader bathymetry sensor_stream)
#
# Environment: FUZZ_SECONDS (per target, default 30), FUZZ_RUNS (also stop after this many
# executions; default none), FUZZ_TIMEOUT (seconds one input may take, default 10: longer is
# a hang), FUZZ_JOBS (build jobs, default nproc), FUZZ_BUILD_DIR (default build/fuzz),
# FUZZ_SEED (libFuzzer's -seed, default 1: the same inputs in the same order on every run, so
# that a failure found by CI is found again by the same command; set another for a long run).
#
# Each target starts from its seeds (test/fuzz/corpus/<target>) and the working corpus the
# earlier runs grew (<build>/corpus/<target>); YAML targets use test/fuzz/yaml.dict. A target
# fails on a crash, a sanitizer report (AddressSanitizer, UndefinedBehaviorSanitizer: every
# report aborts), a violated property (test/fuzz/*_fuzz.cc: "fuzz property violated"), a hang
# (FUZZ_TIMEOUT) or running out of memory (2 GB); the input is saved in
# <build>/artifacts/<target>/ and the line to reproduce it is printed. One summary line per
# target with its executions, then "fuzz: N passed, N failed"; exit code non-zero on any
# failure.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build/fuzz}
seconds=${FUZZ_SECONDS:-30}
timeout_s=${FUZZ_TIMEOUT:-10}
jobs=${FUZZ_JOBS:-$(nproc 2>/dev/null || echo 2)}
all_targets=(config_loader mission_loader sweep_loader bathymetry sensor_stream)
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=("${all_targets[@]}")

pass=0
fail=0
start=$SECONDS
mkdir -p "$build"
echo "=== fuzz: configure and build ($build, clang++) ==="
if ! cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTRENCH_FINDER_FUZZ=ON "-DTRENCH_FINDER_SANITIZE=address;undefined" \
  -DTRENCH_FINDER_BUILD_ROS=OFF -DTRENCH_FINDER_BUILD_TESTS=OFF \
  -DTRENCH_FINDER_BUILD_BENCHMARKS=OFF >"$build.configure.log" 2>&1; then
  cat "$build.configure.log"
  echo "fuzz: 0 passed, ${#targets[@]} failed"
  exit 1
fi
build_targets=()
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
if ! cmake --build "$build" -j "$jobs" --target "${build_targets[@]}" >"$build.build.log" 2>&1; then
  tail -n 80 "$build.build.log"
  echo "fuzz: 0 passed, ${#targets[@]} failed"
  exit 1
fi
echo "fuzz: built in $((SECONDS - start)) s"

for t in "${targets[@]}"; do
  bin=$build/fuzz_$t
  seeds=$root/test/fuzz/corpus/$t
  work=$build/corpus/$t
  artifacts=$build/artifacts/$t
  log=$build/$t.fuzz.log
  mkdir -p "$work" "$artifacts"
  args=(-max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb=2048 -seed="${FUZZ_SEED:-1}"
    -print_final_stats=1 -artifact_prefix="$artifacts/")
  [ -n "${FUZZ_RUNS:-}" ] && args+=(-runs="$FUZZ_RUNS")
  case $t in
    config_loader | mission_loader | sweep_loader | bathymetry)
      args+=(-dict="$root/test/fuzz/yaml.dict") ;;
  esac
  t0=$SECONDS
  rc=0
  # The scratch files of the targets go to a folder of their own, removed after.
  scratch=$(mktemp -d "${TMPDIR:-/tmp}/tf_fuzz.XXXXXX")
  (cd "$artifacts" && TMPDIR=$scratch "$bin" "${args[@]}" "$work" "$seeds") >"$log" 2>&1 || rc=$?
  rm -rf "$scratch"
  execs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+).*/\1/p' "$log" | tail -n 1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -n 1 | sed 's/cov: //')
  if [ $rc -eq 0 ] && ! grep -qE '(ERROR: (libFuzzer|AddressSanitizer|UndefinedBehaviorSanitizer|LeakSanitizer))|runtime error:|fuzz property violated' "$log"; then
    echo "fuzz: $t: ok, ${execs:-?} executions in $((SECONDS - t0)) s (coverage ${cov:-?} edges)"
    pass=$((pass + 1))
  else
    grep -E -B 2 -A 30 '(ERROR: |runtime error:|fuzz property violated)' "$log" | head -n 60
    artifact=$(sed -nE 's/.*Test unit written to (.*)$/\1/p' "$log" | tail -n 1)
    echo "fuzz: $t: FAILED (rc $rc) after ${execs:-?} executions, log $log"
    [ -n "$artifact" ] && echo "fuzz: $t: reproduce with: $bin $artifact"
    fail=$((fail + 1))
  fi
done

echo "fuzz: total $((SECONDS - start)) s"
echo "fuzz: $pass passed, $fail failed"
[ $fail -eq 0 ]
