#!/usr/bin/env python3
"""The closed loop's compute per local cycle: reads run.json of `kinonav simulate --out DIR` and
prints one markdown row per run with the median and p95 of the loop thread's CPU time for the whole
cycle, the costmap update (lidar scan integrated, costmap computed from the previous one) and the
TEB local stage, the global planner's time per replan, and the wall-time p95 of the cycle (which
also counts other processes on a shared machine).

usage: python3 benchmarks/loop_compute.py DIR [DIR ...]

Percentiles are nearest-rank, as run.json's own summaries: the smallest value with at least that
share of the cycles at or below it.
"""
import json
import math
import os
import sys


def rank(values, q):
    if not values:
        return float("nan")
    s = sorted(values)
    return s[max(math.ceil(q * len(s)), 1) - 1]


def row(run_dir):
    with open(os.path.join(run_dir, "run.json")) as f:
        run = json.load(f)
    cycles = run["cycles"]
    for key in ("cycle_cpu_s", "costmap_cpu_s", "local_cpu_s"):
        if any(key not in c for c in cycles):
            sys.exit(f"{run_dir}/run.json: cycles without field '{key}' (a run of an older kinonav)")
    cycle = [c["cycle_cpu_s"] * 1e3 for c in cycles]
    costmap = [c["costmap_cpu_s"] * 1e3 for c in cycles]
    local = [c["local_cpu_s"] * 1e3 for c in cycles]
    replans = [c["global_cpu_s"] * 1e3 for c in cycles if c["replanned"]]
    wall_p95 = run["timing"]["cycle_s"]["p95"] * 1e3
    name = os.path.basename(os.path.normpath(run_dir))
    return (f"| {name} | {len(cycles)} | {rank(cycle, 0.5):.2f} | **{rank(cycle, 0.95):.2f}** | "
            f"{rank(costmap, 0.5):.2f} | {rank(costmap, 0.95):.2f} | {rank(local, 0.5):.2f} | {rank(local, 0.95):.2f} | "
            f"{len(replans)} x {rank(replans, 0.5):.1f} | {wall_p95:.1f} | {run['total_time_s']:.1f} | "
            f"{run['collisions']} |")


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    print("| run | cycles | cycle median | cycle p95 | costmap median | costmap p95 | TEB median | TEB p95 | "
          "global plans x median | cycle p95 wall | time [s] | collisions |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for d in argv:
        if not os.path.isfile(os.path.join(d, "run.json")):
            print(f"{d}: no run.json", file=sys.stderr)
            return 2
        print(row(d))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
