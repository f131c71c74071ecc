#!/usr/bin/env bash
# docs/RESULTS.md in one command: builds the batch runner in build/default, runs every committed
# sweep (config/sweeps/*.yaml) into out/sweeps, then writes docs/RESULTS.md and its figures
# (docs/results/*.png) from whatever out/sweeps/*.jsonl holds, with scripts/results/make_results.py
# (Python: pandas, matplotlib, jinja2; the claims and their thresholds in config/results/claims.yaml).
#   scripts/make_results.sh [--skip-runs] [--jobs J] [SWEEP.yaml...]
#   --skip-runs   only regenerate the report from the existing out/sweeps/*.jsonl
#   --jobs J      parallel runs per sweep (default: nproc)
#   SWEEP.yaml    run only these sweeps (default: every config/sweeps/*.yaml)
# A sweep that fails is reported and the others still run; the report is written in any case
# (it names the missing sweeps) and the script then exits 1.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
jobs=$(nproc 2>/dev/null || echo 2)
skip_runs=0
sweeps=()
while [ $# -gt 0 ]; do
  case "$1" in
    --skip-runs) skip_runs=1 ;;
    --jobs) jobs=$2; shift ;;
    -h|--help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) sweeps+=("$1") ;;
  esac
  shift
done
if [ ${#sweeps[@]} -eq 0 ]; then
  shopt -s nullglob
  sweeps=(config/sweeps/*.yaml)
  shopt -u nullglob
fi

"$root/scripts/install_deps.sh"
if [ $skip_runs -eq 0 ]; then
  mkdir -p build
  cmake -S . -B build/default -DTRENCH_FINDER_BUILD_ROS=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo >build/default.configure.log 2>&1 ||
    { cat build/default.configure.log; exit 1; }
  t=trench_finder_batch
  cmake --build build/default -j "$jobs" --target "$t" >"build/default.$t-build.log" 2>&1 ||
    { tail -n 100 "build/default.$t-build.log"; echo "make_results: cannot build $t" >&2; exit 1; }
fi

failed=()
mkdir -p out/sweeps
if [ $skip_runs -eq 0 ]; then
  [ ${#sweeps[@]} -eq 0 ] && echo "make_results: no sweep files in config/sweeps/" >&2
  for s in "${sweeps[@]}"; do
    echo "== sweep $s"
    if ! build/default/trench_finder_batch --sweep "$s" --out out/sweeps --jobs "$jobs"; then
      echo "make_results: sweep $s failed" >&2
      failed+=("$s")
    fi
  done
fi

# Debian's python3 (install_deps.sh installs its packages; a pyenv python3 on PATH may lack them).
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" scripts/results/make_results.py --runs out/sweeps --out docs/RESULTS.md --figures docs/results
if [ ${#failed[@]} -gt 0 ]; then
  echo "make_results: failed sweeps: ${failed[*]}" >&2
  exit 1
fi
