#!/usr/bin/env python3
"""The front end's hard constraints side by side, as `kinonav plan` runs them: random start / goal
pairs 10-30 m apart (random yaws, both at least 0.6 m from the map's occupied and unknown cells) on
the shared willow, warehouse and depot maps, each planned with --hard-constraint inscribed (the
paper's), circumscribed and footprint. Prints, per map and constraint: solved, plans whose
footprint touches an obstacle at its planned yaw (min_clearance_m <= 0), median clearance,
median duration ratio to inscribed over the pairs all three solved, and median / p95 planning
time (wall: compare ratios on a loaded machine).

usage: python3 benchmarks/plan_hard_constraint.py [--pairs 12] [--seed 7] [--kinonav build/kinonav]
"""
import argparse
import json
import os
import random
import subprocess

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
MAPS = os.path.join(HERE, "..", "..", "shared", "maps", "ros")
CONSTRAINTS = ["inscribed", "circumscribed", "footprint"]


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields, i = [], 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n":
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    width, height = int(fields[1]), int(fields[2])
    return np.frombuffer(data[i + 1:i + 1 + width * height], dtype=np.uint8).reshape(height, width)


def pairs(map_yaml, count, rng):
    meta = yaml.safe_load(open(map_yaml))
    image = read_pgm(os.path.join(os.path.dirname(map_yaml), meta["image"]))
    res, (ox, oy) = meta["resolution"], meta["origin"][:2]
    height, width = image.shape
    free = image > 250  # map_server's free cells (occupied and unknown are darker)
    r = int(round(0.6 / res))

    def clear(cx, cy):
        return r <= cx < width - r and r <= cy < height - r and free[cy - r:cy + r + 1, cx - r:cx + r + 1].all()

    def world(c):
        return ox + (c[0] + 0.5) * res, oy + (height - 1 - c[1] + 0.5) * res

    found = []
    while len(found) < count:
        a = (rng.randrange(width), rng.randrange(height))
        b = (rng.randrange(width), rng.randrange(height))
        if not (clear(*a) and clear(*b)):
            continue
        pa, pb = world(a), world(b)
        if not 10.0 <= np.hypot(pa[0] - pb[0], pa[1] - pb[1]) <= 30.0:
            continue
        found.append((pa + (rng.uniform(-np.pi, np.pi),), pb + (rng.uniform(-np.pi, np.pi),)))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=12)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--kinonav", default=os.path.join(HERE, "..", "build", "kinonav"))
    args = ap.parse_args()
    rng = random.Random(args.seed)
    robot = os.path.join(HERE, "..", "robots", "jueying_mini.yaml")
    print("| map | constraint | solved | footprint touching | median clearance [m] | duration / inscribed | planning median / p95 [ms] |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for name in ["willow-full-0.05", "warehouse", "depot"]:
        map_yaml = os.path.join(MAPS, name + ".yaml")
        rows = []
        for start, goal in pairs(map_yaml, args.pairs, rng):
            row = {}
            for c in CONSTRAINTS:
                cmd = [args.kinonav, "plan", "--map", map_yaml, "--robot", robot, "--start", "%.3f,%.3f,%.3f" % start,
                       "--goal", "%.3f,%.3f,%.3f" % goal, "--json", "--hard-constraint", c]
                p = subprocess.run(cmd, capture_output=True, text=True)
                row[c] = json.loads(p.stdout) if p.returncode == 0 else None
            rows.append(row)
        every = [r for r in rows if all(r[c] for c in CONSTRAINTS)]
        for c in CONSTRAINTS:
            ok = [r[c] for r in rows if r[c]]
            ratio = np.median([r[c]["duration_s"] / r["inscribed"]["duration_s"] for r in every]) if every else float("nan")
            ms = [1e3 * o["planning_time_s"] for o in ok]
            print("| %s | %s | %d / %d | %d | %.3f | %.3f | %.0f / %.0f |" % (
                name, c, len(ok), len(rows), sum(o["min_clearance_m"] <= 0.0 for o in ok),
                np.median([o["min_clearance_m"] for o in ok]), ratio, np.median(ms), np.percentile(ms, 95)))


if __name__ == "__main__":
    main()
