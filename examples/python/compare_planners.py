#!/usr/bin/env python3
"""Compare two registry planners over seeded random queries on a map: success, duration, length, time.

    PYTHONPATH=build/python python3 examples/python/compare_planners.py --out compare.png
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kinonav  # noqa: E402


def random_queries(costmap, grid, count, seed, clearance=0.6, min_distance=8.0):
    """Start/goal pairs in free space (distance field >= clearance), at least min_distance apart."""
    rng = np.random.default_rng(seed)
    xmin, xmax, ymin, ymax = grid.extent
    queries = []
    while len(queries) < count:
        candidates = rng.uniform([xmin, ymin], [xmax, ymax], size=(256, 2))
        free = candidates[costmap.distance(candidates) >= clearance]
        for a, b in zip(free[0::2], free[1::2]):
            if np.linalg.norm(a - b) >= min_distance and len(queries) < count:
                queries.append((tuple(a), tuple(b)))
    return queries


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default=kinonav.data_path("maps", "polygon_world_30m.yaml"))
    ap.add_argument("--robot", default=kinonav.data_path("robots", "jueying_mini.yaml"))
    ap.add_argument("--planners", default="kinodynamic_astar,grid_astar")
    ap.add_argument("--queries", type=int, default=10)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=5.0)
    ap.add_argument("--out", default="compare.png")
    args = ap.parse_args()

    grid = kinonav.load_map(args.map)
    robot = kinonav.load_robot(args.robot)
    costmap = grid.costmap(robot)
    planners = args.planners.split(",")
    queries = random_queries(costmap, grid, args.queries, args.seed)
    metrics = {p: {"duration_s": [], "length_m": [], "planning_time_s": [], "solved": 0} for p in planners}
    for start, goal in queries:
        for name in planners:
            try:
                report = kinonav.plan(costmap, robot, start=start, goal=goal, planner=name,
                                      time_limit=args.time_limit).report
            except kinonav.NoSolutionError:
                continue
            if report["status"] != "exact":
                continue
            m = metrics[name]
            m["solved"] += 1
            for key in ("duration_s", "length_m", "planning_time_s"):
                m[key].append(report[key])

    print(f"{len(queries)} queries (seed {args.seed}) on {grid.source}")
    print(f"{'planner':24s} {'solved':>7s} {'duration s':>11s} {'length m':>9s} {'time ms':>8s}  (medians)")
    for name, m in metrics.items():
        print(f"{name:24s} {m['solved']:4d}/{len(queries):<2d} {np.median(m['duration_s']):11.1f} "
              f"{np.median(m['length_m']):9.1f} {1e3 * np.median(m['planning_time_s']):8.0f}")

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.5))
    for ax, key, label in zip(axes, ("duration_s", "length_m", "planning_time_s"),
                              ("trajectory duration [s]", "path length [m]", "planning time [s]")):
        ax.boxplot([metrics[p][key] for p in planners], labels=planners)
        ax.set(title=label)
        ax.grid(alpha=0.3)
    axes[2].set_yscale("log")
    fig.suptitle(f"{len(queries)} seeded queries (seed {args.seed}) on {grid.source.split('/')[-1]}: "
                 + ", ".join(f"{p} solved {metrics[p]['solved']}" for p in planners))
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
