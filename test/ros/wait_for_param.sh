#!/usr/bin/env bash
# launch-prefix for a node of a rostest: waits until the parameter $1 is set (by the test, once
# it is subscribed) or $2 wall seconds have passed, then runs the node (the remaining
# arguments). restart_resume.test and restart_fresh.test start the simulator so, since the
# lockstep mission runs at thousands of steps per wall second and the test must see it from
# its start.
set -u
param=$1 timeout_s=$2
shift 2
end=$((SECONDS + timeout_s))
until rosparam get "$param" >/dev/null 2>&1; do
  if [ "$SECONDS" -ge "$end" ]; then
    echo "wait_for_param: $param not set within ${timeout_s} s; starting $1 anyway" >&2
    break
  fi
  sleep 0.2
done
exec "$@"
