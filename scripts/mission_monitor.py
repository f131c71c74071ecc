#!/usr/bin/python3
"""Live progress of a trench_finder mission run over ROS.

Subscribes `sim_status` (trench_finder/SimStatus) and `behavior_state` (trench_finder/BehaviorState)
and prints one progress line about once per wall second: on a terminal the line is rewritten in
place, otherwise (log file, pipe) one line is printed every --log-period wall seconds:

  follow   t 0:12:40/0:15:00  x41.8 (avg x39.6)  F 37  C 18  cov 21.4%  nav 0.00 m

state; mission time of total; speed-up = sim s per wall s over the last --window wall seconds
(and overall since the first sim_status); feature cells |F|; candidates |C|; contour coverage
so far; navigation error.

Exits when a sim_status with finished=true arrives, after a final summary line:
  0 the mission finished, 3 it finished grounded, 1 no sim_status for --timeout wall seconds
  (or the master is unreachable that long), 130 interrupted (SIGINT/SIGTERM).
--summary-json FILE writes the final numbers (also on timeout / interrupt, with finished=false).

Usage: rosrun trench_finder mission_monitor.py [--timeout 60] [--summary-json FILE]
"""

import argparse
import collections
import json
import math
import os
import shutil
import signal
import sys
import threading
import time

import rosgraph
import rospy
from trench_finder.msg import BehaviorState, SimStatus

EXIT_OK = 0
EXIT_TIMEOUT = 1
EXIT_GROUNDED = 3
EXIT_INTERRUPTED = 130


def hms(seconds):
    """h:mm:ss of a non-negative number of seconds ("-:--:--" when unknown)."""
    if seconds is None or not math.isfinite(seconds) or seconds < 0:
        return "-:--:--"
    s = int(round(seconds))
    return "%d:%02d:%02d" % (s // 3600, (s // 60) % 60, s % 60)


def fmt_speedup(x):
    if x is None or not math.isfinite(x):
        return "x-"
    return "x%.1f" % x if x < 1000 else "x%.0f" % x


def fmt_coverage(c):
    if c is None or not math.isfinite(c):
        return "-"
    return "%.1f%%" % (100.0 * c)


class Progress:
    """The monitor's state; callbacks run on rospy's threads, the printing on the main thread."""

    def __init__(self, window_s):
        self.lock = threading.Lock()
        self.window_s = window_s
        self.start_wall = time.monotonic()
        # sim_status
        self.status_count = 0
        self.last_status_wall = None
        self.first_wall = None  # wall time of the first sim_status
        self.first_sim = None  # its stamp [s]
        self.last_sim = None
        self.step = 0
        self.first_step = None
        self.total_steps = 0
        self.dt = None  # sim s per step, estimated from the stamps
        self.coverage = None
        self.nav_error = None
        self.rtf = None  # the sim's own real-time factor
        self.lockstep = None
        self.finished = False
        self.grounded = False
        self.finished_wall = None
        self.samples = collections.deque()  # (wall, sim stamp) over the last window
        # behavior_state
        self.state_count = 0
        self.state = ""
        self.feature_cells = None
        self.candidates = None
        self.visited_cells = None
        self.states_visited = []  # in order of first visit

    # --- callbacks --------------------------------------------------------------------------
    def on_status(self, msg):
        now = time.monotonic()
        stamp = msg.header.stamp.to_sec()
        with self.lock:
            self.status_count += 1
            self.last_status_wall = now
            if self.first_wall is None:
                self.first_wall, self.first_sim, self.first_step = now, stamp, msg.step
            elif msg.step > self.first_step and stamp > self.first_sim:
                self.dt = (stamp - self.first_sim) / float(msg.step - self.first_step)
            self.last_sim = stamp
            self.step = msg.step
            self.total_steps = msg.total_steps
            self.coverage = msg.contour_coverage
            self.nav_error = msg.nav_error_m
            self.rtf = msg.real_time_factor
            self.lockstep = msg.lockstep
            self.samples.append((now, stamp))
            while len(self.samples) > 2 and now - self.samples[0][0] > self.window_s:
                self.samples.popleft()
            if msg.finished and not self.finished:
                self.finished = True
                self.grounded = msg.grounded
                self.finished_wall = now

    def on_state(self, msg):
        with self.lock:
            self.state_count += 1
            self.state = msg.state
            self.feature_cells = msg.feature_cells
            self.candidates = msg.candidate_count
            self.visited_cells = msg.visited_cells
            if msg.state and msg.state not in self.states_visited:
                self.states_visited.append(msg.state)

    # --- derived numbers (call with the lock held) ------------------------------------------
    def mission_time(self):
        """Mission time [s] of the last step: step * dt (the stamps' epoch does not matter)."""
        if self.dt is None:
            return None
        return self.step * self.dt

    def total_time(self):
        if self.dt is None or self.total_steps == 0:
            return None
        return self.total_steps * self.dt

    def window_speedup(self):
        if len(self.samples) < 2:
            return None
        (w0, s0), (w1, s1) = self.samples[0], self.samples[-1]
        if w1 - w0 <= 1e-6:
            return None
        return (s1 - s0) / (w1 - w0)

    def overall_speedup(self):
        if self.first_wall is None or self.last_status_wall is None:
            return None
        wall = self.last_status_wall - self.first_wall
        if wall <= 1e-6:
            return self.rtf if self.rtf and math.isfinite(self.rtf) else None
        return (self.last_sim - self.first_sim) / wall

    def wall_time(self):
        """Wall seconds from the first to the last sim_status."""
        if self.first_wall is None:
            return 0.0
        return self.last_status_wall - self.first_wall

    def sim_time(self):
        t = self.mission_time()
        if t is None and self.first_sim is not None:
            t = self.last_sim - self.first_sim
        return t

    # --- output -----------------------------------------------------------------------------
    def line(self):
        with self.lock:
            if self.status_count == 0:
                return "waiting for sim_status ... (%.0f s)" % (time.monotonic() - self.start_wall)
            t, total = self.mission_time(), self.total_time()
            if t is None:
                when = "step %d/%d" % (self.step, self.total_steps)
            else:
                when = "t %s/%s" % (hms(t), hms(total))
            return "%-10s %s  %s (avg %s)  F %s  C %s  cov %s  nav %s" % (
                self.state or "-",
                when,
                fmt_speedup(self.window_speedup()),
                fmt_speedup(self.overall_speedup()),
                "-" if self.feature_cells is None else self.feature_cells,
                "-" if self.candidates is None else self.candidates,
                fmt_coverage(self.coverage),
                "-" if self.nav_error is None else "%.2f m" % self.nav_error,
            )

    def summary(self, exit_code, reason):
        with self.lock:
            speedup = self.overall_speedup()
            return {
                "finished": self.finished,
                "reason": reason,
                "exit_code": exit_code,
                "sim_time_s": self.sim_time(),
                "wall_time_s": self.wall_time(),
                "speedup": speedup,
                "sim_real_time_factor": self.rtf,
                "feature_cells": self.feature_cells,
                "candidates": self.candidates,
                "visited_cells": self.visited_cells,
                "coverage": self.coverage,
                "nav_error_m": self.nav_error,
                "grounded": self.grounded,
                "steps": self.step,
                "total_steps": self.total_steps,
                "lockstep": self.lockstep,
                "last_state": self.state,
                "states_visited": list(self.states_visited),
                "sim_status_messages": self.status_count,
                "behavior_state_messages": self.state_count,
            }


def json_safe(v):
    """NaN / inf are not JSON: write them as null."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


class Printer:
    """One progress line: rewritten with \\r on a TTY, else printed every log_period seconds."""

    def __init__(self, stream, log_period_s):
        self.stream = stream
        self.tty = stream.isatty()
        self.log_period_s = log_period_s
        self.last_print = None
        self.width = 0

    def progress(self, text, now):
        if self.tty:
            cols = shutil.get_terminal_size((100, 24)).columns
            text = text[: max(20, cols - 1)]  # a wrapped line cannot be rewritten with \r
            pad = max(0, self.width - len(text))
            self.stream.write("\r" + text + " " * pad)
            self.width = len(text)
            self.stream.flush()
        elif self.last_print is None or now - self.last_print >= self.log_period_s:
            self.stream.write(text + "\n")
            self.stream.flush()
            self.last_print = now

    def final(self, text):
        if self.tty and self.width:
            self.stream.write("\r" + " " * self.width + "\r")
        self.stream.write(text + "\n")
        self.stream.flush()


def parse_args(argv):
    p = argparse.ArgumentParser(
        prog="mission_monitor.py",
        description="Live progress of a trench_finder mission over ROS (sim_status, behavior_state).",
    )
    p.add_argument(
        "--timeout",
        type=float,
        default=60.0,
        metavar="S",
        help="exit 1 if no sim_status arrives for S wall seconds (default 60; 0 = wait forever)",
    )
    p.add_argument(
        "--summary-json", metavar="FILE", help="write the final numbers to FILE as JSON"
    )
    p.add_argument(
        "--period", type=float, default=1.0, metavar="S", help="progress update period (1 s)"
    )
    p.add_argument(
        "--log-period",
        type=float,
        default=5.0,
        metavar="S",
        help="when stdout is not a terminal: one line every S wall seconds (5 s)",
    )
    p.add_argument(
        "--window", type=float, default=5.0, metavar="S", help="speed-up window (5 wall s)"
    )
    args = p.parse_args(argv)
    if args.timeout < 0 or args.period <= 0 or args.log_period <= 0 or args.window <= 0:
        p.error("--timeout must be >= 0; --period, --log-period and --window > 0")
    return args


def wait_for_master(timeout_s, stop):
    """True once the master answers; False after timeout_s (0: never give up) or on stop."""
    master = rosgraph.Master("/mission_monitor")
    start = time.monotonic()
    while not stop.is_set():
        try:
            master.getPid()
            return True
        except Exception:  # noqa: BLE001 (socket errors of every kind)
            pass
        if timeout_s > 0 and time.monotonic() - start > timeout_s:
            return False
        stop.wait(0.2)
    return False


def main():
    args = parse_args(rospy.myargv(argv=sys.argv)[1:])
    stop = threading.Event()
    interrupted = []

    def on_signal(signum, _frame):
        interrupted.append(signum)
        stop.set()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)

    progress = Progress(args.window)
    printer = Printer(sys.stdout, args.log_period)

    exit_code, reason = None, ""
    if not wait_for_master(args.timeout, stop):
        if interrupted:
            exit_code, reason = EXIT_INTERRUPTED, "interrupted"
        else:
            exit_code, reason = EXIT_TIMEOUT, "no ROS master at %s for %.0f s" % (
                rosgraph.get_master_uri(),
                args.timeout,
            )
    else:
        # Our own signal handlers: rospy's would shut the node down without the summary.
        rospy.init_node("mission_monitor", anonymous=True, disable_signals=True)
        rospy.Subscriber("sim_status", SimStatus, progress.on_status, queue_size=1000)
        rospy.Subscriber("behavior_state", BehaviorState, progress.on_state, queue_size=1000)

    # Wall-clock loop: with /use_sim_time, rospy.sleep would follow the simulator's clock.
    next_print = time.monotonic()
    while exit_code is None:
        now = time.monotonic()
        with progress.lock:
            finished = progress.finished
            grounded = progress.grounded
            last = progress.last_status_wall or progress.start_wall
        if finished:
            # Let the last behavior_state of the run arrive before the summary.
            stop.wait(0.3)
            exit_code = EXIT_GROUNDED if grounded else EXIT_OK
            reason = "grounded" if grounded else "finished"
            break
        if interrupted:
            exit_code, reason = EXIT_INTERRUPTED, "interrupted"
            break
        if args.timeout > 0 and now - last > args.timeout:
            exit_code = EXIT_TIMEOUT
            reason = "no sim_status for %.0f s" % args.timeout
            break
        if rospy.core.is_shutdown():
            exit_code, reason = EXIT_INTERRUPTED, "ROS shutdown"
            break
        if now >= next_print:
            printer.progress(progress.line(), now)
            next_print = now + args.period
        stop.wait(min(0.1, max(0.0, next_print - now)))

    s = progress.summary(exit_code, reason)
    printer.final(
        "%s: %s sim in %s wall (x%s), steps %d/%d, F %s, coverage %s, grounded %s, last state %s"
        % (
            reason,
            hms(s["sim_time_s"]),
            hms(s["wall_time_s"]),
            "-" if s["speedup"] is None else "%.1f" % s["speedup"],
            s["steps"],
            s["total_steps"],
            "-" if s["feature_cells"] is None else s["feature_cells"],
            fmt_coverage(s["coverage"]),
            "yes" if s["grounded"] else "no",
            s["last_state"] or "-",
        )
    )
    if args.summary_json:
        try:
            d = os.path.dirname(os.path.abspath(args.summary_json))
            os.makedirs(d, exist_ok=True)
            with open(args.summary_json, "w") as f:
                json.dump({k: json_safe(v) for k, v in s.items()}, f, indent=2, sort_keys=True)
                f.write("\n")
        except OSError as e:
            sys.stderr.write("mission_monitor: cannot write %s: %s\n" % (args.summary_json, e))
            if exit_code == EXIT_OK:
                exit_code = EXIT_TIMEOUT
    if rospy.core.is_initialized():
        rospy.signal_shutdown("mission_monitor done")
    return exit_code


if __name__ == "__main__":
    sys.exit(main())
