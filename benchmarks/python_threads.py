#!/usr/bin/env python3
"""Two Python threads planning at once against the same plans one after the other (wall time).

Planning releases the GIL, so on two cores two threads of Kinodynamic A* plans take about half the
wall time of the same plans in sequence. Prints the ratio per round and the best round.

    PYTHONPATH=build/python python3 benchmarks/python_threads.py --source-dir . --rounds 8
"""

import argparse
import pathlib
import threading
import time

import kinonav

QUERIES = [((2.0, 2.0), (8.0, 6.0)), ((2.0, 2.0), (16.0, 12.0)), ((17.0, 2.0), (3.0, 12.0))]


def plan_all(costmap, robot):
    for start, goal in QUERIES:
        kinonav.plan(costmap, robot, start=start, goal=goal, time_limit=10.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--source-dir", type=pathlib.Path, default=pathlib.Path("."))
    parser.add_argument("--rounds", type=int, default=8)
    args = parser.parse_args()
    robot = kinonav.load_robot(str(args.source_dir / "robots" / "jueying_mini.yaml"))
    costmap = kinonav.load_map(str(args.source_dir / "maps" / "polygon_world_20m.yaml")).costmap(robot)
    plan_all(costmap, robot)  # warm-up
    ratios = []
    for r in range(args.rounds):
        t0 = time.perf_counter()
        plan_all(costmap, robot)
        plan_all(costmap, robot)
        sequential = time.perf_counter() - t0
        threads = [threading.Thread(target=plan_all, args=(costmap, robot)) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - t0
        ratios.append(parallel / sequential)
        print(f"round {r}: sequential {sequential:.3f} s, two threads {parallel:.3f} s, ratio {ratios[-1]:.2f}")
    print(f"best ratio {min(ratios):.2f}, median {sorted(ratios)[len(ratios) // 2]:.2f} (ideal 0.5)")


if __name__ == "__main__":
    main()
