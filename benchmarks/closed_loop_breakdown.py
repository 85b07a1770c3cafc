#!/usr/bin/env python3
"""Where the time of a closed-loop run goes: reads run.json and run.csv of `kinonav simulate --out DIR`
and prints, per run, the time spent at each speed, turning, near obstacles, after replans and
stopped, and the time lost against walking the executed path at max_vel_x, attributed to one cause
per instant.

usage: python3 benchmarks/closed_loop_breakdown.py DIR [DIR ...] [--near 0.4] [--after-replan 2.0]

Lost time at an instant is dt * (1 - v / v_max) (v the planar speed); it adds up to
T - length / v_max. Each instant is charged to the first cause that holds, in this order:
  stopped       speed < 0.05 m/s and |yaw rate| < 0.05 rad/s (standing)
  turning       |yaw rate| >= 0.2 rad/s
  near          footprint clearance to the true world < --near m (run.json cycles' clearance_m)
  after replan  within --after-replan s after a global plan was adopted (not the first)
  ramps         the first and the last v_max / a_max + 1 s of the run (start-up, final approach)
  open          everything else: slow walking in open space
"""
import argparse
import bisect
import csv
import json
import os
import statistics
import sys

import yaml

SPEED_BANDS = [0.05, 0.3, 0.5, 0.7]  # [m/s] edges: stopped | slow | ... | at the limit


def load(run_dir):
    with open(os.path.join(run_dir, "run.json")) as f:
        j = json.load(f)
    rows = []
    with open(os.path.join(run_dir, "run.csv")) as f:
        for r in csv.DictReader(f):
            rows.append({k: float(v) for k, v in r.items()})
    robot_file = j["robot_file"]
    if not os.path.isabs(robot_file):
        for base in (os.path.dirname(os.path.abspath(j["scenario"])), os.getcwd()):
            if os.path.exists(os.path.join(base, robot_file)):
                robot_file = os.path.join(base, robot_file)
                break
    with open(robot_file) as f:
        robot = yaml.safe_load(f)
    return j, rows, robot


def breakdown(run_dir, near=0.4, after_replan=2.0):
    j, rows, robot = load(run_dir)
    vmax, amax = robot["max_vel_x"], robot["acc_lim_x"]
    total = j["total_time_s"]
    cycles = j.get("cycles", [])
    cycle_t = [c["t"] for c in cycles]
    clearance = [c.get("clearance_m") for c in cycles]
    replans = [e["t"] for e in j["events"] if e["kind"] == "replan"][1:]
    ramp = vmax / amax + 1.0
    lost = {k: 0.0 for k in ("stopped", "turning", "near", "after replan", "ramps", "open")}
    bands = [0.0] * (len(SPEED_BANDS) + 1)
    time_turning = time_near = time_after = time_stopped = 0.0
    length = 0.0
    for a, b in zip(rows, rows[1:]):
        if a["t"] >= total - 1e-9:
            break
        dt = b["t"] - a["t"]
        v = (a["vx"] ** 2 + a["vy"] ** 2) ** 0.5
        w = abs(a["wz"])
        length += ((b["x"] - a["x"]) ** 2 + (b["y"] - a["y"]) ** 2) ** 0.5
        bands[bisect.bisect_right(SPEED_BANDS, v)] += dt
        k = bisect.bisect_right(cycle_t, a["t"] + 1e-9) - 1
        c = clearance[k] if 0 <= k < len(clearance) else None
        is_near = c is not None and c < near
        i = bisect.bisect_right(replans, a["t"] + 1e-9) - 1
        is_after = i >= 0 and a["t"] - replans[i] < after_replan
        stopped = v < 0.05 and w < 0.05
        turning = w >= 0.2
        time_stopped += dt * stopped
        time_turning += dt * turning
        time_near += dt * is_near
        time_after += dt * is_after
        loss = dt * max(0.0, 1.0 - v / vmax)
        if stopped:
            lost["stopped"] += loss
        elif turning:
            lost["turning"] += loss
        elif is_near:
            lost["near"] += loss
        elif is_after:
            lost["after replan"] += loss
        elif a["t"] < ramp or a["t"] > total - ramp:
            lost["ramps"] += loss
        else:
            lost["open"] += loss
    band_speeds = [c["band_speed"] for c in cycles if c.get("commanding")]
    plans = j.get("plans", [])
    return {
        "run": os.path.basename(os.path.normpath(run_dir)),
        "arrived": j["arrived"],
        "collisions": j["collisions"],
        "time": total,
        "length": length,
        "ideal": length / vmax + vmax / amax,
        "plan": plans[0]["duration_s"] if plans else float("nan"),
        "plan_length": plans[0]["length_m"] if plans else float("nan"),
        "bands": bands,
        "stopped": time_stopped,
        "turning": time_turning,
        "near": time_near,
        "after": time_after,
        "lost": lost,
        "band_speed": statistics.median(band_speeds) if band_speeds else float("nan"),
        "replans": len(replans),
        "no_progress": sum(1 for e in j["events"] if e["kind"] == "no_progress"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="output directories of kinonav simulate")
    ap.add_argument("--near", type=float, default=0.4, help="clearance below which the robot is near obstacles [m]")
    ap.add_argument("--after-replan", type=float, default=2.0, help="seconds after a replan that count as 'after' it")
    args = ap.parse_args()
    results = [breakdown(d, args.near, args.after_replan) for d in args.runs]
    edges = ["<0.05"] + [f"{a}-{b}" for a, b in zip(SPEED_BANDS, SPEED_BANDS[1:])] + [f">={SPEED_BANDS[-1]}"]
    print("Time [s] at each planar speed [m/s], and in each situation (overlapping):\n")
    print("| run | time | length [m] | first plan [s] (its length [m]) | " + " | ".join(edges) +
          " | turning | near | after replan | replans | no progress | band speed median [m/s] |")
    print("|---" * (9 + len(edges)) + "|")
    for r in results:
        print(f"| {r['run']} | {r['time']:.1f}{'' if r['arrived'] else ' (not arrived)'} | {r['length']:.1f} | "
              f"{r['plan']:.1f} ({r['plan_length']:.1f}) | " + " | ".join(f"{b:.1f}" for b in r["bands"]) +
              f" | {r['turning']:.1f} | {r['near']:.1f} | {r['after']:.1f} | {r['replans']} | {r['no_progress']} | "
              f"{r['band_speed']:.2f} |")
    keys = list(results[0]["lost"].keys())
    print("\nTime lost [s] against walking the executed path at max_vel_x (one cause per instant), and "
          "time / (length / v_max + v_max / a_max):\n")
    print("| run | time | length / v_max + v_max / a_max | ratio | lost | " + " | ".join(keys) + " |")
    print("|---" * (5 + len(keys)) + "|")
    for r in results:
        total = sum(r["lost"].values())
        print(f"| {r['run']} | {r['time']:.1f} | {r['ideal']:.1f} | {r['time'] / r['ideal']:.2f} | {total:.1f} | " +
              " | ".join(f"{r['lost'][k]:.1f}" for k in keys) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
