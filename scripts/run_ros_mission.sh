#!/usr/bin/env bash
# Runs a simulated mission end to end over ROS 1, with rosrun only (no roslaunch):
# a private roscore on a free port, the behavior node, the simulator node and the live monitor.
#   scripts/run_ros_mission.sh [--mission FILE] [--mode lockstep|free_run] [--speedup X]
#                              [--seed N] [--out DIR] [--set key.path=value]... [--rebuild]
# Defaults: config/missions/mission1.yaml, lockstep, speedup 10 (free_run only; 0 = as fast as
# possible), the mission file's seed, out/<mission name>_ros. Relative paths are taken against the
# repository root (a --mission that exists relative to the current directory is taken from there).
# --set is the headless runner's --set (mission keys, e.g. duration_s=900); it is passed to both
# nodes' ~overrides.
# Builds the ROS workspace (scripts/build_ros.sh) if it is missing. Per-process logs go to
# <out>/ros_logs/, ROS's own logs to build/ros_logs. Exit status: the simulator's (0 ok, 3 grounded,
# 1 error); 2 bad usage; 4 the workspace or the master did not come up.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
usage() { sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }

mission=config/missions/mission1.yaml
mode=lockstep
speedup=10
seed=
out=
rebuild=0
sets=()
while [ $# -gt 0 ]; do
  case $1 in
    --mission) mission=${2:?--mission needs a file}; shift 2 ;;
    --mode) mode=${2:?--mode needs lockstep or free_run}; shift 2 ;;
    --speedup) speedup=${2:?--speedup needs a number}; shift 2 ;;
    --seed) seed=${2:?--seed needs an integer}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --set) sets+=("${2:?--set needs key=value}"); shift 2 ;;
    --rebuild) rebuild=1; shift ;;
    -h | --help) usage; exit 0 ;;
    *) echo "run_ros_mission.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
case $mode in lockstep | free_run) ;; *) echo "--mode must be lockstep or free_run" >&2; exit 2 ;; esac
[[ $speedup =~ ^[0-9]+([.][0-9]*)?$ ]] || { echo "--speedup must be a number >= 0" >&2; exit 2; }
[[ $speedup == *.* ]] || speedup=$speedup.0 # a ROS double parameter, not an int
[ -z "$seed" ] || [[ $seed =~ ^[0-9]+$ ]] || { echo "--seed must be an integer" >&2; exit 2; }
for s in "${sets[@]+"${sets[@]}"}"; do
  [[ $s == ?*=* ]] || { echo "--set '$s' is not key=value" >&2; exit 2; }
done

abspath() { # $1 relative to the repo root unless absolute
  case $1 in /*) printf '%s\n' "$1" ;; *) printf '%s\n' "$root/$1" ;; esac
}
if [[ $mission != /* && -f $mission ]]; then mission=$(cd "$(dirname "$mission")" && pwd)/$(basename "$mission"); fi
mission=$(abspath "$mission")
[ -f "$mission" ] || { echo "run_ros_mission.sh: no mission file $mission" >&2; exit 2; }
name=$(basename "$mission" .yaml)
out=$(abspath "${out:-out/${name}_ros}")
logs=$out/ros_logs
mkdir -p "$logs"

# --- workspace -----------------------------------------------------------------------------------
ws=$root/build/ros_ws
if [ $rebuild -eq 1 ] || [ ! -x "$ws/devel/lib/trench_finder/trench_finder_sim" ] ||
  [ ! -x "$ws/devel/lib/trench_finder/trench_finder_behavior" ]; then
  echo "building the ROS workspace (scripts/build_ros.sh) ..."
  "$root/scripts/build_ros.sh" || { echo "run_ros_mission.sh: scripts/build_ros.sh failed" >&2; exit 4; }
fi
export PATH=/usr/bin:$PATH # ROS's Python is /usr/bin/python3 (not a pyenv one first on PATH)
set +u
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
export ROS_HOME=$root/build/ros_home
export ROS_LOG_DIR=$root/build/ros_logs
export ROS_HOSTNAME=localhost
unset ROS_IP
mkdir -p "$ROS_HOME" "$ROS_LOG_DIR"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://localhost:$port

# --- processes: every one we start is recorded, and stopped by its PID ---------------------------
pids=() # in start order
names=()
set -m # own process groups: a Ctrl-C reaches this script, which stops the nodes in order

stop_pid() { # $1 pid, $2 name, $3 grace seconds: SIGINT, then SIGKILL
  local pid=$1 what=$2 grace=$3 i
  kill -0 "$pid" 2>/dev/null || return 0
  kill -INT "$pid" 2>/dev/null || true
  for ((i = 0; i < grace * 10; i++)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then
    echo "run_ros_mission.sh: $what (pid $pid) ignored SIGINT for ${grace} s: SIGKILL" >&2
    kill -KILL "$pid" 2>/dev/null || true
  fi
  wait "$pid" 2>/dev/null || true
}

cleaned=0
cleanup() {
  [ $cleaned -eq 0 ] || return 0
  cleaned=1
  local i what pid children=()
  # The simulator first (interrupted, it still writes the mission so far, asking the behavior
  # for its maps), then the monitor (it has seen the last status), the behavior (it writes its
  # maps on SIGINT), roscore last, then whatever roscore left of its children (rosmaster, rosout).
  for what in sim monitor behavior roscore; do
    for ((i = 0; i < ${#pids[@]}; i++)); do
      [ "${names[$i]}" = "$what" ] || continue
      pid=${pids[$i]}
      if [ "$what" = roscore ]; then
        mapfile -t children < <(pgrep -P "$pid" 2>/dev/null || true)
      fi
      stop_pid "$pid" "$what" 10
    done
  done
  for pid in "${children[@]+"${children[@]}"}"; do stop_pid "$pid" "roscore child" 5; done
}
# shellcheck disable=SC2317 # called by the trap
on_signal() {
  echo "run_ros_mission.sh: interrupted, stopping the nodes" >&2
  cleanup
  exit 130
}
trap cleanup EXIT
trap on_signal INT TERM

start() { # $1 name, then the command; stdout+stderr to $logs/<name>.log
  local what=$1
  shift
  "$@" >"$logs/$what.log" 2>&1 </dev/null &
  pids+=($!)
  names+=("$what")
}

start roscore roscore -p "$port"
for ((i = 0; ; i++)); do
  if rosparam list >/dev/null 2>&1; then break; fi
  if ! kill -0 "${pids[0]}" 2>/dev/null || [ $i -ge 300 ]; then
    echo "run_ros_mission.sh: roscore on port $port did not come up; $logs/roscore.log:" >&2
    tail -n 20 "$logs/roscore.log" >&2
    exit 4
  fi
  sleep 0.1
done
rosparam set /use_sim_time true

lockstep=false
[ "$mode" = lockstep ] && lockstep=true
behavior_args=(_mission_file:="$mission" _lockstep:="$lockstep" _output_dir:="$out/behavior")
sim_args=(_mission_file:="$mission" _mode:="$mode" _speedup:="$speedup" _output_dir:="$out")
[ -z "$seed" ] || sim_args+=(_seed:="$seed")
if [ ${#sets[@]} -gt 0 ]; then
  # Both nodes read the mission file with the same overrides (the duration is also the
  # behavior's mission timer, as in the headless runner).
  yaml="["
  for s in "${sets[@]}"; do yaml+="'${s//\'/\'\'}', "; done # YAML single quotes: ' is ''
  sim_args+=(_overrides:="${yaml%, }]")
  behavior_args+=(_overrides:="${yaml%, }]")
fi

echo "mission $mission ($mode$([ "$mode" = free_run ] && echo ", speedup $speedup")), master $ROS_MASTER_URI"
echo "output $out, logs $logs"
start behavior rosrun trench_finder trench_finder_behavior "${behavior_args[@]}"
start sim rosrun trench_finder trench_finder_sim "${sim_args[@]}"
sim_pid=${pids[-1]}
# The monitor writes to the terminal (its line is rewritten there); a summary goes to the logs.
"$root/scripts/mission_monitor.py" --timeout 120 --summary-json "$logs/monitor_summary.json" \
  </dev/null &
pids+=($!)
names+=(monitor)
monitor_pid=$!

sim_rc=0
wait "$sim_pid" || sim_rc=$?
# The monitor exits on the sim's final status; give it a moment to print its summary.
for ((i = 0; i < 50; i++)); do kill -0 "$monitor_pid" 2>/dev/null || break; sleep 0.1; done
cleanup

echo "simulator exit status: $sim_rc ($(case $sim_rc in 0) echo ok ;; 3) echo grounded ;; *) echo "error, see $logs/sim.log" ;; esac))"
if [ -f "$out/report.md" ]; then
  echo "report: $out/report.md"
else
  echo "no report was written ($out/report.md); see $logs/sim.log" >&2
  tail -n 20 "$logs/sim.log" >&2 || true
fi
exit "$sim_rc"
