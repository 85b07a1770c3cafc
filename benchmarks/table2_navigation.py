#!/usr/bin/env python3
"""Paper Table II (and Fig. 4) in closed loop: runs `kinonav simulate` for every scenario of
benchmarks/table2_navigation.yaml with every front end, collects run.json and prints a Markdown
table (total running time, executed effort J, success, collisions, per-cycle compute p95).

usage: python3 benchmarks/table2_navigation.py [--build build] [--out out/table2] [--spec FILE]
                                               [--pictures DIR]
With --pictures, every run's picture (run.png) is copied to DIR/navigation_<group>-<planner>.png.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

import yaml


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=os.path.join(root, "build"))
    ap.add_argument("--out", default=os.path.join(root, "out", "table2"))
    ap.add_argument("--spec", default=os.path.join(here, "table2_navigation.yaml"))
    ap.add_argument("--pictures", help="copy each run.png here as navigation_<run>.png")
    args = ap.parse_args()
    with open(args.spec) as f:
        spec = yaml.safe_load(f)
    kinonav = os.path.join(args.build, "kinonav")
    if not os.access(kinonav, os.X_OK):
        sys.exit(f"{kinonav}: not built (cmake --build {args.build} --target kinonav_cli)")
    rows = []
    singles = []
    jobs = [(run, planner, rows) for run in spec["runs"] for planner in spec["planners"]]
    # Scenarios run with their own planner only (the unknown- and moving-obstacle cases, the demo).
    jobs += [(run, {"name": None, "label": "scenario's"}, singles) for run in spec.get("single_runs", [])]
    for run, planner, into in jobs:
        name = ''.join(ch for ch in run['group'] if ch.isalnum())
        if planner["name"]:
            name += f"-{planner['name']}"
        out = os.path.join(args.out, name)
        cmd = [kinonav, "simulate", os.path.join(root, run["scenario"]), "--out", out,
               "--frame-period", str(spec.get("frame_period", 0))]
        if planner["name"]:
            cmd += ["--planner", planner["name"]]
        print("$", " ".join(cmd), file=sys.stderr, flush=True)
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode not in (0, 3):
            sys.exit(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr}")
        with open(os.path.join(out, "run.json")) as f:
            j = json.load(f)
        into.append({"group": run["group"], "planner": planner["label"], "run": j, "dir": out})
        if args.pictures:
            os.makedirs(args.pictures, exist_ok=True)
            shutil.copyfile(os.path.join(out, "run.png"), os.path.join(args.pictures, f"navigation_{name}.png"))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump([{"group": r["group"], "planner": r["planner"],
                    **{k: v for k, v in r["run"].items() if k not in ("cycles", "events")}} for r in rows + singles],
                  f, indent=2)
    print(table(rows, spec))
    if singles:
        print()
        print(singleTable(singles))


def table(rows, spec):
    labels = [p["label"] for p in spec["planners"]]
    by = {(r["group"], r["planner"]): r["run"] for r in rows}
    groups = [r["group"] for r in spec["runs"]]
    lines = ["| group | " + " | ".join(f"time [s] {l}" for l in labels) + " | " +
             " | ".join(f"effort J {l}" for l in labels) + " | " +
             " | ".join(f"ok {l}" for l in labels) + " |",
             "|---" * (1 + 3 * len(labels)) + "|"]
    for g in groups:
        cells = []
        for key in ("total_time_s", "effort"):
            for l in labels:
                j = by[(g, l)]
                cells.append(f"{j[key]:.3f}" if j["success"] else f"({j[key]:.3f})")
        for l in labels:
            j = by[(g, l)]
            cells.append("yes" if j["success"] else
                         ("collision" if j["arrived"] else "timeout" if j["timeout"] else "stopped"))
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("| group | planner | length [m] | min clearance [m] | collisions | replans | "
                 "global p95 / max [ms] | local p95 / max [ms] | costmap p95 [ms] | cycle p95 [ms] (period) |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|")
    for g in groups:
        for l in labels:
            j = by[(g, l)]
            t = j["timing"]
            lines.append(
                f"| {g} | {l} | {j['length_m']:.2f} | {j['min_clearance_m']:.3f} | {j['collisions']} | {j['replans']} | "
                f"{1e3 * t['global_s']['p95']:.1f} / {1e3 * t['global_s']['max']:.1f} | "
                f"{1e3 * t['local_s']['p95']:.1f} / {1e3 * t['local_s']['max']:.1f} | "
                f"{1e3 * t['costmap_s']['p95']:.1f} | {1e3 * t['cycle_s']['p95']:.1f} ({1e3 * t['cycle_period_s']:.0f}) |")
    return "\n".join(lines)


def singleTable(rows):
    lines = ["| scenario | planners | result | time [s] | effort J | length [m] | min clearance [m] | collisions | "
             "replans | global p95 [ms] | local p95 [ms] | cycle p95 [ms] (period) |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        j, t = r["run"], r["run"]["timing"]
        ok = "success" if j["success"] else ("collision" if j["arrived"] else "timeout" if j["timeout"] else "stopped")
        lines.append(f"| {r['group']} | {j['global_planner']} + {j['local_planner']} | {ok} | {j['total_time_s']:.1f} | "
                     f"{j['effort']:.2f} | {j['length_m']:.2f} | {j['min_clearance_m']:.3f} | {j['collisions']} | "
                     f"{j['replans']} | {1e3 * t['global_s']['p95']:.1f} | {1e3 * t['local_s']['p95']:.1f} | "
                     f"{1e3 * t['cycle_s']['p95']:.1f} ({1e3 * t['cycle_period_s']:.0f}) |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
